/* mrpt_gbaram — global re-localization. See GlobalLocalizer.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/GlobalLocalizer.h>
#include <mrpt_gbaram/localize/ScanAgreement.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrpt_gbaram
{
namespace
{
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;

/** At most this many beams score the coarse search. */
constexpr std::size_t kCoarseBeams = 60;

/** The beams a coarse search scores: at most kCoarseBeams, evenly spread. */
ScanBeams coarseOf(const ScanBeams& beams)
{
	return beams.decimated(
		std::max<std::size_t>(1, (beams.size() + kCoarseBeams - 1) / kCoarseBeams));
}

struct Scored
{
	TPose2D pose;
	double score;
};

double meanOf(const std::deque<double>& v)
{
	if (v.empty()) return 0;
	return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

double LocalizationHypothesis::meanScore() const
{
	return meanOf(scores);
}
double LocalizationHypothesis::meanContradiction() const
{
	return meanOf(contradictions);
}

void GlobalLocalizer::setOptions(const TLocalizationOptions& o)
{
	o.validate();
	opts_ = o;
	reset();
}

void GlobalLocalizer::reset(bool afterLostTrack)
{
	after_lost_ = afterLostTrack;
	lost_pose_.reset();
	hyps_.clear();
	since_search_ = 0;
	searched_once_ = false;
	round_.clear();
	round_next_ = 0;
}

void GlobalLocalizer::lostAt(const TPose2D& pose, double t)
{
	lost_pose_ = pose;
	lost_t_ = t;
}

void GlobalLocalizer::setSearchCentres(
	const Trajectory& traj, const std::vector<long>& scanPlaces, const TopologicalMap& topo)
{
	centres_.assign(topo.numPlaces(), {});
	unplaced_.clear();
	auto farFromAll = [this](const std::vector<TPose2D>& v, const TPose2D& p) {
		return std::all_of(v.begin(), v.end(), [&](const TPose2D& q) {
			return std::hypot(p.x - q.x, p.y - q.y) >= opts_.seed_spacing;
		});
	};
	for (std::size_t i = 0; i < traj.size(); i++)
	{
		const long j = i < scanPlaces.size() ? scanPlaces[i] : -1;
		auto& v = (j >= 0 && static_cast<std::size_t>(j) < centres_.size()) ? centres_[j]
																			: unplaced_;
		if (farFromAll(v, traj[i].pose)) v.push_back(traj[i].pose);
	}
	for (std::size_t j = 0; j < centres_.size(); j++)
		if (centres_[j].empty())
			centres_[j].push_back({topo.place(j).x, topo.place(j).y, topo.place(j).theta});
	reset();
}

std::vector<TPose2D> GlobalLocalizer::candidateCentres(
	const PlaceLayer& places, const mrpt::obs::CObservation2DRangeScan& scan) const
{
	std::vector<TPose2D> out;
	// Thins a place's centres to seeds_per_place, spread along them.
	auto take = [&](const std::vector<TPose2D>& v) {
		const std::size_t n = std::min<std::size_t>(v.size(), opts_.seeds_per_place);
		for (std::size_t i = 0; i < n; i++) out.push_back(v[i * v.size() / n]);
	};
	const auto& aram = places.aram();
	const auto k = aram.options().channelIndex("laser");
	if (!k || aram.size() == 0 || aram.size() != centres_.size())
	{
		// No place recognition: every centre of the map.
		for (const auto& v : centres_) out.insert(out.end(), v.begin(), v.end());
		out.insert(out.end(), unplaced_.begin(), unplaced_.end());
		return out;
	}
	const auto comp = aram.compete(places.encode(TPose2D(0, 0, 0), scan));
	const auto& lp = comp.log_posterior[*k];
	std::vector<std::size_t> order(lp.size());
	std::iota(order.begin(), order.end(), 0);
	std::sort(
		order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lp[a] > lp[b]; });
	order.resize(std::min<std::size_t>(order.size(), opts_.candidate_places));
	for (const auto j : order) take(centres_[j]);
	return out;
}

