/* gbaram_apps — gbaram-slam --continue MAPDIR: the saved map loaded into
 * the builder, which localizes globally in it and then maps on. See
 * SlamApp.h. */
#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_apps/run/LocalizationConfig.h>
#include <gbaram_apps/run/SlamApp.h>
#include <mrpt/system/datetime.h>

#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

void SlamApp::loadContinuedMap()
{
	const std::string& dir = args_.continue_dir;
	std::error_code ec;
	if (fs::exists(out_dir_, ec) && fs::exists(dir, ec) && fs::equivalent(out_dir_, dir, ec))
		throw UsageError(
			"--out: '" + out_dir_ + "' is the --continue map folder, which is never written");
	saved_ = std::make_unique<SavedMap>(loadSavedMap(dir));
	builder_->setLocalizationOptions(loadLocalizationOptions(ini_, args_.config_file));
	loadIntoBuilder(*saved_, *builder_, /*continueMapping=*/true);
}

void SlamApp::checkContinuedScan(const ScanRecord& rec) const
{
	checkSameLaser(*saved_, *rec.scan, rec.where);
	const auto& traj = saved_->hybrid.trajectory;
	const double t = mrpt::Clock::toDouble(rec.scan->timestamp);
	if (!traj.empty() && t < traj.back().t)
		throw std::runtime_error(
			rec.where + ": scan at t=" + std::to_string(t) + " is before the end of the map of " +
			args_.continue_dir + " (t=" + std::to_string(traj.back().t) +
			"): --continue needs a later session");
}

}  // namespace gbaram_apps
