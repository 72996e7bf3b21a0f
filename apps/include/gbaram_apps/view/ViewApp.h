/* gbaram_apps — the application behind `gbaram-view`: watch a log being
 * mapped scan by scan (replay: CONFIG.ini [DATASET], the same builder,
 * config loading and scan source as gbaram-slam, so the same trajectory),
 * or explore a saved hybrid map (MAPDIR) and plan routes on it.
 * --screenshot FILE.png writes one picture and exits. A class with
 * initialize(argc, argv) and run(), like the other apps. */
#pragma once

#include <gbaram_apps/run/AppBase.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gbaram_apps/view/ViewSource.h>
#include <gbaram_apps/view/ViewWindow.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct ViewAppArgs
{
	std::vector<std::string> inputs;  //!< CONFIG.ini [DATASET], or MAPDIR
	ConfigOverrides overrides;	//!< --seed, --odometry
	std::string screenshot, hide;
	std::optional<uint64_t> after_scans;
	std::optional<std::pair<std::size_t, std::size_t>> route;  //!< --route A,B
	bool quiet = false;
};

/** "A,B": two place ids; throws std::invalid_argument naming `opt`. */
std::pair<std::size_t, std::size_t> parsePlacePair(const std::string& text, const std::string& opt);

class ViewApp : public AppBase
{
   public:
	explicit ViewApp(std::ostream& err = std::cerr);
	/** Opens the window (none: one line "gbaram-view: no display (...)" on
	 * `err`, exit code 1); returns the exit code. */
	int run() override;

	bool exploring() const { return explore_; }
	/** The replay or the map; set by initialize(). */
	ViewSource& source() { return *source_; }
	const ViewWindowOptions& windowOptions() const { return win_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	void configureReplay();
	void configureExplore();

	std::ostream& err_;
	ViewAppArgs args_;
	bool explore_ = false;
	std::unique_ptr<SlamApp> slam_;
	std::unique_ptr<ViewSource> source_;
	ViewWindowOptions win_;
};

}  // namespace gbaram_apps
