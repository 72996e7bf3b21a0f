/* mrpt_gbaram — the SLAM front end as an MRPT map builder: a drop-in where
 * mrpt::slam::CMetricMapBuilderICP is used. Each laser scan is aligned to
 * the occupancy grid by the SSGA (no odometry unless enabled) and then
 * inserted into the grid. */
#pragma once

#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/slam/CMetricMapBuilder.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/LoopCloser.h>
#include <mrpt_gbaram/topology/PlaceLayer.h>
#include <mrpt_gbaram/metric/MotionPrior.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstdint>
#include <optional>
#include <random>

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

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;
};

/** All options of the builder, one INI section each. */
struct TGBARAMParams
{
	/** Defaults. The ARAM differs from the paper's values (paperPreset()):
	 * with S_MAX = 1 and a variance floor of 1e-4 a place swallows a whole
	 * corridor (5 places on the 70 m simulated loop). Measured on that loop
	 * (3 laps): pose S_MAX = 1e-5 with the floor at sigma2_init gives 69
	 * places in lap 1, 9 more in laps 2-3, all later scans within 1 m of
	 * the place that won them. */
	TGBARAMParams();

	TBuilderOptions builder;  //!< [GBARAM]
	TGridOptions grid;	//!< [GRID]
	TSSGAOptions ssga;	//!< [SSGA]
	TMatcherOptions matcher;  //!< [MATCHER]
	TLoopClosureOptions loop;  //!< [LOOP_CLOSURE]
	TPlaceOptions topology;	 //!< [TOPOLOGY]
	TARAMOptions aram;	//!< [ARAM]

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c);
	void saveToConfigFile(mrpt::config::CConfigFileBase& c) const;
	void validate() const;
	/** The paper's method: Table I grid, literal eq. 6, mu = 1000,
	 * lambda = 500, no refinement, no recovery, insertion every scan. */
	static TGBARAMParams paperPreset();
	/** Section names used in INI files. */
	static std::vector<std::string> sectionNames();
};

/** What happened to one scan (for logs, progress and tests). */
struct ScanOutcome
{
	bool used = false;	//!< matched (or first scan) and added to trajectory
	bool inserted = false;	//!< inserted into the grid
	MatchResult match;
	BeamCounts beams;
};

class CMetricMapBuilderGBARAM : public mrpt::slam::CMetricMapBuilder
{
   public:
	CMetricMapBuilderGBARAM();
	explicit CMetricMapBuilderGBARAM(const TGBARAMParams& p);

	/** Sets all options (validated) and resets the map. */
	void setParams(const TGBARAMParams& p);
	const TGBARAMParams& params() const { return params_; }

	// ---- mrpt::slam::CMetricMapBuilder interface ----
	void initialize(
		const mrpt::maps::CSimpleMap& initialMap = mrpt::maps::CSimpleMap(),
		const mrpt::poses::CPosePDF* x0 = nullptr) override;
	mrpt::poses::CPose3DPDF::Ptr getCurrentPoseEstimation() const override;
	void processActionObservation(
		mrpt::obs::CActionCollection& action,
		mrpt::obs::CSensoryFrame& observations) override;
	void getCurrentlyBuiltMap(mrpt::maps::CSimpleMap& out_map) const override;
	unsigned int getCurrentlyBuiltMapSize() override;
	const mrpt::maps::CMultiMetricMap* getCurrentlyBuiltMetricMap() const override;
	void saveCurrentEstimationToImage(
		const std::string& file, bool formatEMF_BMP = true) override;

	/** Observation-only input (as CMetricMapBuilderICP::processObservation):
	 * 2D scans are processed, odometry observations feed the prior. */
	void processObservation(const mrpt::obs::CObservation::Ptr& obs);

	/** The core step: one scan, with the odometry pose at its time if
	 * known. Returns what was done. */
	ScanOutcome processScan(
		const mrpt::obs::CObservation2DRangeScan& scan,
		const std::optional<mrpt::poses::CPose2D>& odometry = std::nullopt);

	// ---- results ----
	const Trajectory& trajectory() const { return trajectory_; }
	mrpt::math::TPose2D currentPose() const { return pose_; }
	const GridMapper& mapper() const { return mapper_; }
	const mrpt::maps::COccupancyGridMap2D& grid() const { return mapper_.grid(); }
	/** Beams dropped (NaN, inf, <= 0, max range) over all scans. */
	const BeamCounts& beamCounts() const { return beam_counts_; }
	std::size_t scansProcessed() const { return scans_; }
	std::size_t scansSkipped() const { return skipped_; }
	std::size_t recoveries() const { return recoveries_; }
	/** The label of the laser in use (fixed by the first scan if unset). */
	const std::string& sensorLabel() const { return label_; }

	/** Logs every option in use (MRPT style), at INFO level. */
	void logOptions();

	/** Keyframes (pose graph nodes), with their current poses. */
	const std::vector<Keyframe>& keyframes() const { return kfs_; }
	std::size_t loopClosures() const { return loop_.loopClosures(); }
	std::size_t mapRebuilds() const { return rebuilds_; }

	/** The topological layer (Bayesian ARAM + map of places). */
	const PlaceLayer& places() const { return places_; }
	/** For each trajectory entry, the place that won it (the last fed
	 * scan's winner); -1 before the first place exists. */
	const std::vector<long>& scanPlaces() const { return scan_places_; }

   private:
	/** Adds a keyframe when the robot moved enough; returns whether the
	 * pose graph moved the map. */
	bool insertKeyframeIfNeeded(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t);
	void rebuildGrid();
	void recomputeTrajectory();
	void syncMetricMap();

	/** A scan's pose, kept relative to its keyframe so that it follows
	 * the keyframe when the graph is optimized. */
	struct ScanRef
	{
		double t;
		std::size_t kf;	 //!< keyframe index, or npos: `rel` is absolute
		mrpt::math::TPose2D rel;
	};

	TGBARAMParams params_;
	GridMapper mapper_;
	ScanMatcher matcher_;
	MotionPrior prior_;
	std::mt19937_64 rng_;
	mrpt::maps::CMultiMetricMap metric_map_;  //!< holds mapper_'s grid
	std::vector<Keyframe> kfs_;
	LoopCloser loop_;
	std::vector<ScanRef> scan_refs_;
	PlaceLayer places_;
	std::vector<long> scan_places_;
	std::size_t rebuilds_ = 0;

	mrpt::math::TPose2D pose_{0, 0, 0};
	mrpt::math::CMatrixDouble33 cov_;
	mrpt::math::TPose2D initial_pose_{0, 0, 0};
	std::optional<mrpt::math::TPose2D> last_insert_, last_keyframe_;
	std::optional<mrpt::poses::CPose2D> odometry_;	//!< latest odometry seen
	Trajectory trajectory_;
	BeamCounts beam_counts_;
	std::string label_;
	std::size_t scans_ = 0, skipped_ = 0, recoveries_ = 0;
};

}  // namespace mrpt_gbaram
