#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/eval/MapPicture.h>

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
	saveHybridMap(dir, hybridMapOf(builder));
	for (const auto& f : hybridMapFiles()) path(f.c_str());
	mrpt::maps::CSimpleMap sm;
	builder.getCurrentlyBuiltMap(sm);
	writeGzAtomically(path("map.simplemap"), sm);
	saveImageAtomically(path("grid.png"), mrpt_gbaram::gridPicture(grid).image());
	const auto& traj = builder.trajectory();
	saveImageAtomically(
		path("trajectory.png"),
		mrpt_gbaram::trajectoryPicture(
			grid, traj, "trajectory, " + std::to_string(traj.size()) + " poses")
			.image());
	writeTextAtomically(path("config.ini"), configText);
	writeTextAtomically(path("summary.json"), summary.toJson());
	return written;
}

}  // namespace gbaram_apps
