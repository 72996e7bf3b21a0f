#include <gbaram_apps/view/ExploreSession.h>

#include <cmath>
#include <cstdio>

namespace gbaram_apps
{
ExploreSession::ExploreSession(const std::string& dir) : dir_(dir), map_(loadHybridMap(dir)) {}

bool ExploreSession::select(std::size_t id)
{
	if (id >= map_.topology.numPlaces()) return false;
	if (selected_.size() >= 2)
	{
		selected_.clear();
		route_ = mrpt_gbaram::PlanResult();
	}
	selected_.push_back(id);
	if (selected_.size() == 2) route_ = map_.topology.shortestPath(selected_[0], selected_[1]);
	return true;
}

bool ExploreSession::click(double x, double y, double radius)
{
	const auto id = map_.topology.nearestPlace(x, y);
	if (!id) return false;
	const auto& p = map_.topology.place(*id);
	if (std::hypot(p.x - x, p.y - y) > radius) return false;
	return select(*id);
}

ViewFrame ExploreSession::frame() const
{
	ViewFrame f;
	f.grid = &map_.grid;
	f.path = map_.trajectory;
	f.topology = map_.topology;
	f.selected = selected_;
	if (route_.found) f.route = route_.places;
	auto& p = f.panel;
	p.push_back("map " + dir_);
	p.push_back("scans " + std::to_string(map_.trajectory.size()));
	p.push_back("places " + std::to_string(map_.topology.numPlaces()));
	p.push_back("links " + std::to_string(map_.topology.numEdges()));
	if (selected_.empty()) p.push_back("click two places to plan a route");
	if (!selected_.empty()) p.push_back("from place " + std::to_string(selected_[0]));
	if (selected_.size() == 2)
	{
		p.push_back("to place " + std::to_string(selected_[1]));
		if (route_.found)
		{
			char buf[64];
			std::snprintf(
				buf, sizeof buf, "route %.1f m, %zu places", route_.length, route_.places.size());
			p.push_back(buf);
		}
		else
			p.push_back("no route: " + route_.message);
	}
	return f;
}

}  // namespace gbaram_apps
