#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/eval/MapImage.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace gbaram_apps
{
namespace
{
std::string jsonString(const std::string& s)
{
	std::string o = "\"";
	for (char c : s)
	{
		if (c == '"' || c == '\\')
			o += std::string("\\") + c;
		else if (static_cast<unsigned char>(c) < 0x20)
		{
			char b[8];
			std::snprintf(b, sizeof(b), "\\u%04x", c);
			o += b;
		}
		else
			o += c;
	}
	return o + "\"";
}

std::string num(double v)
{
	char b[64];
	std::snprintf(b, sizeof(b), "%.6g", v);
	return b;
}

}  // namespace

std::string RunSummary::toJson() const
{
	std::ostringstream o;
	o << "{\n";
	o << "  \"version\": " << jsonString(version) << ",\n";
	o << "  \"input\": " << jsonString(input) << ",\n";
	o << "  \"config\": " << jsonString(config_file) << ",\n";
	o << "  \"scans\": " << scans << ",\n";
	o << "  \"scans_matched\": " << scans_matched << ",\n";
	o << "  \"scans_skipped\": " << scans_skipped << ",\n";
	o << "  \"wide_searches\": " << recoveries << ",\n";
	o << "  \"keyframes\": " << keyframes << ",\n";
	o << "  \"nodes\": " << nodes << ",\n";
	o << "  \"edges\": " << edges << ",\n";
	o << "  \"data_duration_s\": " << num(data_duration_s) << ",\n";
	o << "  \"wall_s\": " << num(wall_s) << ",\n";
	o << "  \"realtime_factor\": " << num(realtime_factor) << ",\n";
	o << "  \"scan_ms_median\": " << num(scan_ms_median) << ",\n";
	o << "  \"scan_ms_p95\": " << num(scan_ms_p95) << ",\n";
	o << "  \"seed\": " << seed << ",\n";
	o << "  \"odometry\": " << (odometry ? "true" : "false") << ",\n";
	o << "  \"truncated_input\": " << (truncated ? "true" : "false") << ",\n";
	o << "  \"interrupted\": " << (interrupted ? "true" : "false") << ",\n";
	o << "  \"beams\": {\"total\": " << beams.total << ", \"valid\": " << beams.valid
	  << ", \"invalid_flag\": " << beams.invalid_flag
	  << ", \"non_finite\": " << beams.non_finite
	  << ", \"non_positive\": " << beams.non_positive
	  << ", \"max_range\": " << beams.max_range
	  << ", \"too_short\": " << beams.too_short << "},\n";
	o << "  \"skipped_ranges\": "
	  << (beams.non_finite + beams.non_positive + beams.invalid_flag) << ",\n";
	o << "  \"warnings\": [";
	for (std::size_t i = 0; i < warnings.size(); i++)
		o << (i ? ", " : "") << jsonString(warnings[i]);
	o << "]\n}\n";
	return o.str();
}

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
	writeTextAtomically(path("config.ini"), configText);
	writeTextAtomically(path("summary.json"), summary.toJson());
	return written;
}

}  // namespace gbaram_apps
