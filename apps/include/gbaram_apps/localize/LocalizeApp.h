/* gbaram_apps — `gbaram-localize`: tracks the robot of a log on a hybrid
 * map that gbaram-slam wrote (MAPDIR, never modified), with global
 * re-localization when no initial pose is given and whenever the track is
 * lost. Output folder: trajectory.txt (posed scans only), localization.json
 * and trajectory.png over the saved map. */
#pragma once

#include <gbaram_apps/io/SavedMap.h>
#include <gbaram_apps/run/AppBase.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
class ScanSource;

/** What the command line asked for. */
struct LocalizeAppArgs
{
	std::string config_file, map_dir, dataset, out_dir;
	ConfigOverrides overrides;	//!< --seed, --odometry
	std::optional<mrpt::math::TPose2D> initial_pose;  //!< --initial-pose X,Y,DEG
	bool quiet = false;
};

/** "X,Y,DEG" (three finite numbers) as a pose (theta in radians). Throws
 * std::invalid_argument "<opt>: expected X,Y,DEG ..., got '<text>'". */
mrpt::math::TPose2D parsePoseArg(const std::string& text, const std::string& opt);

/** What localization.json holds. */
struct LocalizeReport
{
	std::size_t scans = 0, localized_scans = 0;
	std::optional<double> first_fix_s;
	std::size_t relocalizations = 0, lost_episodes = 0, searches = 0;
	std::size_t offmap_scans = 0;  //!< posed on the local submap, off the map's edge
	double data_s = 0, wall_s = 0;
	std::string config, map_dir, dataset;
	uint64_t seed = 0;
	bool odometry = false;
	std::optional<mrpt::math::TPose2D> initial_pose;
};

/** localization.json's text. */
std::string localizationJson(const LocalizeReport& r);

class LocalizeApp : public AppBase
{
   public:
	LocalizeApp();
	int run() override;

	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder() const { return *builder_; }
	const LocalizeReport& report() const { return report_; }
	const std::string& outDir() const { return out_dir_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	void processScans(ScanSource& source);
	void writeOutputs();

	LocalizeAppArgs args_;
	mrpt_gbaram::TGBARAMParams params_;
	mrpt_gbaram::TLocalizationOptions loc_opts_;
	SavedMap map_;
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builder_;
	std::string out_dir_;
	LocalizeReport report_;
};

}  // namespace gbaram_apps
