/* mrpt_gbaram — the builder's own options, INI section [GBARAM]. See
 * BuilderOptions.h. */
#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt_gbaram/BuilderOptions.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace mrpt_gbaram
{
void TBuilderOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	use_odometry = c.read_bool(s, "use_odometry", use_odometry);
	cv_damping = options::readNumber(c, s, "cv_damping", cv_damping);
	cv_max_dt = options::readNumber(c, s, "cv_max_dt", cv_max_dt);
	cv_max_speed = options::readNumber(c, s, "cv_max_speed", cv_max_speed);
	seed_zero_motion = c.read_bool(s, "seed_zero_motion", seed_zero_motion);
	cv_velocity_median_steps = options::readWhole(
		c, s, "cv_velocity_median_steps", cv_velocity_median_steps);
	cv_max_turn_rate = mrpt::DEG2RAD(
		options::readNumber(c, s, "cv_max_turn_rate_deg", mrpt::RAD2DEG(cv_max_turn_rate)));
	insertion_lin_distance = options::readNumber(
		c, s, "insertion_lin_distance", insertion_lin_distance);
	insertion_ang_distance = mrpt::DEG2RAD(options::readNumber(
		c, s, "insertion_ang_distance_deg", mrpt::RAD2DEG(insertion_ang_distance)));
	keyframe_lin_distance = options::readNumber(
		c, s, "keyframe_lin_distance", keyframe_lin_distance);
	keyframe_ang_distance = mrpt::DEG2RAD(options::readNumber(
		c, s, "keyframe_ang_distance_deg", mrpt::RAD2DEG(keyframe_ang_distance)));
	min_valid_beams = options::readWhole(c, s, "min_valid_beams", min_valid_beams);
	min_insert_score = options::readNumber(c, s, "min_insert_score", min_insert_score);
	max_insert_score = options::readNumber(c, s, "max_insert_score", max_insert_score);
	sensor_label = c.read_string(s, "sensor_label", sensor_label);
	// An empty value followed by a `// comment` reads back as the comment.
	if (const auto cut = sensor_label.find("//"); cut != std::string::npos)
		sensor_label = sensor_label.substr(0, cut);
	while (!sensor_label.empty() && std::isspace(static_cast<unsigned char>(sensor_label.back())))
		sensor_label.pop_back();
	seed = options::readWhole(c, s, "seed", seed, UINT64_MAX);
	memory_limit_mb = options::readWhole(c, s, "memory_limit_mb", memory_limit_mb);
	loadTrackingKeys(c, s);
	validate();
}

std::string TBuilderOptions::degeneracyPriorName() const
{
	switch (degeneracy_prior)
	{
		case DegeneracyPrior::Never: return "never";
		case DegeneracyPrior::Always: return "always";
		default: return "odometry";
	}
}

void TBuilderOptions::loadTrackingKeys(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	degeneracy_ratio = options::readNumber(c, s, "degeneracy_ratio", degeneracy_ratio);
	const std::string dp = c.read_string(s, "degeneracy_prior", degeneracyPriorName());
	if (dp == "never")
		degeneracy_prior = DegeneracyPrior::Never;
	else if (dp == "odometry")
		degeneracy_prior = DegeneracyPrior::Odometry;
	else if (dp == "always")
		degeneracy_prior = DegeneracyPrior::Always;
	else
		throw std::invalid_argument(
			"[" + s + "] degeneracy_prior: '" + dp + "' is not 'never', 'odometry' or 'always'");
	odometry_gate = c.read_bool(s, "odometry_gate", odometry_gate);
	odometry_gate_xy = options::readNumber(c, s, "odometry_gate_xy", odometry_gate_xy);
	odometry_gate_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "odometry_gate_phi_deg", mrpt::RAD2DEG(odometry_gate_phi)));
	odometry_jump_factor = options::readNumber(c, s, "odometry_jump_factor", odometry_jump_factor);
	odometry_recheck_drop = options::readNumber(
		c, s, "odometry_recheck_drop", odometry_recheck_drop);
	odometry_recheck_share = options::readNumber(
		c, s, "odometry_recheck_share", odometry_recheck_share);
	odometry_recheck_gap = options::readNumber(c, s, "odometry_recheck_gap", odometry_recheck_gap);
	odometry_max_time_offset = options::readNumber(
		c, s, "odometry_max_time_offset", odometry_max_time_offset);
	relocalize_after_gap_s = options::readNumber(
		c, s, "relocalize_after_gap_s", relocalize_after_gap_s);
	relocalize_local_scans = options::readWhole(
		c, s, "relocalize_local_scans", relocalize_local_scans);
}

