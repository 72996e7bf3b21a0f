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
#include <mrpt_gbaram/BuilderOptions.h>
#include <mrpt_gbaram/GbaramParams.h>
#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/localize/GapRelocalizer.h>
#include <mrpt_gbaram/localize/GlobalLocalizer.h>
#include <mrpt_gbaram/localize/LocalizationStatus.h>
#include <mrpt_gbaram/localize/MapTrack.h>
#include <mrpt_gbaram/metric/Degeneracy.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/Keyframe.h>
#include <mrpt_gbaram/metric/KeyframeGraph.h>
#include <mrpt_gbaram/metric/MotionPrior.h>
#include <mrpt_gbaram/metric/OdometryGate.h>
#include <mrpt_gbaram/metric/OdometryRecheck.h>
#include <mrpt_gbaram/metric/OdometryTimeOffset.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include <mrpt_gbaram/topology/PlaceLayer.h>

#include <cstdint>
#include <optional>
#include <random>

namespace mrpt_gbaram
{
/** What happened to one scan (for logs, progress and tests). */
struct ScanOutcome
{
	bool used = false;	//!< matched (or first scan) and added to trajectory
	bool inserted = false;	//!< inserted into the grid
	MatchResult match;
	/** The fitness's curvature at the match (Degeneracy.h); the default
	 * (ratio 1, not degenerate) for the first scan. */
	Degeneracy degeneracy;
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
		mrpt::obs::CActionCollection& action, mrpt::obs::CSensoryFrame& observations) override;
	void getCurrentlyBuiltMap(mrpt::maps::CSimpleMap& out_map) const override;
	unsigned int getCurrentlyBuiltMapSize() override;
	const mrpt::maps::CMultiMetricMap* getCurrentlyBuiltMetricMap() const override;
	void saveCurrentEstimationToImage(const std::string& file, bool formatEMF_BMP = true) override;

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
	/** For each trajectory entry, the covariance of its pose (x [m], y [m],
	 * phi [rad]) when the scan was matched: the spread of the better half
	 * of the final SSGA population (MatchResult::cov, floored by eq. 5's
	 * beta, so positive definite). The first scan, which defines the map
	 * frame, has 1e-6 on the diagonal; a scan skipped for too few beams
	 * repeats the previous one. Loop closure moves poses, not these. */
	const std::vector<mrpt::math::CMatrixDouble33>& scanCovariances() const { return scan_covs_; }
	mrpt::math::TPose2D currentPose() const { return pose_; }
	const GridMapper& mapper() const { return mapper_; }
	const mrpt::maps::COccupancyGridMap2D& grid() const { return mapper_.grid(); }
	/** Beams dropped (NaN, inf, <= 0, max range) over all scans. */
	const BeamCounts& beamCounts() const { return beam_counts_; }
	std::size_t scansProcessed() const { return scans_; }
	std::size_t scansSkipped() const { return skipped_; }
	std::size_t recoveries() const { return recoveries_; }
	/** Matched scans whose fitness was flat along one direction
	 * (TBuilderOptions::degeneracy_ratio). */
	std::size_t degenerateScans() const { return degenerate_; }
	/** The odometry gate: increments refused as jumps, scans matched with
	 * the odometry prior weighed down. */
	const OdometryGate& odometryGate() const { return gate_; }
	const OdometryRecheck& odometryRecheck() const { return recheck_; }
	/** The constant odometry-scan time offset [s] seen so far (positive:
	 * the odometry lags); none without odometry or without enough turns. */
	std::optional<double> odometryTimeOffset() const { return offset_.estimate(); }
	/** The label of the laser in use (fixed by the first scan if unset). */
	const std::string& sensorLabel() const { return label_; }

	/** Logs every option in use (MRPT style), at INFO level. */
	void logOptions();

	/** Keyframes (pose graph nodes), with their current poses. */
	const std::vector<Keyframe>& keyframes() const { return graph_.keyframes(); }
	/** The keyframe graph: keyframes, their edges, loop closures. */
	const KeyframeGraph& keyframeGraph() const { return graph_; }
	std::size_t loopClosures() const { return graph_.loopClosures(); }
	std::size_t mapRebuilds() const { return rebuilds_; }

	/** The topological layer (Bayesian ARAM + map of places). */
	const PlaceLayer& places() const { return places_; }
	/** For each trajectory entry, the place that won it (the last fed
	 * scan's winner); -1 before the first place exists. */
	const std::vector<long>& scanPlaces() const { return scan_places_; }

	// ---- a known map: localization, re-localization, continued mapping
	// (CMetricMapBuilderGBARAMLocalize.cpp) ----
	/** [LOCALIZATION] options of the global search and lost-track test. */
	void setLocalizationOptions(const TLocalizationOptions& o);
	const TLocalizationOptions& localizationOptions() const { return reloc_.options(); }
	/** Starts from a saved map, not localized: the grid as it is, the
	 * keyframes (one 2D scan per entry, at its pose), the places with their
	 * ARAM models (restored, ids kept) and the map's trajectory with the
	 * place of each pose (the global search's centres). continueMapping
	 * false: localization only (setLocalizationOnly(true)), trajectory()
	 * holds the new scans only. true: once localized the builder maps on,
	 * and trajectory() / scanPlaces() start with the saved ones. The next
	 * scans run the global search (relocalize()) unless relocalize(pose)
	 * is called. Throws std::invalid_argument when the places do not fit
	 * the [ARAM] options. */
	void loadMap(
		const mrpt::maps::COccupancyGridMap2D& grid, const mrpt::maps::CSimpleMap& keyframes,
		const TopologicalMap& topology, const Trajectory& trajectory,
		const std::vector<long>& scanPlaces, bool continueMapping);
	/** Localization only: the map is frozen (no grid insertion, keyframes,
	 * places); each scan is matched on the grid and gets the place the ARAM
	 * recognizes. A lost track starts the global search. */
	void setLocalizationOnly(bool on);
	bool localizationOnly() const { return loc_.frozen; }
	/** Forgets the pose: the next scans run the global search; they have
	 * no pose (no trajectory entry) until the fix. */
	void relocalize();
	/** The pose is known (e.g. given by the user): the next scan is
	 * matched around it. */
	void relocalize(const mrpt::math::TPose2D& pose);
	bool isLocalized() const { return loc_.localized; }
	const LocalizationStatus& localizationStatus() const { return loc_; }
	const GlobalLocalizer& globalLocalizer() const { return reloc_; }

