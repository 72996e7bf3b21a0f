/* mrpt_gbaram — the builder on a known map: loading a saved map,
 * localization only (a frozen map), the global search when not localized
 * and the lost-track test. See CMetricMapBuilderGBARAM.h. */
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cmath>

namespace mrpt_gbaram
{
void CMetricMapBuilderGBARAM::resetLocalization()
{
	loc_ = LocalizationStatus();
	pose_hint_.reset();
	low_score_run_ = 0;
	reloc_.reset();
	gap_.clear();
	last_scan_t_.reset();
	configureTrack();
}

void CMetricMapBuilderGBARAM::configureTrack()
{
	const auto& b = params_.builder;
	track_.setOptions(
		reloc_.options(), params_.grid, b.insertion_lin_distance, b.insertion_ang_distance);
}

void CMetricMapBuilderGBARAM::setLocalizationOptions(const TLocalizationOptions& o)
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	reloc_.setOptions(o);
	gap_.setOptions(o, params_.builder.relocalize_local_scans);
	configureTrack();
}

void CMetricMapBuilderGBARAM::loadMap(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt::maps::CSimpleMap& keyframes,
	const TopologicalMap& topology, const Trajectory& trajectory,
	const std::vector<long>& scanPlaces, bool continueMapping)
{
	initialize();
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	mapper_.setGrid(grid);
	syncMetricMap();
	for (std::size_t i = 0; i < keyframes.size(); i++)
	{
		const auto [pdf, sf] = keyframes.get(i);
		if (!pdf || !sf) continue;
		for (const auto& o : *sf)
		{
			auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o);
			if (!scan) continue;
			Keyframe kf;
			kf.t = mrpt::Clock::toDouble(scan->timestamp);
			kf.pose = mrpt::poses::CPose2D(pdf->getMeanVal()).asTPose();
			kf.beams = makeScanBeams(*scan, static_cast<float>(params_.grid.min_range));
			kf.scan = scan;
			graph_.addKeyframe(std::move(kf), rng_, /*search=*/false);
			break;	// one scan per keyframe
		}
	}
	places_.restore(topology);
	reloc_.setSearchCentres(trajectory, scanPlaces, topology);
	if (continueMapping)
	{
		trajectory_ = trajectory;
		for (const auto& e : trajectory)
		{
			scan_refs_.push_back({e.t, std::string::npos, e.pose});
			scan_covs_.push_back(cov_);
		}
		scan_places_ = scanPlaces;
		scan_places_.resize(trajectory_.size(), -1);
	}
	loc_.frozen = !continueMapping;
	loc_.localized = false;
}

void CMetricMapBuilderGBARAM::setLocalizationOnly(bool on)
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	// A map built here: the global search looks along its own trajectory.
	if (on && !loc_.frozen) reloc_.setSearchCentres(trajectory_, scan_places_, places_.topology());
	if (on && gap_.active())
	{
		gap_.stop();  // the search goes on as localization's own
		loc_.localized = false;
	}
	loc_.frozen = on;
}

void CMetricMapBuilderGBARAM::relocalize()
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	loc_.localized = false;
	pose_hint_.reset();
	reloc_.reset();
	gap_.stop();
}

void CMetricMapBuilderGBARAM::relocalize(const mrpt::math::TPose2D& pose)
{
	std::lock_guard<std::mutex> lock(critZoneChangingMap);
	loc_.localized = false;
	pose_hint_ = pose;
	reloc_.reset();
	gap_.stop();
}

void CMetricMapBuilderGBARAM::acceptFix(double t, const std::optional<mrpt::poses::CPose2D>& odo)
{
	loc_.localized = true;
	if (!loc_.first_fix_t) loc_.first_fix_t = t;
	low_score_run_ = 0;
	track_.reset();
	cov_.setDiagonal(1e-6);
	prior_.reset();
	prior_.update(t, pose_, odo);
	// Mapping goes on from here: the next insertion and keyframe now.
	last_insert_.reset();
	last_keyframe_.reset();
	MRPT_LOG_INFO_FMT(
		"localized at t=%.3f: (%.3f, %.3f, %.1f deg)", t, pose_.x, pose_.y,
		mrpt::RAD2DEG(pose_.phi));
}

