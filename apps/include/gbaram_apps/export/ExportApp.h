/* gbaram_apps — the map exporter behind `gbaram-export`: a map folder
 * written before (by gbaram-slam or gbaram-slam-live) in, the exports of
 * MapExports.h out (map.pgm + map.yaml, trajectory.tum, map.3Dscene), into
 * the folder itself or --out DIR. A class with initialize(argc, argv) and
 * run(), like PlanApp, so a test can drive the whole app.
 *
 * What each format reads from MAPDIR: ros grid.gridmap.gz, tum
 * trajectory.txt, 3dscene grid.gridmap.gz, topology.graphml and
 * trajectory.txt (loadHybridMap).
 *
 * Exit codes: 0 written; 1 bad input (missing folder or file, bad data:
 * initialize() throws std::runtime_error naming the file, main prints one
 * line) or a file that cannot be written; 2 bad command line (unknown
 * option or format, no --format: UsageError). */
#pragma once

#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/MapExports.h>
#include <gbaram_apps/run/AppBase.h>

#include <iostream>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** What the command line asked for. */
struct ExportAppArgs
{
	std::string map_dir;
	std::string out_dir;  //!< empty: MAPDIR
	/** Each format once, in the order first given ("all": every format). */
	std::vector<ExportFormat> formats;
};

/** initialize() (AppBase) parses the arguments and loads what the formats
 * need: UsageError on a bad command line, std::runtime_error (one line,
 * naming the file) on bad input; false after --help / --version. */
class ExportApp : public AppBase
{
   public:
	/** The files written, --help and --version go to `out`. */
	explicit ExportApp(std::ostream& out = std::cout);

	/** Writes the exports (creating the output folder if needed), prints
	 * one line per file; returns 0. Throws std::runtime_error naming the
	 * file if one cannot be written. */
	int run() override;

	// ---- results, for tests and for callers ----
	const ExportAppArgs& args() const { return args_; }
	const HybridMap& map() const { return map_; }
	/** The output folder (MAPDIR unless --out). */
	std::string outputDir() const;
	/** The paths run() wrote. */
	const std::vector<std::string>& written() const { return written_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	bool wants(ExportFormat f) const;

	ExportAppArgs args_;
	HybridMap map_;
	std::vector<std::string> written_;
};

}  // namespace gbaram_apps
