#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/MapExports.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/eval/MapImage.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace gbaram_apps
{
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
	writeAtomically(path("grid.png"), [&](const std::string& tmp) {
		if (!mrpt_gbaram::gridImage(grid).saveToFile(tmp + ".png"))
			throw std::runtime_error("image write failed");
		fs::rename(tmp + ".png", tmp);
	});
	writeAtomically(path("trajectory.png"), [&](const std::string& tmp) {
		auto img = mrpt_gbaram::gridImage(grid);
		mrpt_gbaram::drawTrajectory(
			img, grid, builder.trajectory(), mrpt::img::TColor(230, 30, 30), 1);
		if (!img.saveToFile(tmp + ".png")) throw std::runtime_error("image write failed");
		fs::rename(tmp + ".png", tmp);
	});
	// map.pgm + map.yaml, trajectory.tum, map.3Dscene (MapExports.h).
	const auto exports = writeExports(dir, map, allExportFormats());
	written.insert(written.end(), exports.begin(), exports.end());
	writeTextAtomically(path("config.ini"), configText);
	writeTextAtomically(path("summary.json"), summary.toJson());
	return written;
}

}  // namespace gbaram_apps
