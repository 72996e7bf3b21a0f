/* gbaram_apps — map.3Dscene. See SceneExport.h. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/SceneExport.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/opengl/CText.h>

#include <algorithm>

namespace gbaram_apps
{
namespace
{
// Heights above the grid, so that nothing hides in its plane [m].
constexpr double kPathZ = 0.02, kLinkZ = 0.03, kPlaceZ = 0.05, kLabelZ = 0.35;

mrpt::opengl::CSetOfObjects::Ptr gridObject(const mrpt::maps::COccupancyGridMap2D& grid)
{
	auto obj = mrpt::opengl::CSetOfObjects::Create();
	grid.getVisualizationInto(*obj);
	obj->setName("grid");
	return obj;
}

mrpt::opengl::CSetOfLines::Ptr pathObject(const mrpt_gbaram::Trajectory& traj)
{
	auto lines = mrpt::opengl::CSetOfLines::Create();
	lines->setName("path");
	lines->setColor_u8(230, 30, 30);
	lines->setLineWidth(2);
	for (std::size_t i = 1; i < traj.size(); i++)
	{
		const auto &a = traj[i - 1].pose, &b = traj[i].pose;
		lines->appendLine(a.x, a.y, kPathZ, b.x, b.y, kPathZ);
	}
	return lines;
}

mrpt::opengl::CSetOfLines::Ptr linksObject(const mrpt_gbaram::TopologicalMap& topo)
{
	auto lines = mrpt::opengl::CSetOfLines::Create();
	lines->setName("links");
	lines->setColor_u8(20, 20, 20);
	lines->setLineWidth(3);
	for (const auto& l : topo.edges())
	{
		const auto &a = topo.place(l.source), &b = topo.place(l.target);
		lines->appendLine(a.x, a.y, kLinkZ, b.x, b.y, kLinkZ);
	}
	return lines;
}

/** The spheres ("places") and their ids ("place_ids"). */
std::pair<mrpt::opengl::CSetOfObjects::Ptr, mrpt::opengl::CSetOfObjects::Ptr> placeObjects(
	const mrpt_gbaram::TopologicalMap& topo, double resolution)
{
	auto places = mrpt::opengl::CSetOfObjects::Create();
	auto ids = mrpt::opengl::CSetOfObjects::Create();
	places->setName("places");
	ids->setName("place_ids");
	const float radius = static_cast<float>(std::max(0.15, 3 * resolution));
	for (std::size_t i = 0; i < topo.numPlaces(); i++)
	{
		const auto& p = topo.place(i);
		auto s = mrpt::opengl::CSphere::Create(radius, 12, 8);
		s->setName("place " + std::to_string(i));
		s->setColor_u8(30, 80, 230);
		s->setLocation(p.x, p.y, kPlaceZ);
		places->insert(s);
		auto t = mrpt::opengl::CText::Create(std::to_string(i));
		t->setName("place_id " + std::to_string(i));
		t->setColor_u8(0, 0, 0);
		t->setLocation(p.x, p.y, kLabelZ);
		ids->insert(t);
	}
	return {places, ids};
}
}  // namespace

mrpt::opengl::COpenGLScene::Ptr mapScene(const HybridMap& map)
{
	auto scene = mrpt::opengl::COpenGLScene::Create();
	scene->insert(gridObject(map.grid));
	scene->insert(pathObject(map.trajectory));
	scene->insert(linksObject(map.topology));
	const auto [places, ids] = placeObjects(map.topology, map.grid.getResolution());
	scene->insert(places);
	scene->insert(ids);
	return scene;
}

void writeMapScene(const std::string& path, const HybridMap& map)
{
	writeGzAtomically(path, *mapScene(map));
}

}  // namespace gbaram_apps
