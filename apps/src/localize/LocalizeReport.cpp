/* gbaram_apps — gbaram-localize's arguments and outputs. See LocalizeApp.h. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/JsonText.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gbaram_apps/localize/LocalizeApp.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace gbaram_apps
{
namespace fs = std::filesystem;

mrpt::math::TPose2D parsePoseArg(const std::string& text, const std::string& opt)
{
	const auto bad = [&]() {
		return std::invalid_argument(
			opt + ": expected X,Y,DEG (metres, metres, degrees), got '" + text + "'");
	};
	std::vector<double> v;
	std::stringstream ss(text);
	std::string tok;
	while (std::getline(ss, tok, ','))
	{
		errno = 0;
		char* end = nullptr;
		const double x = std::strtod(tok.c_str(), &end);
		if (tok.empty() || end == tok.c_str() || *end != '\0' || errno == ERANGE ||
			!std::isfinite(x))
			throw bad();
		v.push_back(x);
	}
	if (v.size() != 3 || text.empty() || text.back() == ',') throw bad();
	return {v[0], v[1], mrpt::math::wrapToPi(mrpt::DEG2RAD(v[2]))};
}

std::string localizationJson(const LocalizeReport& r)
{
	Json j;
	j["scans"] = r.scans;
	j["localized_scans"] = r.localized_scans;
	j["first_fix_s"] = r.first_fix_s ? Json(roundedFixed(*r.first_fix_s, 3)) : Json(nullptr);
	j["relocalizations"] = r.relocalizations;
	j["lost_episodes"] = r.lost_episodes;
	j["global_searches"] = r.searches;
	j["offmap_scans"] = r.offmap_scans;
	j["data_s"] = roundedFixed(r.data_s, 3);
	j["wall_s"] = roundedSignificant(r.wall_s, 6);
	j["realtime_factor"] = r.wall_s > 0 ? Json(roundedSignificant(r.data_s / r.wall_s, 4))
										: Json(nullptr);
	j["config"] = r.config;
	j["seed"] = r.seed;
	j["odometry"] = r.odometry;
	j["map"] = r.map_dir;
	j["dataset"] = r.dataset;
	if (r.initial_pose)
		j["initial_pose"] = {
			r.initial_pose->x, r.initial_pose->y, mrpt::RAD2DEG(r.initial_pose->phi)};
	else
		j["initial_pose"] = nullptr;
	return jsonText(j);
}

void LocalizeApp::writeOutputs()
{
	const auto& b = *builder_;
	const auto& st = b.localizationStatus();
	auto& r = report_;
	r.localized_scans = b.trajectory().size();
	if (st.first_fix_t && st.first_scan_t) r.first_fix_s = *st.first_fix_t - *st.first_scan_t;
	r.relocalizations = st.relocalizations;
	r.lost_episodes = st.lost_episodes;
	r.searches = st.searches;
	r.offmap_scans = st.offmap_scans;
	r.config = fs::absolute(args_.config_file).string();
	r.map_dir = fs::absolute(args_.map_dir).string();
	r.dataset = fs::absolute(args_.dataset).string();
	r.seed = params_.builder.seed;
	r.odometry = params_.builder.use_odometry;
	r.initial_pose = args_.initial_pose;

	fs::create_directories(out_dir_);
	const fs::path d(out_dir_);
	writeTrajectoryFile((d / "trajectory.txt").string(), b.trajectory(), &b.scanPlaces());
	writeTextAtomically((d / "localization.json").string(), localizationJson(r));
	mrpt_gbaram::MapPictureOptions po;
	po.title = "localization: " + std::to_string(r.localized_scans) + " of " +
		std::to_string(r.scans) + " scans posed";
	const auto pic = hybridPicture(map_.hybrid.grid, map_.hybrid.topology, &b.trajectory(), {}, po);
	saveImageAtomically((d / "trajectory.png").string(), pic.image());
	std::ostringstream s;
	s << name() << ": " << r.localized_scans << " of " << r.scans << " scans localized";
	if (r.first_fix_s) s << ", first fix after " << *r.first_fix_s << " s";
	s << ", " << r.relocalizations << " global fixes, " << r.lost_episodes << " lost episodes -> "
	  << out_dir_ << "\n";
	printSummary(s.str());
}

}  // namespace gbaram_apps
