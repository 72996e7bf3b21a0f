/* mrpt_gbaram — the map builder: scan in, SSGA match against the grid,
 * insertion, keyframes and loop closure, places. Its options are in
 * BuilderOptions.cpp and GbaramParams.cpp. See CMetricMapBuilderGBARAM.h. */
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/MapPicture.h>
#include <mrpt_gbaram/metric/Degeneracy.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrpt_gbaram
{
// ---------------------------------------------------------------- builder
CMetricMapBuilderGBARAM::CMetricMapBuilderGBARAM() : CMetricMapBuilderGBARAM(TGBARAMParams()) {}

CMetricMapBuilderGBARAM::CMetricMapBuilderGBARAM(const TGBARAMParams& p)
{
	setLoggerName("CMetricMapBuilderGBARAM");
	setParams(p);
}

void CMetricMapBuilderGBARAM::setParams(const TGBARAMParams& p)
{
	p.validate();
	params_ = p;
	mapper_.setOptions(p.grid);
	mapper_.setMemoryLimit(p.memoryLimitBytes());
	matcher_.setOptions(p.ssga, p.matcher);
	graph_.setOptions(p.loop, p.grid, p.ssga, p.matcher);
	places_.setOptions(p.topology, p.aram);
	prior_.configure(
		p.builder.use_odometry, p.builder.cv_damping, p.builder.cv_max_dt, p.builder.cv_max_speed,
		p.builder.cv_max_turn_rate, p.builder.cv_velocity_median_steps);
	gate_.configure(
		p.builder.odometry_gate_xy, p.builder.odometry_gate_phi,
		p.builder.odometry_jump_factor * p.builder.cv_max_speed,
		p.builder.odometry_jump_factor * p.builder.cv_max_turn_rate);
	offset_.configure(p.builder.odometry_max_time_offset);
	recheck_.configure(
		p.builder.odometry_recheck_drop, p.builder.odometry_recheck_share,
		p.builder.odometry_recheck_gap);
	gap_.setOptions(reloc_.options(), p.builder.relocalize_local_scans);
	initialize();
}

void CMetricMapBuilderGBARAM::initialize(
	const mrpt::maps::CSimpleMap& initialMap, const mrpt::poses::CPosePDF* x0)
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	mapper_.clear();
	metric_map_.maps.clear();
	metric_map_.maps.push_back(mapper_.gridPtr());
	prior_.reset();
	gate_.reset();
	recheck_.reset();
	offset_.reset();
	rng_.seed(params_.builder.seed);
	graph_.clear();
	scan_refs_.clear();
	places_.clear();
	scan_places_.clear();
	rebuilds_ = 0;
	trajectory_.clear();
	scan_covs_.clear();
	beam_counts_ = {};
	label_ = params_.builder.sensor_label;
	scans_ = skipped_ = recoveries_ = degenerate_ = 0;
	last_insert_.reset();
	last_keyframe_.reset();
	odometry_.reset();
	cov_.setDiagonal(1e-6);
	resetLocalization();

	initial_pose_ = {0, 0, 0};
	// An initial map: its scans go into the grid at their keyframe poses.
	for (std::size_t i = 0; i < initialMap.size(); i++)
	{
		const auto [pdf, sf] = initialMap.get(i);
		if (!pdf || !sf) continue;
		const auto pose = mrpt::poses::CPose2D(pdf->getMeanVal()).asTPose();
		for (const auto& o : *sf)
		{
			auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o);
			if (!scan) continue;
			if (label_.empty()) label_ = scan->sensorLabel;
			if (scan->sensorLabel != label_) continue;
			Keyframe kf;
			kf.t = mrpt::Clock::toDouble(scan->timestamp);
			kf.pose = pose;
			kf.beams = makeScanBeams(*scan, static_cast<float>(params_.grid.min_range));
			kf.scan = scan;
			mapper_.insert(*scan, kf.beams, pose);
			graph_.addKeyframe(std::move(kf), rng_, /*search=*/false);
			break;	// one scan per keyframe
		}
		initial_pose_ = pose;
		last_insert_ = last_keyframe_ = pose;
	}
	metric_map_.maps.clear();
	metric_map_.maps.push_back(mapper_.gridPtr());
	if (x0) initial_pose_ = mrpt::poses::CPose2D(x0->getMeanVal()).asTPose();
	pose_ = initial_pose_;
	// With a prior map, the first scan is matched, not inserted blindly.
	if (initialMap.size() > 0) prior_.update(0, pose_, std::nullopt);
}

