#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/MapExports.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/eval/MapPicture.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
/** trajectory.png: the path on the grid and, when the keyframe graph has
 * loop edges, each as a segment between its two keyframes: magenta if the
 * back end kept it, grey-blue if it switched it off. The start and end
 * marks go on top, so loop segments never hide them. */
mrpt_gbaram::MapPicture trajectoryWithLoops(const mrpt_gbaram::CMetricMapBuilderGBARAM& builder)
{
	using mrpt_gbaram::MapPicture;
	const auto& traj = builder.trajectory();
	mrpt_gbaram::MapPictureOptions o;
	o.title = "trajectory, " + std::to_string(traj.size()) + " poses";
	MapPicture pic(builder.grid(), MapPicture::pointsOf(traj), o);
	if (traj.empty()) return pic;
	pic.drawPath(traj, MapPicture::kPath, "path");
	const auto& g = builder.keyframeGraph();
	std::vector<mrpt::math::TPoint2D> pts;
	for (const auto& kf : g.keyframes()) pts.push_back({kf.pose.x, kf.pose.y});
	std::vector<std::pair<std::size_t, std::size_t>> on, off;
	for (const auto& e : g.edges())
		if (e.loop) (e.weight >= 0.5 ? on : off).push_back({e.from, e.to});
	if (!on.empty()) pic.drawLinks(pts, on, mrpt::img::TColor(230, 0, 180), "loop closures (kept)");
	if (!off.empty())
		pic.drawLinks(pts, off, mrpt::img::TColor(120, 140, 200), "loop closures (switched off)");
	pic.drawStart(traj.front().pose);
	pic.drawEnd(traj.back().pose);
	return pic;
}
}  // namespace

std::vector<std::string> writeMapFolder(
	const std::string& dir, const mrpt_gbaram::CMetricMapBuilderGBARAM& builder,
	const RunSummary& summary, const std::string& configText)
{
	namespace fs = std::filesystem;
	fs::create_directories(dir);
	std::vector<std::string> written;
	auto path = [&](const char* name) {
		written.push_back((fs::path(dir) / name).string());
		return written.back();
	};
	const auto& grid = builder.grid();

	// The hybrid map: topology.graphml/.dot, grid.gridmap.gz, hybrid.png,
	// trajectory.txt.
	const HybridMap map = hybridMapOf(builder);
	saveHybridMap(dir, map);
	for (const auto& f : hybridMapFiles()) path(f.c_str());
	mrpt::maps::CSimpleMap sm;
	builder.getCurrentlyBuiltMap(sm);
	writeGzAtomically(path("map.simplemap"), sm);
	saveImageAtomically(path("grid.png"), mrpt_gbaram::gridPicture(grid).image());
	saveImageAtomically(path("trajectory.png"), trajectoryWithLoops(builder).image());
	// map.pgm + map.yaml, trajectory.tum, map.3Dscene (MapExports.h).
	const auto exports = writeExports(dir, map, allExportFormats());
	written.insert(written.end(), exports.begin(), exports.end());
	writeTextAtomically(path("config.ini"), configText);
	writeTextAtomically(path("summary.json"), summary.toJson());
	return written;
}

void checkOutputFolder(const std::string& dir)
{
	namespace fs = std::filesystem;
	const std::string where = dir.empty() ? "." : dir;
	const std::string what = "output folder '" + where + "': ";
	std::error_code ec;
	fs::create_directories(where, ec);
	if (ec) throw std::runtime_error(what + "cannot create it: " + ec.message());
	if (!fs::is_directory(where, ec))
		throw std::runtime_error(what + "cannot create it: not a folder");
	const std::string probe =
		(fs::path(where) / (".tmp." + std::to_string(::getpid()) + ".write-check")).string();
	const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (fd < 0) throw std::runtime_error(what + "cannot write in it: " + std::strerror(errno));
	int err = 0;
	if (::write(fd, "x", 1) != 1) err = errno ? errno : EIO;
	if (::close(fd) != 0 && !err) err = errno;
	::unlink(probe.c_str());
	if (err) throw std::runtime_error(what + "cannot write in it: " + std::strerror(err));
}

}  // namespace gbaram_apps
