#include <gbaram_apps/view/ReplaySession.h>
#include <mrpt/math/TPose3D.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/datetime.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace gbaram_apps
{
std::vector<mrpt::math::TPoint2D> scanEndpoints(
	const mrpt::obs::CObservation2DRangeScan& scan, const mrpt::math::TPose2D& pose)
{
	const mrpt::poses::CPose2D sensor = mrpt::poses::CPose2D(pose) +
		mrpt::poses::CPose2D(scan.sensorPose);
	std::vector<mrpt::math::TPoint2D> pts;
	pts.reserve(scan.getScanSize());
	for (std::size_t i = 0; i < scan.getScanSize(); i++)
	{
		if (!scan.getScanRangeValidity(i)) continue;
		const double r = scan.getScanRange(i), a = scan.getScanAngle(i);
		if (!std::isfinite(r) || r <= 0) continue;
		double gx, gy;
		sensor.composePoint(r * std::cos(a), r * std::sin(a), gx, gy);
		pts.push_back({gx, gy});
	}
	return pts;
}

ReplaySession::ReplaySession(SlamApp& app)
	: app_(app),
	  builder_(app.mutableBuilder()),
	  source_(openScanSource(app.dataset(), builder_.params().builder.sensor_label))
{
}

bool ReplaySession::rewind()
{
	// The builder as setParams leaves it (RNG reseeded, map cleared), and
	// the log from its first record.
	builder_.setParams(builder_.params());
	source_ = openScanSource(app_.dataset(), builder_.params().builder.sensor_label);
	read_ = 0;
	ended_ = false;
	stopped_.clear();
	ms_.clear();
	t_ = 0;
	last_ = {};
	endpoints_.clear();
	grid_version_++;
	loops_seen_ = 0;
	last_loop_scan_ = -1;
	return true;
}

std::string ReplaySession::title() const
{
	return "gbaram-view: replay of " + app_.dataset();
}

bool ReplaySession::step()
{
	if (ended_) return false;
	ScanRecord rec;
	while (true)
	{
		if (!source_->next(rec))
		{
			ended_ = true;
			return false;
		}
		if (read_++ >= app_.rawlogOffset()) break;
	}
	const auto t0 = std::chrono::steady_clock::now();
	const std::size_t insertedBefore = builder_.mapper().insertedScans();
	const std::size_t rebuildsBefore = builder_.mapRebuilds();
	try
	{
		last_ = builder_.processScan(*rec.scan, rec.odometry);
	}
	catch (const mrpt_gbaram::GridMapper::MemoryLimitExceeded& e)
	{
		stopped_ = rec.where + ": " + e.what();
		ended_ = true;
		return false;
	}
	ms_.push_back(
		std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
	t_ = mrpt::Clock::toDouble(rec.scan->timestamp);
	endpoints_ = scanEndpoints(*rec.scan, builder_.currentPose());
	if (builder_.mapper().insertedScans() != insertedBefore ||
		builder_.mapRebuilds() != rebuildsBefore)
		grid_version_++;
	if (builder_.loopClosures() != loops_seen_)
	{
		loops_seen_ = builder_.loopClosures();
		last_loop_scan_ = static_cast<long>(ms_.size()) - 1;
	}
	if (app_.maxScans() && ms_.size() >= app_.maxScans()) ended_ = true;
	return true;
}

namespace
{
std::string fmt(const char* f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, f, v);
	return buf;
}

/** Loop searches so far by outcome: {proposed, accepted, rejected,
 * switched off} (LoopAttempt::Outcome's order). */
std::array<std::size_t, 4> loopCounts(const mrpt_gbaram::KeyframeGraph& g)
{
	std::array<std::size_t, 4> n{0, 0, 0, 0};
	for (const auto& a : g.loopAttempts()) n[static_cast<std::size_t>(a.outcome)]++;
	return n;
}
}  // namespace

std::vector<std::string> ReplaySession::panelLines() const
{
	std::vector<std::string> p;
	const auto& m = last_.match;
	p.push_back("scan " + std::to_string(ms_.size()) + (ended_ ? " (end)" : ""));
	p.push_back("time " + fmt("%.3f s", t_));
	p.push_back("score " + fmt("%.3f", m.score) + (m.recovered ? " (wide search)" : ""));
	p.push_back("fitness " + fmt("%.1f", m.fitness));
	p.push_back("scan time " + fmt("%.1f ms", ms_.empty() ? 0.0 : ms_.back()));
	p.push_back(
		"degeneracy " + fmt("%.2f", last_.degeneracy.ratio) +
		(last_.degeneracy.degenerate ? " (degenerate)" : ""));
	p.push_back("degenerate scans " + std::to_string(builder_.degenerateScans()));
	p.push_back(
		std::string(last_.inserted ? "inserted" : "not inserted") +
		(last_.used ? "" : ", skipped"));
	p.push_back("places " + std::to_string(builder_.places().aram().size()));
	p.push_back("keyframes " + std::to_string(builder_.keyframes().size()));
	const auto lc = loopCounts(builder_.keyframeGraph());
	p.push_back(
		"loop searches: " + std::to_string(lc[0] + lc[1] + lc[2] + lc[3]) + ", " +
		std::to_string(lc[1] + lc[3]) + " accepted");
	p.push_back(
		"  " + std::to_string(lc[0]) + " proposed, " + std::to_string(lc[2]) + " rejected" +
		(lc[3] ? ", " + std::to_string(lc[3]) + " off" : std::string()));
	p.push_back("loop closures " + std::to_string(builder_.loopClosures()));
	if (last_loop_scan_ >= 0) p.push_back("  last at scan " + std::to_string(last_loop_scan_ + 1));
	p.push_back("recoveries " + std::to_string(builder_.recoveries()));
	if (!stopped_.empty()) p.push_back("stopped: memory limit");
	return p;
}

ViewFrame ReplaySession::frame() const
{
	ViewFrame f;
	f.grid = &builder_.grid();
	f.grid_version = grid_version_;
	f.path = builder_.trajectory();
	f.scan = endpoints_;
	if (!ms_.empty())
	{
		f.pose = builder_.currentPose();
		if (!last_.match.population.empty())
		{
			f.population = last_.match.population;
			f.predicted = last_.match.predicted;
		}
	}
	f.topology = builder_.places().topology();
	const auto& kfs = builder_.keyframes();
	for (const auto& a : builder_.keyframeGraph().loopAttempts())
	{
		// A proposal is shown only while it waits for the next keyframe.
		if (a.outcome == mrpt_gbaram::LoopAttempt::Outcome::Proposed && a.keyframe + 1 < kfs.size())
			continue;
		const auto &k = kfs[a.keyframe].pose, &c = kfs[a.candidate].pose;
		f.loops.push_back({{k.x, k.y}, {c.x, c.y}, a.outcome});
	}
	f.panel = panelLines();
	return f;
}

}  // namespace gbaram_apps
