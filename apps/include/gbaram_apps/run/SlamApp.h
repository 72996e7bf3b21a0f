/* gbaram_apps — the offline SLAM application behind `gbaram-slam`:
 * a rawlog or CARMEN log in, the map folder out. A class with
 * initialize(argc, argv) and run(), like MRPT's ICP_SLAM_App_Base, so a test
 * can drive the whole app and look at its results. */
#pragma once

#include <gbaram_apps/io/OutputFolder.h>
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
struct ScanRecord;

/** What the command line asked for. */
struct SlamAppArgs
{
	std::string config_file, dataset, out_dir;
	std::string out_rawlog;	 //!< --out-rawlog FILE (empty: none)
	std::string continue_dir;  //!< --continue MAPDIR (empty: a new map)
	ConfigOverrides overrides;	//!< --seed, --odometry
	bool quiet = false, verbose = false;
	std::optional<uint64_t> max_scans;
};

class SlamApp : public AppBase
{
   public:
	SlamApp();

	/** Runs the whole log and writes the map folder; returns the exit code
	 * (0 ok, 130 interrupted by SIGINT/SIGTERM — outputs still written).
	 * Throws std::runtime_error on bad input, and when the map would grow
	 * past [GBARAM] memory_limit_mb (after writing the outputs for the
	 * scans before). */
	int run() override;

	// ---- results, for tests and for callers ----
	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder() const { return *builder_; }
	const RunSummary& summary() const { return summary_; }
	const std::string& outDir() const { return out_dir_; }
	const std::vector<std::string>& writtenFiles() const { return written_; }
	const SlamAppArgs& args() const { return args_; }
	/** What configure() chose, for a caller that feeds the scans itself
	 * (gbaram-view): the log, [MappingApplication] rawlog_offset, the scan
	 * limit (0: none) and the builder. */
	const std::string& dataset() const { return dataset_; }
	std::size_t rawlogOffset() const { return rawlog_offset_; }
	std::size_t maxScans() const { return max_scans_; }
	mrpt_gbaram::CMetricMapBuilderGBARAM& mutableBuilder() { return *builder_; }

   private:
	/** The per-scan times and the data's first and last time stamp. */
	struct ScanTimes
	{
		std::vector<double> ms;
		double first = 0, last = 0;
		/** Why the run stopped before the end (the map would outgrow
		 * [GBARAM] memory_limit_mb), or empty. */
		std::string stopped;
	};

	void addOptions(CLI::App& cli) override;
	void configure() override;
	/** Feeds the scans to the builder until the end, --max-scans or a stop
	 * request (SIGINT/SIGTERM caught meanwhile). */
	ScanTimes processScans(ScanSource& source);
	/** --continue: loads the saved map into the builder (SlamContinue.cpp). */
	void loadContinuedMap();
	/** --continue: the dataset's first scan against the saved map (laser,
	 * time order). */
	void checkContinuedScan(const ScanRecord& rec) const;
	/** The INI actually used, every key. */
	std::string usedConfig() const;

	SlamAppArgs args_;
	mrpt_gbaram::TGBARAMParams params_;
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builder_;
	std::unique_ptr<SavedMap> saved_;  //!< --continue
	std::string dataset_, out_dir_;
	std::size_t rawlog_offset_ = 0;
	std::size_t max_scans_ = 0;
	RunSummary summary_;
	std::vector<std::string> written_;
};

}  // namespace gbaram_apps
