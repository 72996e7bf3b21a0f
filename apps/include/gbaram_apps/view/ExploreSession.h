/* gbaram_apps — gbaram-view's explore mode: a saved hybrid map (grid, path,
 * places, links). Clicking two places plans the route between them with the
 * topological map's A* (the one gbaram-plan uses) and shows its length; a
 * third click starts a new selection. */
#pragma once

#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/view/ViewSource.h>

#include <string>

namespace gbaram_apps
{
class ExploreSession : public ViewSource
{
   public:
	/** loadHybridMap(dir): throws std::runtime_error naming the missing or
	 * bad file. */
	explicit ExploreSession(const std::string& dir);

	bool canStep() const override { return false; }
	bool step() override { return false; }
	std::size_t position() const override { return 0; }
	ViewFrame frame() const override;
	/** Selects the place nearest to (x, y) if it is within `radius`. */
	bool click(double x, double y, double radius) override;
	std::string title() const override { return "gbaram-view: map " + dir_; }

	/** Selects place `id` as clicking on it does; false for a bad id. */
	bool select(std::size_t id);
	const mrpt_gbaram::PlanResult& route() const { return route_; }
	const HybridMap& map() const { return map_; }

   private:
	std::string dir_;
	HybridMap map_;
	std::vector<std::size_t> selected_;
	mrpt_gbaram::PlanResult route_;
};

}  // namespace gbaram_apps
