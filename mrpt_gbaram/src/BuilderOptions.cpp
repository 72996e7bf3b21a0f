/* mrpt_gbaram — the builder's own options, INI section [GBARAM]. See
 * BuilderOptions.h. */
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_gbaram/BuilderOptions.h>

#include <cctype>
#include <stdexcept>

namespace mrpt_gbaram
{
void TBuilderOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	use_odometry = c.read_bool(s, "use_odometry", use_odometry);
	cv_damping = c.read_double(s, "cv_damping", cv_damping);
	cv_max_dt = c.read_double(s, "cv_max_dt", cv_max_dt);
	cv_max_speed = c.read_double(s, "cv_max_speed", cv_max_speed);
	seed_zero_motion = c.read_bool(s, "seed_zero_motion", seed_zero_motion);
	cv_max_turn_rate = mrpt::DEG2RAD(
		c.read_double(s, "cv_max_turn_rate_deg", mrpt::RAD2DEG(cv_max_turn_rate)));
	insertion_lin_distance = c.read_double(s, "insertion_lin_distance", insertion_lin_distance);
	insertion_ang_distance = mrpt::DEG2RAD(
		c.read_double(s, "insertion_ang_distance_deg", mrpt::RAD2DEG(insertion_ang_distance)));
	keyframe_lin_distance = c.read_double(s, "keyframe_lin_distance", keyframe_lin_distance);
	keyframe_ang_distance = mrpt::DEG2RAD(
		c.read_double(s, "keyframe_ang_distance_deg", mrpt::RAD2DEG(keyframe_ang_distance)));
	min_valid_beams = c.read_uint64_t(s, "min_valid_beams", min_valid_beams);
	min_insert_score = c.read_double(s, "min_insert_score", min_insert_score);
	max_insert_score = c.read_double(s, "max_insert_score", max_insert_score);
	sensor_label = c.read_string(s, "sensor_label", sensor_label);
	// An empty value followed by a `// comment` reads back as the comment.
	if (const auto cut = sensor_label.find("//"); cut != std::string::npos)
		sensor_label = sensor_label.substr(0, cut);
	while (!sensor_label.empty() && std::isspace(static_cast<unsigned char>(sensor_label.back())))
		sensor_label.pop_back();
	seed = c.read_uint64_t(s, "seed", seed);
	validate();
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
}

void TBuilderOptions::validate() const
{
	auto bad = [](const char* key, const std::string& why) {
		throw std::invalid_argument(std::string("[GBARAM] ") + key + ": " + why);
	};
	if (!(cv_damping >= 0 && cv_damping <= 1)) bad("cv_damping", "must be in [0, 1]");
	if (!(cv_max_dt >= 0)) bad("cv_max_dt", "must be >= 0");
	if (!(cv_max_speed > 0)) bad("cv_max_speed", "must be > 0");
	if (!(cv_max_turn_rate > 0)) bad("cv_max_turn_rate_deg", "must be > 0");
	if (!(insertion_lin_distance >= 0)) bad("insertion_lin_distance", "must be >= 0");
	if (!(insertion_ang_distance >= 0)) bad("insertion_ang_distance_deg", "must be >= 0");
	if (!(keyframe_lin_distance >= 0)) bad("keyframe_lin_distance", "must be >= 0");
	if (!(keyframe_ang_distance >= 0)) bad("keyframe_ang_distance_deg", "must be >= 0");
	if (!(min_insert_score >= 0 && min_insert_score <= 1))
		bad("min_insert_score", "must be in [0, 1]");
	if (!(max_insert_score > min_insert_score && max_insert_score <= 1))
		bad("max_insert_score", "must be in (min_insert_score, 1]");
}

}  // namespace mrpt_gbaram