void CMetricMapBuilderGBARAM::appendFrozenPose(
	double t, const mrpt::obs::CObservation2DRangeScan& scan)
{
	trajectory_.push_back({t, pose_});
	scan_refs_.push_back({t, std::string::npos, pose_});
	scan_covs_.push_back(cov_);
	const auto place = places_.recognize(pose_, scan);
	scan_places_.push_back(place ? static_cast<long>(*place) : -1);
}

bool CMetricMapBuilderGBARAM::rejoinMap(const ScanBeams& beams)
{
	// Back where the map has cells: matched on the saved map around the
	// local track's pose (the SSGA, its wide search if the fit is poor);
	// taken only when the map supports the result and does not contradict
	// it (a look-alike corridor fits the walls but not the open space).
	const MatchResult m = matcher_.match(mapper_, beams, pose_, rng_);
	const auto& o = reloc_.options();
	if (m.score < o.map_support) return false;
	const ScanAgreement a = scanAgreement(
		mapper_.grid(), beams, m.pose, o.agreement_margin, kAgreementBeams);
	if (a.coverage() < o.min_coverage || a.contradiction() > o.max_contradiction) return false;
	pose_ = m.pose;
	cov_ = m.cov;
	return true;
}

void CMetricMapBuilderGBARAM::trackScan(
	const ScanBeams& beams, double t, const std::optional<mrpt::poses::CPose2D>& odometry,
	ScanOutcome& out)
{
	// On the saved map where it supports the scan, else on the local submap
	// of the last scans (MapTrack.h).
	const bool offMap = track_.offMap();
	out.match = matchScan(beams, t, odometry, &out.degeneracy, &track_.reference(mapper_));
	bool bad = track_.badScan(mapper_, beams, pose_, out.match.score);
	if (offMap && track_.rejoinDue(bad) && rejoinMap(beams))
	{
		out.match.pose = pose_;
		out.match.score = mapper_.fitness(beams, pose_) / static_cast<double>(beams.size());
		bad = track_.badScan(mapper_, beams, pose_, out.match.score);
	}
	prior_.update(t, pose_, odometry);
	low_score_run_ = bad ? low_score_run_ + 1 : 0;
	loc_.offmap_scans += offMap ? 1 : 0;
}

std::optional<ScanOutcome> CMetricMapBuilderGBARAM::localizeScan(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
	const std::optional<mrpt::poses::CPose2D>& odometry)
{
	ScanOutcome out;
	if (!loc_.first_scan_t) loc_.first_scan_t = t;
	if (beams.size() < params_.builder.min_valid_beams)
	{
		skipped_++;
		if (!loc_.localized) loc_.unposed_scans++;
		return out;
	}
	if (!loc_.localized)
	{
		if (pose_hint_)
		{
			// A given pose: searched around (it may be rough).
			pose_ = reloc_.searchNear(mapper_, matcher_, beams, *pose_hint_, rng_).pose;
			pose_hint_.reset();
		}
		else
		{
			const auto step = reloc_.step(
				mapper_, matcher_, places_, scan, beams, t, odometry, rng_);
			loc_.searches += step.searched ? 1 : 0;
			if (!step.fix)
			{
				loc_.unposed_scans++;
				return out;
			}
			pose_ = *step.fix;
			loc_.relocalizations++;
		}
		acceptFix(t, odometry);
		if (!loc_.frozen) return std::nullopt;	// maps on: the usual way
		out.match.pose = pose_;
		out.match.score = 1.0;
	}
	else
	{
		trackScan(beams, t, odometry, out);
	}
	out.used = true;
	appendFrozenPose(t, scan);
	track_.insert(scan, beams, pose_);
	syncMetricMap();
	if (low_score_run_ >= reloc_.options().lost_scans)
	{
		MRPT_LOG_WARN_FMT("track lost at t=%.3f: searching the map", t);
		loc_.lost_episodes++;
		loc_.localized = false;
		low_score_run_ = 0;
		reloc_.reset(true);
		reloc_.lostAt(pose_, t);
		track_.reset();
	}
	return out;
}

}  // namespace mrpt_gbaram
