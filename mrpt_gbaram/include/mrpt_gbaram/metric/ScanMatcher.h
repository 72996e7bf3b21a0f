/* mrpt_gbaram — scan-to-grid matching: the SSGA (eq. 5, eq. 6) around a
 * predicted pose, a wider search when the fit is poor, and an optional
 * Gauss-Newton refinement on the bilinear match field. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/SSGA.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <random>
#include <vector>

namespace mrpt_gbaram
{
/** Matcher options. INI section [MATCHER]. */
struct TMatcherOptions : public mrpt::config::CLoadableOptions
{
	/** Polish the SSGA's best with Gauss-Newton on the bilinear field
	 * (needs fitness = field). */
	bool refine = false;
	unsigned refine_iterations = 10;
	/** Normalized fitness (fitness / beams, in [0, 1] for the field) below
	 * which the SSGA is re-run with wider initial spreads. 0: never. */
	double recovery_score = 0.45;
	double recovery_spread_xy = 3.0;  //!< factor on init_sigma_xy
	double recovery_spread_phi = 4.0;  //!< factor on init_sigma_phi
	/** Score the SSGA on every n-th beam (refinement uses all). */
	unsigned ga_decimation = 1;
	/** ... and on at most about this many beams: a denser scan is thinned
	 * further, to every ceil(beams / ga_max_beams)-th beam. 0 (default): no
	 * limit. Faster on 1081-beam scans, but less accurate (docs/ACCURACY.md,
	 * "Measurements behind the defaults"). */
	unsigned ga_max_beams = 0;
	/** Motion-prior weights: a candidate pays, per beam,
	 * prior_weight_xy * (g_x^2 + g_y^2) + prior_weight_phi * g_r^2 for
	 * straying from the prediction [1/m^2], [1/rad^2]. Along a featureless
	 * corridor the fitness is flat; without this the best drifts at random
	 * along it. 0: the paper's plain eq. 6. */
	double prior_weight_xy = 0.0;
	double prior_weight_phi = 0.0;
	/** The same weights when the prediction comes from odometry, which is
	 * locally far better than constant velocity. */
	double odometry_prior_weight_xy = 1.0;
	double odometry_prior_weight_phi = 1.0;
	/** Rotational seeding: the initial population also holds the
	 * prediction (and every extra seed) turned by +-k * step up to +-span
	 * [rad]. A robot spinning in place at 5 scans/s turns 10-20 degrees
	 * between scans, further than the SSGA's initial spread reaches.
	 * span 0: none. */
	double seed_rotation_span = mrpt::DEG2RAD(30.0);
	double seed_rotation_step = mrpt::DEG2RAD(5.0);
	/** Robust score (issue #10): a beam whose endpoint, with the scan at the
	 * prediction, falls in a cell the grid holds free with probability >=
	 * dynamic_min_free, and every cell within dynamic_margin [m] of it too,
	 * hits a moving object: it is left out of the match (no reward, no
	 * pull). In (0.5, 1); 0: off (every beam scores). When more than half
	 * the beams would go, all are kept (the prediction is in doubt). */
	double dynamic_min_free = 0.0;
	double dynamic_margin = 0.15;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;
};

/** A candidate pose of the SSGA's final population. */
struct MatchCandidate
{
	mrpt::math::TPose2D pose;  //!< absolute (the gene applied to the prediction)
	double fitness = 0;	 //!< as the SSGA scored it (GA beams, prior cost included)
};

struct MatchResult
{
	mrpt::math::TPose2D pose;
	mrpt::math::CMatrixDouble33 cov;  //!< from the final SSGA population
	double fitness = 0;	 //!< eq. 6 at `pose` on all beams
	double score = 0;  //!< fitness / beams
	unsigned evaluations = 0;
	unsigned generations = 0;
	bool recovered = false;	 //!< the wide search ran
	bool refined = false;  //!< Gauss-Newton moved the pose
	/** Beams left out as hitting a moving object (dynamic_min_free). */
	std::size_t dynamic_beams = 0;
	/** Where the search started: the motion prior's prediction. */
	mrpt::math::TPose2D predicted;
	/** The final population of the SSGA run that won (the wide search's
	 * when it won), read-only information for viewers. */
	std::vector<MatchCandidate> population;
};

class ScanMatcher
{
   public:
	ScanMatcher() = default;
	ScanMatcher(const TSSGAOptions& ga, const TMatcherOptions& m) : ga_(ga), opts_(m) {}
	void setOptions(const TSSGAOptions& ga, const TMatcherOptions& m)
	{
		ga_.setOptions(ga);
		opts_ = m;
	}

	/** Aligns `beams` to the map around `predicted`. `seeds` are extra
	 * candidate poses (absolute) for the initial population. `prior_scale`
	 * multiplies the motion-prior weights (OdometryGate::trust()). */
	MatchResult match(
		const GridMapper& map, const ScanBeams& beams, const mrpt::math::TPose2D& predicted,
		std::mt19937_64& rng, const std::vector<mrpt::math::TPose2D>& seeds = {},
		bool odometry_prediction = false, double prior_scale = 1.0) const;

	/** Gauss-Newton on the bilinear match field from `start`; returns the
	 * refined pose (or `start` if no step improved the fitness). */
	mrpt::math::TPose2D refine(
		const MatchField& field, const ScanBeams& beams, const mrpt::math::TPose2D& start,
		const mrpt::math::TPose2D& predicted, double wxy = 0, double wphi = 0) const;

	/** How well the match field constrains the translation at `pose`: the
	 * ratio of the smaller to the larger eigenvalue of sum J J^T over the
	 * beams' (x, y) field gradients. Near 0 along a featureless corridor,
	 * near 1 in a corner. */
	static double translationConditioning(
		const MatchField& field, const ScanBeams& beams, const mrpt::math::TPose2D& pose);

	/** Per-beam motion-prior cost of a pose (see prior_weight_xy). */
	static double priorCost(
		const mrpt::math::TPose2D& pose, const mrpt::math::TPose2D& predicted, double wxy,
		double wphi);

   private:
	SSGA ga_;
	TMatcherOptions opts_;
};

}  // namespace mrpt_gbaram
