/* gbaram_apps — a map folder read back. See SavedMap.h. */
#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/io/SavedMap.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
mrpt::maps::CSimpleMap loadKeyframes(const std::string& path)
{
	std::error_code ec;
	if (!fs::is_regular_file(path, ec))
		throw std::runtime_error(
			path +
			": missing: the map's keyframe scans (an incomplete or older map folder: "
			"map the log again with gbaram-slam)");
	mrpt::io::CFileGZInputStream f;
	if (!f.open(path)) throw std::runtime_error(path + ": cannot open file");
	mrpt::maps::CSimpleMap sm;
	try
	{
		mrpt::serialization::archiveFrom(f) >> sm;
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(path + ": not an MRPT CSimpleMap: " + oneLineError(e));
	}
	return sm;
}

mrpt::obs::CObservation2DRangeScan::Ptr firstScan(const mrpt::maps::CSimpleMap& sm)
{
	for (std::size_t i = 0; i < sm.size(); i++)
	{
		const auto [pdf, sf] = sm.get(i);
		if (!sf) continue;
		for (const auto& o : *sf)
			if (auto s = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o)) return s;
	}
	return {};
}
}  // namespace

SavedMap loadSavedMap(const std::string& dir)
{
	SavedMap m;
	m.dir = dir;
	m.hybrid = loadHybridMap(dir);
	const std::string smFile = (fs::path(dir) / "map.simplemap").string();
	m.keyframes = loadKeyframes(smFile);
	m.laser = firstScan(m.keyframes);
	if (!m.laser) throw std::runtime_error(smFile + ": no 2D laser scan in the keyframes");
	const std::string topo = (fs::path(dir) / "topology.graphml").string();
	const auto& t = m.hybrid.topology;
	for (std::size_t j = 0; j < t.numPlaces(); j++)
		if (t.place(j).channels.empty())
			throw std::runtime_error(
				topo + ": place " + std::to_string(j) +
				" has no ARAM model (an older map folder: map the log again)");
	return m;
}

void checkSameLaser(
	const SavedMap& map, const mrpt::obs::CObservation2DRangeScan& scan, const std::string& where)
{
	const auto& ref = *map.laser;
	const std::string file = (fs::path(map.dir) / "map.simplemap").string();
	const std::string head = where + ": laser differs from the map's (" + file + "): ";
	if (scan.getScanSize() != ref.getScanSize())
		throw std::runtime_error(
			head + std::to_string(scan.getScanSize()) + " beams, the map's has " +
			std::to_string(ref.getScanSize()));
	if (std::abs(scan.aperture - ref.aperture) > mrpt::DEG2RAD(0.5))
		throw std::runtime_error(
			head + "field of view " + std::to_string(mrpt::RAD2DEG(scan.aperture)) +
			" deg, the map's is " + std::to_string(mrpt::RAD2DEG(ref.aperture)) + " deg");
}

void loadIntoBuilder(
	const SavedMap& map, mrpt_gbaram::CMetricMapBuilderGBARAM& builder, bool continueMapping)
{
	try
	{
		builder.loadMap(
			map.hybrid.grid, map.keyframes, map.hybrid.topology, map.hybrid.trajectory,
			map.hybrid.scan_places, continueMapping);
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(
			(fs::path(map.dir) / "topology.graphml").string() +
			": the places do not fit the [ARAM] options of the configuration: " + e.what());
	}
}

}  // namespace gbaram_apps
