/* gbaram_apps — map.pgm + map.yaml. See RosMapExport.h. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/RosMapExport.h>

#include <charconv>
#include <filesystem>

namespace gbaram_apps
{
namespace
{
/** The shortest text that reads back as `v` (a float: the grid's own type). */
std::string shortest(float v)
{
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), v);
	return std::string(buf, r.ptr);
}
}  // namespace

uint8_t rosPixel(float freeness)
{
	const double occupancy = 1.0 - static_cast<double>(freeness);
	if (occupancy > kRosOccupiedThresh) return kRosPixelOccupied;
	if (occupancy < kRosFreeThresh) return kRosPixelFree;
	return kRosPixelUnknown;
}

std::string rosMapPgm(const mrpt::maps::COccupancyGridMap2D& grid)
{
	const unsigned w = grid.getSizeX(), h = grid.getSizeY();
	std::string pgm = "P5\n# gbaram " + shortest(grid.getResolution()) + " m/pixel\n" +
		std::to_string(w) + " " + std::to_string(h) + "\n255\n";
	const std::size_t header = pgm.size();
	pgm.resize(header + static_cast<std::size_t>(w) * h);
	for (unsigned row = 0; row < h; row++)
	{
		// PGM row 0 is the top: the grid's last row (largest y).
		const int cy = static_cast<int>(h - 1 - row);
		for (unsigned cx = 0; cx < w; cx++)
			pgm[header + static_cast<std::size_t>(row) * w + cx] = static_cast<char>(
				rosPixel(grid.getCell(static_cast<int>(cx), cy)));
	}
	return pgm;
}

std::string rosMapYaml(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& imageName)
{
	return "image: " + imageName + "\nresolution: " + shortest(grid.getResolution()) +
		"\norigin: [" + shortest(grid.getXMin()) + ", " + shortest(grid.getYMin()) +
		", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
}

std::vector<std::string> writeRosMap(
	const std::string& dir, const mrpt::maps::COccupancyGridMap2D& grid)
{
	namespace fs = std::filesystem;
	const std::string pgm = (fs::path(dir) / "map.pgm").string();
	const std::string yaml = (fs::path(dir) / "map.yaml").string();
	writeTextAtomically(pgm, rosMapPgm(grid));
	writeTextAtomically(yaml, rosMapYaml(grid, "map.pgm"));
	return {pgm, yaml};
}

}  // namespace gbaram_apps