void TBuilderOptions::saveTrackingKeys(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(
		s, "degeneracy_ratio", degeneracy_ratio, np, vp,
		"Degenerate scan: fitness curvature ratio below this (0: never)");
	c.write(
		s, "degeneracy_prior", degeneracyPriorName(), np, vp,
		"... then along it keep the prediction: never | odometry | always");
	c.write(
		s, "odometry_gate", odometry_gate, np, vp,
		"Weigh odometry by its agreement with the matches, refuse jumps");
	c.write(
		s, "odometry_gate_xy", odometry_gate_xy, np, vp,
		"Odometry weighs less after disagreeing with matches by more [m]");
	c.write(
		s, "odometry_gate_phi_deg", mrpt::RAD2DEG(odometry_gate_phi), np, vp,
		"... or by more than this [deg]");
	c.write(
		s, "odometry_jump_factor", odometry_jump_factor, np, vp,
		"Odometry faster than this x cv_max_speed/turn rate is refused");
	c.write(
		s, "odometry_recheck_drop", odometry_recheck_drop, np, vp,
		"Re-match without odometry when the score falls this far below recent (0: never)");
	c.write(
		s, "odometry_recheck_share", odometry_recheck_share, np, vp,
		"... and keep it if it removes this share of the misfit (1 - score)");
	c.write(
		s, "odometry_recheck_gap", odometry_recheck_gap, np, vp,
		"Re-match also when odometry and constant velocity predict this far apart [m]");
	c.write(
		s, "odometry_max_time_offset", odometry_max_time_offset, np, vp,
		"Odometry-scan time offset searched within +-this [s]");
	c.write(
		s, "relocalize_after_gap_s", relocalize_after_gap_s, np, vp,
		"Longer scan gap: pause mapping, re-localize on the map (0: off) [s]");
	c.write(
		s, "relocalize_local_scans", relocalize_local_scans, np, vp,
		"... near the last pose for this many scans, then the whole map");
}

void TBuilderOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(
		s, "use_odometry", use_odometry, np, vp,
		"Use odometry as motion prior when present (default off)");
	c.write(
		s, "cv_damping", cv_damping, np, vp,
		"Constant-velocity prior: fraction of the last step [0,1]");
	c.write(
		s, "cv_max_dt", cv_max_dt, np, vp, "Constant-velocity prior: longest gap extrapolated [s]");
	c.write(
		s, "seed_zero_motion", seed_zero_motion, np, vp,
		"Also seed the SSGA with the last pose (robot stopped)");
	c.write(s, "cv_max_speed", cv_max_speed, np, vp, "Constant-velocity prior: speed cap [m/s]");
	c.write(
		s, "cv_max_turn_rate_deg", mrpt::RAD2DEG(cv_max_turn_rate), np, vp,
		"Constant-velocity prior: turn rate cap [deg/s]");
	c.write(
		s, "cv_velocity_median_steps", cv_velocity_median_steps, np, vp,
		"Constant-velocity prior: median of the last N steps' speed (1: the last step's)");
	c.write(
		s, "insertion_lin_distance", insertion_lin_distance, np, vp,
		"Insert into the grid after moving this far [m]");
	c.write(
		s, "insertion_ang_distance_deg", mrpt::RAD2DEG(insertion_ang_distance), np, vp,
		"... or turning this much [deg]");
	c.write(
		s, "keyframe_lin_distance", keyframe_lin_distance, np, vp,
		"New CSimpleMap keyframe after moving this far [m]");
	c.write(
		s, "keyframe_ang_distance_deg", mrpt::RAD2DEG(keyframe_ang_distance), np, vp,
		"... or turning this much [deg]");
	c.write(
		s, "min_valid_beams", min_valid_beams, np, vp, "Scans with fewer valid beams are skipped");
	c.write(
		s, "min_insert_score", min_insert_score, np, vp,
		"Matches scoring below this (fitness/beams) are not inserted");
	c.write(
		s, "max_insert_score", max_insert_score, np, vp,
		"Matches scoring at/above this are not inserted: nothing new (1: off)");
	c.write(
		s, "sensor_label", sensor_label, np, vp, "Laser sensor label (empty: first 2D scan seen)");
	c.write(s, "seed", seed, np, vp, "Random seed: same seed, same map");
	c.write(
		s, "memory_limit_mb", memory_limit_mb, np, vp,
		"Refuse options, stop a map that would need more memory [MiB]");
	saveTrackingKeys(c, s);
}

