/* gbaram_apps — the hybrid map folder. See HybridMap.h for the layout. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/PngCheck.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
std::string requireFile(const fs::path& dir, const char* name)
{
	const fs::path p = dir / name;
	std::error_code ec;
	if (!fs::is_regular_file(p, ec))
		throw std::runtime_error(p.string() + ": cannot open file (missing)");
	return p.string();
}

mrpt_gbaram::TopologicalMap loadTopology(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) throw std::runtime_error(path + ": cannot open file");
	try
	{
		return mrpt_gbaram::TopologicalMap::readGraphML(in);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(path + ": " + e.what());
	}
}

/** The place that won the scan taken at time t (-1: none). */
long placeAt(const mrpt_gbaram::Trajectory& traj, const std::vector<long>& places, double t)
{
	const auto it = std::lower_bound(
		traj.begin(), traj.end(), t,
		[](const mrpt_gbaram::TimedPose2D& p, double v) { return p.t < v; });
	const auto i = static_cast<std::size_t>(it - traj.begin());
	return it != traj.end() && it->t == t && i < places.size() ? places[i] : -1;
}

/** The keyframe graph's loop edges that the back end kept, as loop links
 * between the places that won their two keyframes' scans. */
void addLoopLinks(HybridMap& m, const mrpt_gbaram::KeyframeGraph& g)
{
	const auto& kfs = g.keyframes();
	for (const auto& e : g.edges())
	{
		if (!e.loop || e.weight < 0.5) continue;
		const long a = placeAt(m.trajectory, m.scan_places, kfs[e.from].t);
		const long b = placeAt(m.trajectory, m.scan_places, kfs[e.to].t);
		const auto n = static_cast<long>(m.topology.numPlaces());
		if (a >= 0 && b >= 0 && a < n && b < n)
			m.topology.linkLoop(
				static_cast<std::size_t>(a), static_cast<std::size_t>(b), kfs[e.to].t);
	}
}

}  // namespace

mrpt::maps::COccupancyGridMap2D loadGridFile(const std::string& path)
{
	mrpt::io::CFileGZInputStream f;
	if (!f.open(path)) throw std::runtime_error(path + ": cannot open file");
	mrpt::maps::COccupancyGridMap2D grid;
	try
	{
		mrpt::serialization::archiveFrom(f) >> grid;
	}
	catch (const std::exception& e)
	{
		// MRPT's messages span several lines (stack trace): keep the first.
		std::string what = e.what();
		const auto nl = what.find('\n');
		if (nl != std::string::npos) what.resize(nl);
		throw std::runtime_error(path + ": not an MRPT COccupancyGridMap2D: " + what);
	}
	return grid;
}

HybridMap hybridMapOf(const mrpt_gbaram::CMetricMapBuilderGBARAM& builder)
{
	HybridMap m;
	m.grid = builder.grid();
	m.topology = builder.places().topology();
	m.trajectory = builder.trajectory();
	m.scan_places = builder.scanPlaces();
	addLoopLinks(m, builder.keyframeGraph());
	return m;
}

const std::vector<std::string>& hybridMapFiles()
{
	static const std::vector<std::string> names = {
		"topology.graphml", "topology.dot", "grid.gridmap.gz", "hybrid.png", "trajectory.txt"};
	return names;
}

mrpt_gbaram::MapPicture hybridPicture(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt_gbaram::TopologicalMap& topology,
	const mrpt_gbaram::Trajectory* path, const std::vector<mrpt::math::TPoint2D>& extent,
	mrpt_gbaram::MapPictureOptions options)
{
	using mrpt_gbaram::MapPicture;
	std::vector<mrpt::math::TPoint2D> pts;
	pts.reserve(topology.numPlaces());
	for (std::size_t i = 0; i < topology.numPlaces(); i++)
		pts.push_back({topology.place(i).x, topology.place(i).y});
	std::vector<std::pair<std::size_t, std::size_t>> links;
	for (const auto& l : topology.edges()) links.emplace_back(l.source, l.target);
	auto framed = pts;
	framed.insert(framed.end(), extent.begin(), extent.end());
	if (path)
		for (const auto& p : *path) framed.emplace_back(p.pose.x, p.pose.y);
	if (options.title.empty())
		options.title = "hybrid map: " + std::to_string(pts.size()) + " places, " +
			std::to_string(links.size()) + " links";
	MapPicture pic(grid, framed, options);
	if (path && !path->empty()) pic.drawPath(*path, MapPicture::kPath, "path");
	pic.drawLinks(pts, links, MapPicture::kLink, "links");
	pic.drawPlaces(pts);
	if (path && !path->empty())
	{
		pic.drawStart(path->front().pose);
		pic.drawEnd(path->back().pose);
	}
	return pic;
}

mrpt::img::CImage hybridImage(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt_gbaram::TopologicalMap& topology)
{
	return hybridPicture(grid, topology).image();
}

void saveImageAtomically(const std::string& path, const mrpt::img::CImage& img)
{
	// The temporary name keeps the extension, so saveToFile picks the format.
	// CImage::saveToFile does not see every failed write (a full disk):
	// the file is read back and checked before the rename.
	writeAtomically(path, [&](const std::string& tmp) {
		if (!img.saveToFile(tmp)) throw std::runtime_error("image write failed");
		std::string ext = fs::path(tmp).extension().string();
		for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
		std::error_code ec;
		if (ext == ".png")
			requireCompletePng(tmp);
		else if (fs::file_size(tmp, ec) == 0 || ec)
			throw std::runtime_error("empty image file written");
	});
}

void saveHybridMap(const std::string& dir, const HybridMap& map)
{
	if (map.scan_places.size() > map.trajectory.size())
		throw std::invalid_argument(
			"saveHybridMap: " + std::to_string(map.scan_places.size()) + " scan places for " +
			std::to_string(map.trajectory.size()) + " poses");
	fs::create_directories(dir);
	const fs::path d(dir);
	std::ostringstream g, o;
	map.topology.writeGraphML(g);
	map.topology.writeDot(o);
	writeTextAtomically((d / "topology.graphml").string(), g.str());
	writeTextAtomically((d / "topology.dot").string(), o.str());
	writeGzAtomically((d / "grid.gridmap.gz").string(), map.grid);
	saveImageAtomically((d / "hybrid.png").string(), hybridImage(map.grid, map.topology));
	// Last: its fifth column names places of topology.graphml.
	writeTrajectoryFile((d / "trajectory.txt").string(), map.trajectory, &map.scan_places);
}

HybridMap loadHybridMap(const std::string& dir)
{
	const fs::path d(dir);
	std::error_code ec;
	if (!fs::is_directory(d, ec)) throw std::runtime_error(dir + ": no such map folder");
	const std::string gridFile = requireFile(d, "grid.gridmap.gz");
	const std::string topoFile = requireFile(d, "topology.graphml");
	const std::string trajFile = requireFile(d, "trajectory.txt");
	HybridMap m;
	m.grid = loadGridFile(gridFile);
	m.topology = loadTopology(topoFile);
	auto traj = readTrajectoryFile(trajFile, m.topology.numPlaces());
	m.trajectory = std::move(traj.trajectory);
	m.scan_places = std::move(traj.scan_places);
	return m;
}

}  // namespace gbaram_apps
