/* gbaram_apps — a gbaram-slam map folder read back for localization and
 * continued mapping: the hybrid map (HybridMap.h) and the keyframes
 * (map.simplemap: MRPT CSimpleMap, gzip, one 2D scan per entry at its
 * pose). The places' ARAM models are in topology.graphml. Nothing in the
 * folder is ever written. */
#pragma once

#include <gbaram_apps/io/HybridMap.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <string>

namespace gbaram_apps
{
struct SavedMap
{
	std::string dir;
	HybridMap hybrid;
	mrpt::maps::CSimpleMap keyframes;
	/** The laser of the map (the first keyframe's scan). */
	mrpt::obs::CObservation2DRangeScan::Ptr laser;
};

/** Reads loadHybridMap(dir) and dir/map.simplemap. Throws
 * std::runtime_error, one line naming the file: missing folder or file
 * (a folder of an older version without keyframes or place models says
 * so), not MRPT data, no keyframe scan, a place without an ARAM model. */
SavedMap loadSavedMap(const std::string& dir);

/** Throws std::runtime_error "<where>: laser differs from the map's
 * (<file>): ..." when `scan` has another beam count or field of view
 * (more than 0.5 deg apart) than the map's laser. */
void checkSameLaser(
	const SavedMap& map, const mrpt::obs::CObservation2DRangeScan& scan, const std::string& where);

/** map into the builder (CMetricMapBuilderGBARAM::loadMap); a place model
 * that does not fit the builder's [ARAM] options becomes
 * std::runtime_error "<dir>/topology.graphml: ...". */
void loadIntoBuilder(
	const SavedMap& map, mrpt_gbaram::CMetricMapBuilderGBARAM& builder, bool continueMapping);

}  // namespace gbaram_apps