	// ---- a gap in the scans (CMetricMapBuilderGBARAMGap.cpp) ----
	/** Gaps longer than [GBARAM] relocalize_after_gap_s and the
	 * re-localizations after them. After such a gap the motion prior is not
	 * trusted: mapping pauses and the robot is searched on the map built so
	 * far (GapRelocalizer.h), near the last pose first, then everywhere;
	 * the scans until the fix have no pose (no trajectory entry) and are
	 * not mapped. */
	const GapRelocalizationStats& gapRelocalization() const { return gap_.stats(); }
	/** Searching after a gap (isLocalized() is false meanwhile). */
	bool relocalizingAfterGap() const { return gap_.active(); }
	const GapRelocalizer& gapRelocalizer() const { return gap_; }

   private:
	/** A scan's pose, kept relative to its keyframe so that it follows
	 * the keyframe when the graph is optimized. */
	struct ScanRef
	{
		double t;
		std::size_t kf;	 //!< keyframe index, or npos: `rel` is absolute
		mrpt::math::TPose2D rel;
	};

	/** A scan with too few beams: the pose is the prediction, nothing is
	 * inserted. */
	void skipScan(double t, bool startsMap, const std::optional<mrpt::poses::CPose2D>& odometry);
	/** SSGA match around the motion prior's prediction; sets the pose and,
	 * if given, `degeneracy` (the fitness's curvature at the match). */
	MatchResult matchScan(
		const ScanBeams& beams, double t, const std::optional<mrpt::poses::CPose2D>& odometry,
		Degeneracy* degeneracy = nullptr, const GridMapper* reference = nullptr);
	/** Inserts the scan at the current pose when the robot moved enough
	 * since the last insertion and the score is in the insertion range. */
	bool insertIfMoved(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double score);
	/** Adds a keyframe when the robot moved enough; returns whether the
	 * pose graph moved the map. */
	bool insertKeyframeIfNeeded(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t);
	/** The current pose at time t, relative to the newest keyframe. */
	ScanRef refToNewestKeyframe(double t) const;
	/** Appends the current place to scanPlaces(). */
	void recordScanPlace();
	void rebuildGrid();
	/** A scan while frozen or not localized. nullopt: the builder just got
	 * a fix and maps on, the scan goes the usual way. */
	std::optional<ScanOutcome> localizeScan(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry);
	void acceptFix(double t, const std::optional<mrpt::poses::CPose2D>& odometry);
	/** A localized scan on the frozen map: matched on the saved map or the
	 * local submap (MapTrack), the lost-track count updated. */
	void trackScan(
		const ScanBeams& beams, double t, const std::optional<mrpt::poses::CPose2D>& odometry,
		ScanOutcome& out);
	/** Off the map's edge, where the saved map has cells again: searches
	 * on it around the current pose; true (and the pose moved) when the
	 * map supports the result (MapTrack::rejoinDue()). */
	bool rejoinMap(const ScanBeams& beams);
	/** Appends the pose of a scan on the frozen map, with its place. */
	void appendFrozenPose(double t, const mrpt::obs::CObservation2DRangeScan& scan);
	void resetLocalization();
	/** A scan after a gap, while not found again. nullopt: no gap, or the
	 * fix was found on this scan, which goes the usual way. */
	std::optional<ScanOutcome> afterGap(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry);
	void startGapSearch(double t, double gap);
	/** Sets the MapTrack's options from [LOCALIZATION], [GRID], [GBARAM]. */
	void configureTrack();
	void recomputeTrajectory();
	void syncMetricMap();

	TGBARAMParams params_;
	GridMapper mapper_;
	ScanMatcher matcher_;
	MotionPrior prior_;
	OdometryGate gate_;
	OdometryRecheck recheck_;
	OdometryTimeOffset offset_;
	std::mt19937_64 rng_;
	mrpt::maps::CMultiMetricMap metric_map_;  //!< holds mapper_'s grid
	KeyframeGraph graph_;  //!< owns the keyframes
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
	std::vector<mrpt::math::CMatrixDouble33> scan_covs_;  //!< one per trajectory_ entry
	BeamCounts beam_counts_;
	std::string label_;
	std::size_t scans_ = 0, skipped_ = 0, recoveries_ = 0, degenerate_ = 0;
	GlobalLocalizer reloc_;
	MapTrack track_;  //!< localization only: the saved map or the local submap
	LocalizationStatus loc_;
	std::optional<mrpt::math::TPose2D> pose_hint_;
	unsigned low_score_run_ = 0;
	GapRelocalizer gap_;
	std::optional<double> last_scan_t_;	 //!< the last scan's time (gaps)
};

}  // namespace mrpt_gbaram
