/* mrpt_gbaram — the topological layer in the SLAM pipeline (paper §II.B,
 * Algorithm 2): each fed scan, with the pose the SSGA gave it, is one input
 * of the multi-channel Bayesian ARAM; ARAM node j is place j of the
 * topological map, and a change of winner is an edge (added, or traversed
 * again). */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <optional>

namespace mrpt_gbaram
{
/** When scans are fed to the ARAM. INI section [TOPOLOGY]. */
struct TPlaceOptions : public mrpt::config::CLoadableOptions
{
	bool enabled = true;
	/** Feed a scan once the robot moved this far [m] or turned this much
	 * [rad] since the last fed one (0, 0: every scan). Not every scan: a
	 * robot that stands still would shrink a place's variances to the
	 * floor, and the next step would then fail vigilance. The measurements
	 * behind 0.25 m / 10 deg are in docs/ACCURACY.md ("Measurements behind
	 * the defaults"). */
	double feed_lin_distance = 0.25;
	double feed_ang_distance = mrpt::DEG2RAD(10.0);

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;
};

class PlaceLayer
{
   public:
	/** Default options, and the ARAM set-up the layer feeds:
	 * paperARAMOptions() (ARAMChannels.h), the paper's pose and laser
	 * channels. */
	PlaceLayer();
	/** The ARAM channels must be named "pose" and/or "laser" (encode()). */
	void setOptions(const TPlaceOptions& o, const TARAMOptions& aram);
	void clear();
	/** Starts from a saved map of places (e.g. topology.graphml): the ARAM
	 * nodes are the places' channels and counts, the topology is kept as
	 * it is; no current place. Throws std::invalid_argument naming the
	 * place when its channels do not fit the ARAM options (names, count,
	 * lengths). */
	void restore(const TopologicalMap& topo);

	/** Offers one scan at its estimated pose; returns the winning place
	 * when the scan was fed (Algorithm 2), nothing otherwise. */
	std::optional<std::size_t> observe(
		double t, const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan);

	/** The place that won the last fed scan. */
	std::optional<std::size_t> currentPlace() const { return current_; }
	/** The topological map, every place's ARAM prior brought up to date
	 * (eq. 17 renormalizes all priors at each input). */
	TopologicalMap topology() const;
	const BayesianARAM& aram() const { return aram_; }
	/** The ARAM input of a pose + scan (for place recognition). */
	ARAMInput encode(
		const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan) const;
	/** "Which place am I in": ARAM recognition only, no grid. */
	std::optional<std::size_t> recognize(
		const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan) const;

   private:
	void syncPlace(std::size_t j, double t, bool created);

	TPlaceOptions opts_;
	BayesianARAM aram_;
	TopologicalMap topo_;
	std::optional<mrpt::math::TPose2D> last_fed_;
	std::optional<std::size_t> current_;
};

}  // namespace mrpt_gbaram
