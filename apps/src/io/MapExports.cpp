/* gbaram_apps — the map exports by format. See MapExports.h. */
#include <gbaram_apps/io/MapExports.h>
#include <gbaram_apps/io/RosMapExport.h>
#include <gbaram_apps/io/SceneExport.h>
#include <gbaram_apps/io/TumTrajectory.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
const std::vector<ExportFormat>& allExportFormats()
{
	static const std::vector<ExportFormat> all = {
		ExportFormat::Ros, ExportFormat::Tum, ExportFormat::Scene};
	return all;
}

std::string exportFormatName(ExportFormat f)
{
	switch (f)
	{
		case ExportFormat::Ros: return "ros";
		case ExportFormat::Tum: return "tum";
		case ExportFormat::Scene: return "3dscene";
	}
	throw std::invalid_argument("exportFormatName: bad format");
}

ExportFormat parseExportFormat(const std::string& name)
{
	for (const auto f : allExportFormats())
		if (exportFormatName(f) == name) return f;
	throw std::invalid_argument("unknown export format '" + name + "' (ros, tum, 3dscene)");
}

std::vector<std::string> exportFiles(ExportFormat f)
{
	switch (f)
	{
		case ExportFormat::Ros: return {"map.pgm", "map.yaml"};
		case ExportFormat::Tum: return {"trajectory.tum"};
		case ExportFormat::Scene: return {"map.3Dscene"};
	}
	throw std::invalid_argument("exportFiles: bad format");
}

std::vector<std::string> writeExports(
	const std::string& dir, const HybridMap& map, const std::vector<ExportFormat>& formats)
{
	namespace fs = std::filesystem;
	std::vector<std::string> written;
	std::vector<ExportFormat> done;
	for (const auto f : formats)
	{
		if (std::find(done.begin(), done.end(), f) != done.end()) continue;
		done.push_back(f);
		const std::string first = (fs::path(dir) / exportFiles(f).front()).string();
		if (f == ExportFormat::Ros)
		{
			const auto paths = writeRosMap(dir, map.grid);
			written.insert(written.end(), paths.begin(), paths.end());
			continue;
		}
		if (f == ExportFormat::Tum)
			writeTumTrajectory(first, map.trajectory);
		else
			writeMapScene(first, map);
		written.push_back(first);
	}
	return written;
}

}  // namespace gbaram_apps