ScanOutcome CMetricMapBuilderGBARAM::processScan(
	const mrpt::obs::CObservation2DRangeScan& scan,
	const std::optional<mrpt::poses::CPose2D>& odometry)
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	ScanOutcome out;
	if (label_.empty()) label_ = scan.sensorLabel;
	if (scan.sensorLabel != label_) return out;

	const ScanBeams beams = makeScanBeams(scan, static_cast<float>(params_.grid.min_range));
	out.beams = beams.counts;
	beam_counts_ += beams.counts;
	scans_++;
	const double t = mrpt::Clock::toDouble(scan.timestamp);
	auto done = afterGap(scan, beams, t, odometry);
	if (!done && (loc_.frozen || !loc_.localized)) done = localizeScan(scan, beams, t, odometry);
	if (done)
	{
		done->beams = beams.counts;
		return *done;
	}
	// The very first scan defines the map frame, unless a prior map exists:
	// then it is matched against that map around the initial pose.
	const bool startsMap = !prior_.hasPose();

	if (beams.size() < params_.builder.min_valid_beams)
	{
		skipScan(t, startsMap, odometry);
		return out;
	}

	if (startsMap)
	{
		pose_ = initial_pose_;
		out.match.pose = pose_;
		out.match.score = 1.0;
	}
	else
		out.match = matchScan(beams, t, odometry, &out.degeneracy);
	out.used = true;
	prior_.update(t, pose_, odometry);

	out.inserted = insertIfMoved(scan, beams, out.match.score);
	const bool mapMoved = insertKeyframeIfNeeded(scan, beams, t);
	// The scan's pose, relative to the newest keyframe (itself, if it just
	// became one).
	scan_refs_.push_back(refToNewestKeyframe(t));
	if (mapMoved)
		recomputeTrajectory();
	else
		trajectory_.push_back({t, pose_});
	scan_covs_.push_back(cov_);
	syncMetricMap();
	// Topological layer (Algorithm 2), fed with the corrected pose.
	places_.observe(t, pose_, scan);
	recordScanPlace();
	return out;
}

void CMetricMapBuilderGBARAM::skipScan(
	double t, bool startsMap, const std::optional<mrpt::poses::CPose2D>& odometry)
{
	// Too little to match: keep the prediction, insert nothing.
	skipped_++;
	if (!startsMap) pose_ = prior_.predict(t, odometry);
	if (graph_.empty())
		scan_refs_.push_back({t, std::string::npos, pose_});
	else
		scan_refs_.push_back(refToNewestKeyframe(t));
	trajectory_.push_back({t, pose_});
	scan_covs_.push_back(cov_);
	recordScanPlace();
}

MatchResult CMetricMapBuilderGBARAM::matchScan(
	const ScanBeams& beams, double t, const std::optional<mrpt::poses::CPose2D>& odometry,
	Degeneracy* degeneracy, const GridMapper* reference)
{
	const GridMapper& map = reference ? *reference : mapper_;
	const auto& b = params_.builder;
	// Odometry is a prior only while it is plausible (OdometryGate.h).
	const bool gated = b.odometry_gate && prior_.usesOdometry(odometry);
	const bool useOdo = prior_.usesOdometry(odometry) &&
		(!gated || gate_.accept(*odometry - *prior_.lastOdometry(), t - prior_.lastTime()));
	const auto odo = useOdo ? odometry : std::nullopt;
	const auto predicted = prior_.predict(t, odo);
	const double trust = useOdo && gated ? gate_.trust() : 1.0;
	std::vector<mrpt::math::TPose2D> seeds;
	// The zero-motion hypothesis: constant velocity overshoots when the
	// robot stops or turns back. With odometry that disagreed lately, also
	// the laser-only hypotheses.
	if (b.seed_zero_motion && (!useOdo || trust < 1.0)) seeds.push_back(prior_.lastPose());
	if (useOdo && trust < 1.0) seeds.push_back(prior_.predict(t, std::nullopt));
	MatchResult m = matcher_.match(map, beams, predicted, rng_, seeds, useOdo, trust);
	const auto cv = useOdo ? prior_.predict(t, std::nullopt) : predicted;
	if (useOdo && recheck_.needed(m.score, std::hypot(cv.x - predicted.x, cv.y - predicted.y)))
	{
		// The laser alone, from the same centre and the odometry-free guesses;
		// on its own random stream, so that a recheck not taken changes nothing.
		seeds.push_back(cv);
		seeds.push_back(prior_.lastPose());
		std::mt19937_64 rng = rng_;
		MatchResult laser = matcher_.match(map, beams, predicted, rng, seeds, false);
		const bool take = recheck_.prefer(laser.score, m.score);
		MRPT_LOG_DEBUG_FMT(
			"scan %zu: odometry recheck, held %.3f laser %.3f%s", scans_, m.score, laser.score,
			take ? " (laser kept)" : "");
		if (take)
		{
			m = std::move(laser);
			rng_ = rng;
		}
	}
	recheck_.observe(m.score);
	// Along a degenerate scan's flat direction the prediction is trusted.
	const Degeneracy d = measureDegeneracy(
		map, beams, m.pose, params_.grid.field_sigma, b.degeneracy_ratio);
	if (d.degenerate) degenerate_++;
	if (degeneracy) *degeneracy = d;
	using DP = TBuilderOptions::DegeneracyPrior;
	if (d.degenerate &&
		(b.degeneracy_prior == DP::Always || (useOdo && b.degeneracy_prior == DP::Odometry)))
		m.pose = keepConstrained(m.pose, predicted, d);
	if (useOdo && gated) gate_.observe(m.pose, predicted, d);
	offset_.add(t, m.pose.phi, odometry);
	pose_ = m.pose;
	cov_ = m.cov;
	if (m.recovered) recoveries_++;
	MRPT_LOG_DEBUG_FMT(
		"scan %zu t=%.3f score=%.3f evals=%u%s%s odometry trust %.2f", scans_, t, m.score,
		m.evaluations, m.recovered ? " (wide search)" : "", d.degenerate ? " (degenerate)" : "",
		useOdo ? trust : 0.0);
	return m;
}

