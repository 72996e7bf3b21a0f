#include <gbaram_apps/bench/BenchSuite.h>
#include <mrpt_gbaram/OptionRead.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/system/string_utils.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
class SuiteReader
{
   public:
	explicit SuiteReader(const std::string& path) : path_(path), ini_(path)
	{
		dir_ = fs::path(path).parent_path();
	}

	[[noreturn]] void fail(
		const std::string& sec, const std::string& key, const std::string& what) const
	{
		throw std::runtime_error(
			path_ + ": [" + sec + "]" + (key.empty() ? "" : " " + key) + ": " + what);
	}

	std::string str(const std::string& sec, const std::string& key, bool required) const
	{
		if (!ini_.sectionExists(sec)) fail(sec, "", "section missing");
		// A key left empty keeps its comment in MRPT's reading: readText()
		// drops it, so `rbpf_slam =  // ...` lists nothing.
		const std::string v = mrpt_gbaram::options::readText(ini_, sec, key);
		if (required && v.empty()) fail(sec, key, "missing or empty");
		return v;
	}

	std::vector<std::string> list(const std::string& sec, const std::string& key) const
	{
		std::vector<std::string> out;
		mrpt::system::tokenize(str(sec, key, false), " \t,", out);
		std::set<std::string> seen;
		for (const auto& w : out)
			if (!seen.insert(w).second) fail(sec, key, "'" + w + "' listed twice");
		return out;
	}

	/** A file path relative to the suite's folder; must be readable. */
	std::string file(const std::string& sec, const std::string& key, bool required) const
	{
		const std::string v = str(sec, key, required);
		if (v.empty()) return v;
		fs::path p(v);
		if (p.is_relative()) p = dir_ / p;
		if (!std::ifstream(p).good()) fail(sec, key, "cannot read '" + p.string() + "'");
		return p.lexically_normal().string();
	}

	double number(
		const std::string& sec, const std::string& key, double def, double lo, double hi) const
	{
		const std::string v = str(sec, key, false);
		if (v.empty()) return def;
		std::size_t used = 0;
		double x = 0;
		try
		{
			x = std::stod(v, &used);
		}
		catch (const std::exception&)
		{
			used = 0;
		}
		if (used != v.size()) fail(sec, key, "not a number: '" + v + "'");
		if (!(x >= lo && x <= hi))
			fail(
				sec, key,
				"out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]: " + v);
		return x;
	}

	/** Fails on a key of `sec` not in `known` (a typo would otherwise be
	 * silently ignored). */
	void onlyKeys(const std::string& sec, const std::set<std::string>& known) const
	{
		std::vector<std::string> keys;
		ini_.getAllKeys(sec, keys);
		for (const auto& k : keys)
			if (!known.count(mrpt::system::trim(k))) fail(sec, k, "unknown key");
	}

   private:
	std::string path_;
	mrpt::config::CConfigFile ini_;
	fs::path dir_;
};
/** The [LOG_<name>] sections of the logs listed in [BENCH] logs. */
std::vector<BenchLog> readLogs(const SuiteReader& r, const std::string& B)
{
	std::vector<BenchLog> logs;
	for (const auto& name : r.list(B, "logs"))
	{
		const std::string sec = "LOG_" + name;
		r.onlyKeys(sec, {"file", "relations", "ground_truth", "sensor_label"});
		BenchLog log;
		log.name = name;
		log.file = r.file(sec, "file", true);
		log.relations = r.file(sec, "relations", false);
		log.ground_truth = r.file(sec, "ground_truth", false);
		log.sensor_label = r.str(sec, "sensor_label", false);
		if (log.relations.empty() && log.ground_truth.empty())
			r.fail(sec, "relations", "a log needs relations or ground_truth to be scored");
		logs.push_back(log);
	}
	return logs;
}

/** [BENCH] seeds (or the older single `seed`): whole numbers 0..2^32-1. */
std::vector<uint64_t> readSeeds(const SuiteReader& r, const std::string& B)
{
	const bool many = !r.str(B, "seeds", false).empty(), one = !r.str(B, "seed", false).empty();
	if (many && one) r.fail(B, "seed", "give either seeds or seed (the older key), not both");
	const std::string key = one ? "seed" : "seeds";
	std::vector<uint64_t> seeds;
	for (const auto& w : r.list(B, key))
	{
		const bool digits = w.find_first_not_of("0123456789") == std::string::npos;
		if (!digits || w.size() > 10 || std::stoull(w) > 4294967295ULL)
			r.fail(B, key, "expected whole numbers 0..4294967295, got '" + w + "'");
		seeds.push_back(std::stoull(w));
	}
	if (one && seeds.size() != 1) r.fail(B, key, "one seed only; use seeds = for a list");
	if (seeds.empty()) seeds = {1};
	return seeds;
}

/** [BENCH] odometry: "on" and/or "off". */
std::vector<bool> readOdometryModes(const SuiteReader& r, const std::string& B)
{
	std::vector<bool> modes;
	for (const auto& m : r.list(B, "odometry"))
	{
		if (m == "on")
			modes.push_back(true);
		else if (m == "off")
			modes.push_back(false);
		else
			r.fail(B, "odometry", "expected 'on' and/or 'off', got '" + m + "'");
	}
	return modes;
}
}  // namespace

BenchSuite loadBenchSuite(const std::string& path)
{
	if (!std::ifstream(path).good())
		throw std::runtime_error("cannot open suite '" + path + "': no such file");
	SuiteReader r(path);
	BenchSuite s;
	s.file = path;
	const std::string B = "BENCH";
	r.onlyKeys(
		B,
		{"logs", "gbaram", "icp_slam", "rbpf_slam", "odometry", "headline", "seed", "seeds", "jobs",
		 "quick_max_scans", "run_timeout_s", "peer_timeout_s"});

	s.logs = readLogs(r, B);
	if (s.logs.empty()) r.fail(B, "logs", "no logs listed");

	for (const auto& [key, method, prefix] :
		 {std::tuple<std::string, std::string, std::string>{"gbaram", "gbaram", "GBARAM_"},
		  {"icp_slam", "icp-slam", "ICP_"},
		  {"rbpf_slam", "rbpf-slam", "RBPF_"}})
		for (const auto& name : r.list(B, key))
		{
			r.onlyKeys(prefix + name, {"config"});
			s.configs.push_back({method, name, r.file(prefix + name, "config", true)});
		}
	if (s.configs.empty())
		r.fail(B, "gbaram", "no configurations listed (gbaram, icp_slam, rbpf_slam)");

	for (const auto& h : r.list(B, "headline"))
	{
		bool known = false;
		for (const auto& c : s.configs) known = known || (c.method == "gbaram" && c.name == h);
		if (!known) r.fail(B, "headline", "'" + h + "' is not one of the gbaram configurations");
		s.headline.push_back(h);
	}
	s.odometry = readOdometryModes(r, B);
	if (s.odometry.empty()) s.odometry = {false};

	s.seeds = readSeeds(r, B);
	s.jobs = static_cast<unsigned>(r.number(B, "jobs", 1, 1, 64));
	s.quick_max_scans = static_cast<std::size_t>(r.number(B, "quick_max_scans", 1500, 1, 1e9));
	s.run_timeout_s = r.number(B, "run_timeout_s", 1200, 1, 1e6);
	s.peer_timeout_s = r.number(B, "peer_timeout_s", s.run_timeout_s, 1, 1e6);
	return s;
}

bool methodTakesSeed(const std::string& method)
{
	return method == "gbaram" || method == "rbpf-slam";
}

}  // namespace gbaram_apps