void GlobalLocalizer::startRound(
	const PlaceLayer& places, const mrpt::obs::CObservation2DRangeScan& scan)
{
	searches_++;
	searched_once_ = true;
	since_search_ = 0;
	round_ = candidateCentres(places, scan);
	round_next_ = 0;
}

void GlobalLocalizer::searchSlice(
	const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
	const std::optional<CPose2D>& odometry, std::mt19937_64& rng)
{
	// This scan's share of the round: at most search_budget centres.
	const std::size_t first = round_next_;
	const std::size_t last = std::min(round_.size(), first + opts_.search_budget);
	round_next_ = last;
	if (first >= last) return;
	const ScanBeams coarse = coarseOf(beams);
	const double n = static_cast<double>(coarse.size());
	std::vector<Scored> cands;
	const int turns = static_cast<int>(std::ceil(2 * M_PI / opts_.coarse_heading_step));
	const double d = opts_.coarse_offset;
	for (std::size_t i = first; i < last; i++)
	{
		const TPose2D& c = round_[i];
		for (int ix = -1; ix <= 1; ix++)
			for (int iy = -1; iy <= 1; iy++)
				for (int h = 0; h < turns; h++)
				{
					const TPose2D p(
						c.x + ix * d, c.y + iy * d,
						mrpt::math::wrapToPi(c.phi + h * opts_.coarse_heading_step));
					cands.push_back({p, map.fitness(coarse, p) / n});
				}
	}
	std::sort(cands.begin(), cands.end(), [](const Scored& a, const Scored& b) {
		return a.score > b.score;
	});
	// The best distinct coarse poses (2 x hypotheses per round, spread over
	// its slices), refined by the SSGA (twice: the coarse grid can be a
	// quarter of a step off; addRefined).
	const std::size_t picks = std::max<std::size_t>(
		1, (2 * opts_.hypotheses * (last - first) + round_.size() - 1) / round_.size());
	std::vector<TPose2D> picked;
	for (const auto& c : cands)
	{
		if (picked.size() >= picks) break;
		if (std::all_of(picked.begin(), picked.end(), [&](const TPose2D& q) {
				return distinct(c.pose, q);
			}))
			picked.push_back(c.pose);
	}
	for (const auto& p : picked) addRefined(map, matcher, beams, p, t, odometry, rng);
	prune();
}

void GlobalLocalizer::addRefined(
	const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, const TPose2D& p,
	double t, const std::optional<CPose2D>& odometry, std::mt19937_64& rng)
{
	MatchResult m = matcher.match(map, beams, p, rng);
	m = matcher.match(map, beams, m.pose, rng);
	if (m.score < opts_.drop_score) return;
	LocalizationHypothesis h;
	h.pose = m.pose;
	h.t = t;
	h.odometry = odometry;
	addScore(h, m.score, map, beams);
	hyps_.push_back(std::move(h));
}

void GlobalLocalizer::searchWholeMap(
	const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
	const std::optional<CPose2D>& odometry, std::mt19937_64& rng)
{
	// Only at a cold start: after a lost track the map held a look-alike
	// of the robot's surroundings, and poses from anywhere at any heading
	// brought more wrong re-fixes on Intel than they saved (measured).
	if (opts_.whole_map_poses == 0 || after_lost_) return;
	whole_.prepare(map);
	WholeMapQuery q;
	q.heading_step = opts_.whole_map_heading_step;
	q.min_score = opts_.whole_map_min_score;
	q.best = opts_.whole_map_poses;
	q.distinct_distance = opts_.distinct_distance;
	q.distinct_angle = opts_.distinct_angle;
	const ScanBeams coarse = coarseOf(beams);
	const auto found = whole_.search(coarse, q);
	for (const auto& c : found) addRefined(map, matcher, beams, c.pose, t, odometry, rng);
	prune();
}

