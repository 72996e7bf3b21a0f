/* gbaram_apps — the hybrid map folder. See HybridMap.h for the layout. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/MapImage.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what)
{
	throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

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

double parseDouble(const std::string& path, std::size_t line, std::size_t field, const std::string& tok)
{
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(tok.c_str(), &end);
	if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
		fail(path, line, "field " + std::to_string(field) + " is not a number: '" + tok + "'");
	if (!std::isfinite(v))
		fail(path, line, "field " + std::to_string(field) + " is not finite: '" + tok + "'");
	return v;
}

long parsePlace(const std::string& path, std::size_t line, const std::string& tok, std::size_t places)
{
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(tok.c_str(), &end, 10);
	if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
		fail(path, line, "field 5 (place) is not an integer: '" + tok + "'");
	if (v < -1 || (v >= 0 && static_cast<std::size_t>(v) >= places))
		fail(path, line, "field 5: place " + tok + " is not in the topology (" +
							 std::to_string(places) + " places)");
	return v;
}

void loadTrajectory(const std::string& path, std::size_t places, HybridMap& map)
{
	std::ifstream in(path);
	if (!in) throw std::runtime_error(path + ": cannot open file");
	std::string text;
	std::vector<std::string> tok;
	bool fourColumnsSeen = false;
	for (std::size_t lineNo = 1; std::getline(in, text); ++lineNo)
	{
		if (!text.empty() && text.back() == '\r') text.pop_back();
		std::istringstream ss(text);
		tok.clear();
		for (std::string t; ss >> t;)
		{
			if (tok.empty() && t[0] == '#') break;
			tok.push_back(t);
		}
		if (tok.empty()) continue;
		if (tok.size() < 4 || tok.size() > 5)
			fail(path, lineNo,
				 std::to_string(tok.size()) + " fields (expected 't x y theta [place]')");
		double f[4];
		for (std::size_t k = 0; k < 4; k++) f[k] = parseDouble(path, lineNo, k + 1, tok[k]);
		if (!map.trajectory.empty() && f[0] < map.trajectory.back().t)
			fail(path, lineNo, "timestamp goes backwards");
		if (tok.size() == 5)
		{
			if (fourColumnsSeen)
				fail(path, lineNo, "5 fields after a 4-field line (places must come first)");
			map.scan_places.push_back(parsePlace(path, lineNo, tok[4], places));
		}
		else
			fourColumnsSeen = true;
		map.trajectory.push_back({f[0], mrpt::math::TPose2D(f[1], f[2], f[3])});
	}
	if (in.bad()) throw std::runtime_error(path + ": read error");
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
	return m;
}

const std::vector<std::string>& hybridMapFiles()
{
	static const std::vector<std::string> names = {
		"trajectory.txt", "topology.graphml", "topology.dot", "grid.gridmap.gz", "hybrid.png"};
	return names;
}

mrpt::img::CImage hybridImage(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt_gbaram::TopologicalMap& topology)
{
	auto img = mrpt_gbaram::gridImage(grid);
	std::vector<mrpt::math::TPoint2D> pts;
	pts.reserve(topology.numPlaces());
	for (std::size_t i = 0; i < topology.numPlaces(); i++)
		pts.push_back({topology.place(i).x, topology.place(i).y});
	std::vector<std::pair<std::size_t, std::size_t>> links;
	for (const auto& l : topology.edges()) links.emplace_back(l.source, l.target);
	mrpt_gbaram::drawPlaces(img, grid, pts, links);
	return img;
}

void saveImageAtomically(const std::string& path, const mrpt::img::CImage& img)
{
	// The temporary name keeps the extension, so saveToFile picks the format.
	writeAtomically(path, [&](const std::string& tmp) {
		if (!img.saveToFile(tmp)) throw std::runtime_error("image write failed");
	});
}

void saveHybridMap(const std::string& dir, const HybridMap& map)
{
	if (map.scan_places.size() > map.trajectory.size())
		throw std::invalid_argument(
			"saveHybridMap: " + std::to_string(map.scan_places.size()) +
			" scan places for " + std::to_string(map.trajectory.size()) + " poses");
	fs::create_directories(dir);
	const fs::path d(dir);
	writeTextAtomically(
		(d / "trajectory.txt").string(), trajectoryText(map.trajectory, &map.scan_places));
	{
		std::ostringstream g, o;
		map.topology.writeGraphML(g);
		map.topology.writeDot(o);
		writeTextAtomically((d / "topology.graphml").string(), g.str());
		writeTextAtomically((d / "topology.dot").string(), o.str());
	}
	writeGzAtomically((d / "grid.gridmap.gz").string(), map.grid);
	saveImageAtomically((d / "hybrid.png").string(), hybridImage(map.grid, map.topology));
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
	loadTrajectory(trajFile, m.topology.numPlaces(), m);
	return m;
}

}  // namespace gbaram_apps