void TBuilderOptions::validate() const
{
	using options::requireIn;
	using options::requirePositive;
	const std::string S = "GBARAM";
	const double deg = M_PI / 180;
	// Motion bounds far above any robot (100 m/s, 10 turns per second), so
	// that a prediction never leaves the range the maps can index.
	requireIn(S, "cv_damping", cv_damping, 0, 1);
	requireIn(S, "cv_velocity_median_steps", cv_velocity_median_steps, 1, 9);
	requireIn(S, "cv_max_dt", cv_max_dt, 0, 3600, "s");
	requirePositive(S, "cv_max_speed", cv_max_speed, 100, "m/s");
	requirePositive(S, "cv_max_turn_rate_deg", cv_max_turn_rate, 3600 * deg, "deg/s", deg);
	requireIn(S, "insertion_lin_distance", insertion_lin_distance, 0, 1000, "m");
	requireIn(S, "insertion_ang_distance_deg", insertion_ang_distance, 0, 2 * M_PI, "deg", deg);
	requireIn(S, "keyframe_lin_distance", keyframe_lin_distance, 0, 1000, "m");
	requireIn(S, "keyframe_ang_distance_deg", keyframe_ang_distance, 0, 2 * M_PI, "deg", deg);
	requireIn(S, "min_valid_beams", min_valid_beams, 0, 10000);
	requireIn(S, "min_insert_score", min_insert_score, 0, 1);
	if (!(max_insert_score > min_insert_score && max_insert_score <= 1))
		throw std::invalid_argument("[GBARAM] max_insert_score: must be in (min_insert_score, 1]");
	// 16 MiB runs the defaults on a small map; 1 TiB.
	requireIn(S, "memory_limit_mb", memory_limit_mb, 16, 1 << 20, "MiB");
	requireIn(S, "degeneracy_ratio", degeneracy_ratio, 0, 1);
	requirePositive(S, "odometry_gate_xy", odometry_gate_xy, 100, "m");
	requirePositive(S, "odometry_gate_phi_deg", odometry_gate_phi, M_PI, "deg", deg);
	requireIn(S, "odometry_jump_factor", odometry_jump_factor, 1, 1000);
	requireIn(S, "odometry_recheck_drop", odometry_recheck_drop, 0, 1);
	requireIn(S, "odometry_recheck_share", odometry_recheck_share, 0, 1);
	requireIn(S, "odometry_recheck_gap", odometry_recheck_gap, 0, 100, "m");
	requireIn(S, "odometry_max_time_offset", odometry_max_time_offset, 0, 10, "s");
	requireIn(S, "relocalize_after_gap_s", relocalize_after_gap_s, 0, 3600, "s");
	requireIn(S, "relocalize_local_scans", relocalize_local_scans, 0, 100000);
}

}  // namespace mrpt_gbaram