bool CMetricMapBuilderGBARAM::insertIfMoved(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double score)
{
	const bool movedEnough = !last_insert_ ||
		std::hypot(pose_.x - last_insert_->x, pose_.y - last_insert_->y) >=
			params_.builder.insertion_lin_distance ||
		std::abs(mrpt::math::wrapToPi(pose_.phi - last_insert_->phi)) >=
			params_.builder.insertion_ang_distance;
	if (!(options.enableMapUpdating && movedEnough && score >= params_.builder.min_insert_score &&
		  (score < params_.builder.max_insert_score || params_.builder.max_insert_score >= 1.0)))
		return false;
	mapper_.insert(scan, beams, pose_);
	last_insert_ = pose_;
	return true;
}

CMetricMapBuilderGBARAM::ScanRef CMetricMapBuilderGBARAM::refToNewestKeyframe(double t) const
{
	return {
		t, graph_.size() - 1,
		(mrpt::poses::CPose2D(pose_) - mrpt::poses::CPose2D(graph_.newest().pose)).asTPose()};
}

void CMetricMapBuilderGBARAM::recordScanPlace()
{
	scan_places_.push_back(
		places_.currentPlace() ? static_cast<long>(*places_.currentPlace()) : -1);
}

bool CMetricMapBuilderGBARAM::insertKeyframeIfNeeded(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t)
{
	const auto& b = params_.builder;
	if (last_keyframe_ &&
		std::hypot(pose_.x - last_keyframe_->x, pose_.y - last_keyframe_->y) <
			b.keyframe_lin_distance &&
		std::abs(mrpt::math::wrapToPi(pose_.phi - last_keyframe_->phi)) < b.keyframe_ang_distance)
		return false;
	Keyframe kf{t, pose_, beams, mrpt::obs::CObservation2DRangeScan::Create(scan)};
	last_keyframe_ = pose_;

	const auto c = graph_.addKeyframe(std::move(kf), rng_);
	if (c.loop.tried)
		MRPT_LOG_DEBUG_FMT(
			"keyframe %zu: loop candidate %zu score %.3f%s%s", graph_.size() - 1, c.loop.candidate,
			c.loop.score, c.loop.closed ? " -> closed" : "",
			c.loop.reason.empty() ? "" : (": " + c.loop.reason).c_str());
	if (!c.warning.empty()) MRPT_LOG_WARN(c.warning);
	if (!c.moved) return false;
	// The optimizer moved the keyframes: the robot moves with the newest.
	const auto before = pose_;
	pose_ = graph_.newest().pose;
	last_keyframe_ = pose_;
	prior_.relocate(before, pose_);
	if (last_insert_) last_insert_ = pose_;
	if (c.rebuild && options.enableMapUpdating)
	{
		MRPT_LOG_DEBUG_FMT(
			"loop closure moved the map by up to %.3f m: re-building the grid", c.max_correction);
		rebuildGrid();
	}
	return true;
}

void CMetricMapBuilderGBARAM::rebuildGrid()
{
	mapper_.clear();
	for (const auto& kf : graph_.keyframes()) mapper_.insert(*kf.scan, kf.beams, kf.pose);
	mapper_.rebuildField(static_cast<float>(params_.loop.rebuild_field_min_value));
	rebuilds_++;
	syncMetricMap();
}

void CMetricMapBuilderGBARAM::recomputeTrajectory()
{
	trajectory_.resize(scan_refs_.size());
	for (std::size_t i = 0; i < scan_refs_.size(); i++)
	{
		const auto& r = scan_refs_[i];
		trajectory_[i].t = r.t;
		trajectory_[i].pose = r.kf == std::string::npos
			? r.rel
			: (mrpt::poses::CPose2D(graph_.keyframes()[r.kf].pose) + mrpt::poses::CPose2D(r.rel))
				  .asTPose();
	}
}

void CMetricMapBuilderGBARAM::syncMetricMap()
{
	if (metric_map_.maps.empty() || metric_map_.maps[0] != mapper_.gridPtr())
	{
		metric_map_.maps.clear();
		metric_map_.maps.push_back(mapper_.gridPtr());
	}
}

void CMetricMapBuilderGBARAM::logOptions()
{
	std::stringstream ss;
	params_.builder.dumpToTextStream(ss);
	params_.grid.dumpToTextStream(ss);
	params_.ssga.dumpToTextStream(ss);
	params_.matcher.dumpToTextStream(ss);
	params_.loop.dumpToTextStream(ss);
	params_.topology.dumpToTextStream(ss);
	params_.aram.dumpToTextStream(ss);
	MRPT_LOG_INFO_STREAM("Options in use:\n" << ss.str());
}

}  // namespace mrpt_gbaram
