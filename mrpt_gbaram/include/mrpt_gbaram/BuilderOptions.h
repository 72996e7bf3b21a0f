/* mrpt_gbaram — options of the map builder itself (CMetricMapBuilderGBARAM):
 * motion prior, insertion and keyframe thresholds, sensor, seed. INI
 * section [GBARAM]. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/core/bits_math.h>

#include <cstdint>
#include <string>

namespace mrpt_gbaram
{
/** Builder options. INI section [GBARAM]; angles in degrees in the file. */
struct TBuilderOptions : public mrpt::config::CLoadableOptions
{
	/** Use the odometry increment as motion prior when the input has it.
	 * Default off: the paper localizes without odometry. */
	bool use_odometry = false;
	/** Constant-velocity prior: fraction of the last step extrapolated, and
	 * the longest gap extrapolated over [s]. */
	double cv_damping = 1.0;
	double cv_max_dt = 1.0;
	/** Caps of the constant-velocity estimate [m/s], [rad/s]. */
	double cv_max_speed = 1.5;
	double cv_max_turn_rate = mrpt::DEG2RAD(120.0);
	/** Constant-velocity prior: the translation velocity is the median of
	 * the last this many steps' (1: the last step's), so one match that
	 * slid (a person close to the laser, a bare corridor) is not
	 * extrapolated into the next searches. In [1, 9]. 5 by default (the
	 * paper preset: 1); docs/ACCURACY.md has the figures. */
	unsigned cv_velocity_median_steps = 5;
	/** Also seed the SSGA with the last pose (the robot stopped). */
	bool seed_zero_motion = true;
	/** Insert a scan into the grid only after moving this much since the
	 * last insertion [m], [rad] (0, 0: every scan). */
	double insertion_lin_distance = 0.10;
	double insertion_ang_distance = mrpt::DEG2RAD(3.0);
	/** Add a keyframe to the CSimpleMap after this much motion [m], [rad]. */
	double keyframe_lin_distance = 0.5;
	double keyframe_ang_distance = mrpt::DEG2RAD(20.0);
	/** Scans with fewer valid beams are not matched nor inserted. */
	unsigned min_valid_beams = 10;
	/** A match scoring below this (fitness / beams) is not inserted. */
	double min_insert_score = 0.0;
	/** A match scoring at or above this is not inserted either: the scan
	 * adds nothing the map does not already hold, and on a revisit the old
	 * map (consistent with itself) is kept free of a second, drifted copy
	 * of the same walls. 1: insert regardless. */
	double max_insert_score = 1.0;
	/** The laser to use (empty: the first 2D scan seen fixes it). */
	std::string sensor_label;
	/** Seed of the one random generator; same seed, same map. */
	uint64_t seed = 1;
	/** Memory budget [MiB]: options whose start-up needs exceed it are
	 * refused (memoryEstimate(), GbaramParams.h), and a map that would
	 * grow past it stops the run (GridMapper::MemoryLimitExceeded). */
	unsigned memory_limit_mb = 2048;
	/** Degenerate geometry (Degeneracy.h): a scan whose fitness curvature
	 * ratio (smaller / larger eigenvalue, translation) is below this is
	 * degenerate (0: never). Along its flat direction the pose is the
	 * prediction's: when the prediction comes from odometry (Odometry, the
	 * default), from either prior (Always), or never (Never: only counted).
	 * Never is the default: Always made Intel and ACES worse without
	 * odometry (seed 1: 2.05 -> 2.35 m, 0.18 -> 0.56 m), and Odometry, with
	 * the gate below, made Intel with odometry worse (seed 1: 0.036 ->
	 * 0.359 m; docs/ACCURACY.md). */
	enum class DegeneracyPrior
	{
		Never,
		Odometry,
		Always
	};
	double degeneracy_ratio = 0.05;
	DegeneracyPrior degeneracy_prior = DegeneracyPrior::Never;
	/** Odometry gate on (OdometryGate.h). Off by default, for the same
	 * Intel figure as above: off, odometry is the prior as before. */
	bool odometry_gate = false;
	/** Odometry gate (OdometryGate.h): the disagreement per scan between
	 * match and odometry prediction beyond which the odometry prior weighs
	 * less [m], [rad]; and increments faster than odometry_jump_factor x
	 * cv_max_speed (or cv_max_turn_rate) are refused as jumps. */
	double odometry_gate_xy = 0.15;
	double odometry_gate_phi = mrpt::DEG2RAD(2.0);
	double odometry_jump_factor = 4.0;
	/** Odometry recheck (OdometryRecheck.h): a match held by the odometry
	 * prior that scores odometry_recheck_drop below the recent level is
	 * matched again without it (0: never), and that match is kept when it
	 * removes the share odometry_recheck_share of the held one's misfit. */
	double odometry_recheck_drop = 0.03;
	double odometry_recheck_share = 0.5;
	/** ... and also when the odometry and the constant-velocity predictions
	 * are this far apart [m] (0: only on a score drop). */
	double odometry_recheck_gap = 0.1;
	/** The odometry-scan time offset is searched within +-this [s]. */
	double odometry_max_time_offset = 1.0;
	/** A gap longer than this [s] between two scans (a link outage; the
	 * robot may have moved): the motion prior is not trusted, mapping
	 * pauses and the robot is re-localized on the map built so far
	 * (GapRelocalizer.h) within gap x cv_max_speed of the last pose, then
	 * on the whole map after relocalize_local_scans scans (0: at once).
	 * 0 (the default): off, the prior bridges any gap; gbaram-slam-live
	 * uses 1 s unless its INI sets the key (kLiveGapRelocalizeS). Off by
	 * default offline: Intel has 221 gaps over 1 s, ACES one (the robot
	 * hardly moved in them), and re-localizing there leaves scans without
	 * a pose (Intel: 841 of 2984 relations missing). */
	double relocalize_after_gap_s = 0.0;
	unsigned relocalize_local_scans = 20;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;
	/** degeneracy_prior as written in the INI file. */
	std::string degeneracyPriorName() const;

   private:
	void loadTrackingKeys(const mrpt::config::CConfigFileBase& c, const std::string& s);
	void saveTrackingKeys(mrpt::config::CConfigFileBase& c, const std::string& s) const;
};

}  // namespace mrpt_gbaram