void GlobalLocalizer::addScore(
	LocalizationHypothesis& h, double score, const GridMapper& map, const ScanBeams& beams) const
{
	const ScanAgreement a = scanAgreement(
		map.grid(), beams, h.pose, opts_.agreement_margin, kAgreementBeams);
	// Too few beams on known cells: as bad as contradicted (nothing to check).
	const double c = a.coverage() >= opts_.min_coverage ? a.contradiction() : 1.0;
	h.scores.push_back(score);
	h.contradictions.push_back(c);
	while (h.scores.size() > opts_.fix_scans) h.scores.pop_front();
	while (h.contradictions.size() > opts_.fix_scans) h.contradictions.pop_front();
	h.streak = score >= opts_.fix_min_score ? h.streak + 1 : 0;
	if (h.streak == 0) h.travelled = h.turned = 0;
}

bool GlobalLocalizer::confirmed(const LocalizationHypothesis& h, bool moved) const
{
	return h.streak >= opts_.fix_scans && h.meanContradiction() <= opts_.max_contradiction &&
		(!moved || h.travelled >= opts_.fix_distance || h.turned >= opts_.fix_turn);
}

bool GlobalLocalizer::distinct(const TPose2D& a, const TPose2D& b) const
{
	return std::hypot(a.x - b.x, a.y - b.y) > opts_.distinct_distance ||
		std::abs(mrpt::math::wrapToPi(a.phi - b.phi)) > opts_.distinct_angle;
}

void GlobalLocalizer::prune()
{
	// With the whole-map search at a cold start, those the fix test could
	// declare first (the map contradicts them at most max_contradiction):
	// a long-tracked pose the map keeps contradicting must not hold the
	// place of a new, better one the search found. Then the longest
	// streak, then the best score. (After a lost track the contradicted
	// ones stay: they are the rivals that keep a look-alike from being
	// declared; docs/ACCURACY.md, "The whole map at every heading".)
	const bool fixableFirst = opts_.whole_map_poses > 0 && !after_lost_;
	const double maxC = fixableFirst ? opts_.max_contradiction : 2.0;
	std::sort(hyps_.begin(), hyps_.end(), [maxC](const auto& a, const auto& b) {
		const bool fa = a.meanContradiction() <= maxC, fb = b.meanContradiction() <= maxC;
		if (fa != fb) return fa;
		return a.streak != b.streak ? a.streak > b.streak : a.meanScore() > b.meanScore();
	});
	std::vector<LocalizationHypothesis> kept;
	for (auto& h : hyps_)
	{
		if (kept.size() >= opts_.hypotheses) break;
		if (std::all_of(
				kept.begin(), kept.end(), [&](const auto& k) { return distinct(h.pose, k.pose); }))
			kept.push_back(std::move(h));
	}
	hyps_ = std::move(kept);
}

MatchResult GlobalLocalizer::searchNear(
	const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, const TPose2D& hint,
	std::mt19937_64& rng) const
{
	const ScanBeams coarse = coarseOf(beams);
	// Steps of a quarter metre and 5 degrees: within the SSGA's reach.
	const int nxy = static_cast<int>(std::ceil(opts_.hint_radius / 0.25));
	const int nphi = static_cast<int>(std::ceil(opts_.hint_angle / mrpt::DEG2RAD(5.0)));
	TPose2D best = hint;
	double bestScore = map.fitness(coarse, hint);
	for (int ix = -nxy; ix <= nxy; ix++)
		for (int iy = -nxy; iy <= nxy; iy++)
			for (int ip = -nphi; ip <= nphi; ip++)
			{
				const double dx = nxy ? ix * opts_.hint_radius / nxy : 0;
				const double dy = nxy ? iy * opts_.hint_radius / nxy : 0;
				if (std::hypot(dx, dy) > opts_.hint_radius + 1e-9) continue;
				const TPose2D p(
					hint.x + dx, hint.y + dy,
					mrpt::math::wrapToPi(hint.phi + (nphi ? ip * opts_.hint_angle / nphi : 0)));
				const double f = map.fitness(coarse, p);
				if (f > bestScore) bestScore = f, best = p;
			}
	MatchResult m = matcher.match(map, beams, best, rng, {hint});
	return matcher.match(map, beams, m.pose, rng);
}

}  // namespace mrpt_gbaram
