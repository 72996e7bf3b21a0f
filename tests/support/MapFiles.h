/* gbaram_test — is each file of a map folder complete? Every file the
 * apps write is read back with the reader it is meant for (MRPT's, the
 * project's, a PNG decoder, a JSON parser); also lists the temporary files
 * (".tmp.*") a failed write must not leave behind. */
#pragma once

#include "Files.h"

#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/PngCheck.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace gbaram_test
{
namespace mapfiles_detail
{
inline void loadSimpleMap(const std::string& p)
{
	mrpt::io::CFileGZInputStream f;
	if (!f.open(p)) throw std::runtime_error("cannot open");
	mrpt::maps::CSimpleMap sm;
	mrpt::serialization::archiveFrom(f) >> sm;
	if (sm.size() == 0) throw std::runtime_error("no keyframes");
}

inline void loadByName(const std::filesystem::path& file)
{
	const std::string p = file.string(), name = file.filename().string();
	const std::string ext = file.extension().string();
	const std::string bytes = readFile(p);
	if (bytes.empty()) throw std::runtime_error("empty file");
	if (name == "grid.gridmap.gz")
		gbaram_apps::loadGridFile(p);
	else if (name == "topology.graphml")
	{
		std::istringstream in(bytes);
		mrpt_gbaram::TopologicalMap::readGraphML(in);
	}
	else if (name == "topology.dot")
	{
		if (bytes.rfind("}\n") != bytes.size() - 2) throw std::runtime_error("no closing brace");
	}
	else if (name == "trajectory.txt")
	{
		if (gbaram_apps::loadTrajectoryTxt(p).empty()) throw std::runtime_error("no poses");
	}
	else if (ext == ".png")
	{
		const std::string why = gbaram_apps::pngProblem(bytes);
		if (!why.empty()) throw std::runtime_error(why);
		mrpt::img::CImage img;
		if (!img.loadFromFile(p) || img.getWidth() == 0)
			throw std::runtime_error("CImage cannot decode it");
	}
	else if (name == "map.simplemap")
		loadSimpleMap(p);
	else if (name == "summary.json" || name == "live.json")
	{
		if (!nlohmann::json::parse(bytes).is_object()) throw std::runtime_error("not an object");
	}
	else if (ext == ".ini")
	{
		mrpt::config::CConfigFileMemory ini(bytes);
		std::vector<std::string> sections;
		ini.getAllSections(sections);
		if (sections.empty()) throw std::runtime_error("no section");
	}
}
}  // namespace mapfiles_detail

/** "" when `file` (named as the apps name their outputs) reads back
 * completely; else what is wrong. Unknown names: only "not empty". */
inline std::string mapFileProblem(const std::filesystem::path& file)
{
	try
	{
		mapfiles_detail::loadByName(file);
	}
	catch (const std::exception& e)
	{
		std::string what = e.what();
		return what.substr(0, what.find('\n'));
	}
	return "";
}

/** Names of the files in `dir` (not recursive), sorted. */
inline std::vector<std::string> filesIn(const std::filesystem::path& dir)
{
	std::vector<std::string> names;
	std::error_code ec;
	for (const auto& e : std::filesystem::directory_iterator(dir, ec))
		names.push_back(e.path().filename().string());
	std::sort(names.begin(), names.end());
	return names;
}

}  // namespace gbaram_test
