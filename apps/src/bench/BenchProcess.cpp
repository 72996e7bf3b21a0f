#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/bench/BenchProcess.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gbaram_apps/run/Percentile.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
void writeChildOutputs(const BenchRunOutput& out, const std::string& dir)
{
	writeTrajectoryFile(dir + "/trajectory.txt", out.trajectory);
	if (out.grid) writeGzAtomically(dir + "/grid.gridmap.gz", *out.grid);

	mrpt::config::CConfigFileMemory ini;
	const std::string S = "RUN";
	ini.write(S, "scans", static_cast<uint64_t>(out.scan_ms.size()));
	ini.write(S, "wall_s", out.wall_s);
	ini.write(S, "data_s", out.data_s);
	ini.write(S, "scan_median_ms", percentile(out.scan_ms, 0.5));
	ini.write(S, "scan_p95_ms", percentile(out.scan_ms, 0.95));
	if (out.nodes) ini.write(S, "nodes", static_cast<uint64_t>(*out.nodes));
	if (out.edges) ini.write(S, "edges", static_cast<uint64_t>(*out.edges));
	if (!out.note.empty()) ini.write(S, "note", out.note);
	writeTextAtomically(dir + "/run.ini", ini.getContent());
}

/** The child's body; never returns. */
[[noreturn]] void childMain(
	const std::vector<ScanRecord>& scans, const BenchRunSpec& spec, const std::string& dir)
{
	std::signal(SIGINT, SIG_DFL);
	std::signal(SIGTERM, SIG_DFL);
	int code = 0;
	try
	{
		writeChildOutputs(runBench(scans, spec), dir);
	}
	catch (const std::exception& e)
	{
		const std::string what = oneLineError(e);  // MRPT messages carry a stack trace
		try
		{
			writeTextAtomically(dir + "/error.txt", what + "\n");
		}
		catch (...)
		{
		}
		code = 3;
	}
	std::fflush(nullptr);
	::_exit(code);	// no atexit handlers: they belong to the parent
}

std::string firstLine(const std::string& path)
{
	std::ifstream f(path);
	std::string line;
	std::getline(f, line);
	return line;
}

BenchChildResult readChild(const std::string& dir)
{
	BenchChildResult r;
	if (fs::exists(dir + "/error.txt"))
	{
		r.status = "error: " + firstLine(dir + "/error.txt");
		return r;
	}
	if (!fs::exists(dir + "/run.ini"))
	{
		r.status = "error: the run left no results (" + dir + "/run.ini)";
		return r;
	}
	mrpt::config::CConfigFile ini(dir + "/run.ini");
	const std::string S = "RUN";
	r.scans = static_cast<std::size_t>(ini.read_uint64_t(S, "scans", 0));
	r.wall_s = ini.read_double(S, "wall_s", 0);
	r.data_s = ini.read_double(S, "data_s", 0);
	r.scan_median_ms = ini.read_double(S, "scan_median_ms", 0);
	r.scan_p95_ms = ini.read_double(S, "scan_p95_ms", 0);
	if (ini.keyExists(S, "nodes"))
		r.nodes = static_cast<std::size_t>(ini.read_uint64_t(S, "nodes", 0));
	if (ini.keyExists(S, "edges"))
		r.edges = static_cast<std::size_t>(ini.read_uint64_t(S, "edges", 0));
	r.note = ini.read_string(S, "note", "");
	r.trajectory = loadTrajectoryTxt(dir + "/trajectory.txt");
	return r;
}
}  // namespace

double steadySeconds()
{
	return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
		.count();
}

BenchChild startBenchChild(
	const std::vector<ScanRecord>& scans, const BenchRunSpec& spec, const std::string& dir)
{
	fs::create_directories(dir);
	for (const char* f : {"error.txt", "run.ini", "trajectory.txt", "grid.gridmap.gz"})
		fs::remove(fs::path(dir) / f);
	std::fflush(nullptr);
	const pid_t pid = ::fork();
	if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
	if (pid == 0) childMain(scans, spec, dir);
	return {pid, dir, steadySeconds()};
}

std::optional<BenchChildResult> pollBenchChild(const BenchChild& child, double timeout_s)
{
	int status = 0;
	rusage ru{};
	pid_t got = ::wait4(child.pid, &status, WNOHANG, &ru);
	bool timedOut = false;
	if (got == 0)
	{
		if (steadySeconds() - child.started_s <= timeout_s) return std::nullopt;
		::kill(child.pid, SIGKILL);
		got = ::wait4(child.pid, &status, 0, &ru);
		timedOut = true;
	}
	BenchChildResult r;
	if (got != child.pid)
		r.status = "error: lost the run's process";
	else if (timedOut)
		r.status = "timeout after " + std::to_string(static_cast<long>(timeout_s)) + " s";
	else if (WIFSIGNALED(status))
		r.status = std::string("crashed: ") + strsignal(WTERMSIG(status));
	else
	{
		try
		{
			r = readChild(child.dir);
		}
		catch (const std::exception& e)
		{
			r.status = std::string("error: ") + e.what();
		}
	}
	r.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
	return r;
}

void killBenchChild(const BenchChild& child)
{
	::kill(child.pid, SIGKILL);
	int status = 0;
	::waitpid(child.pid, &status, 0);
}

}  // namespace gbaram_apps
