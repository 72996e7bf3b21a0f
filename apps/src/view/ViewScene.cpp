#include <gbaram_apps/view/ViewScene.h>
#include <mrpt/img/color_maps.h>
#include <mrpt/opengl/CDisk.h>
#include <mrpt/opengl/CFBORender.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CText.h>
#include <mrpt/opengl/CTexturedPlane.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gbaram_apps
{
using mrpt::opengl::CSetOfLines;

mrpt::img::CImage gridTexture(const mrpt::maps::COccupancyGridMap2D& grid)
{
	const unsigned w = grid.getSizeX(), h = grid.getSizeY();
	mrpt::img::CImage img(w, h, mrpt::img::CH_RGB);
	for (unsigned y = 0; y < h; y++)
	{
		uint8_t* row = img(0, y);
		for (unsigned x = 0; x < w; x++)
		{
			const float p = std::clamp(grid.getCell(x, y), 0.0f, 1.0f);
			const auto v = static_cast<uint8_t>(std::lround(p * 255.0f));
			row[3 * x] = row[3 * x + 1] = row[3 * x + 2] = v;
		}
	}
	return img;
}

namespace
{
CSetOfLines::Ptr lines(const mrpt::img::TColor& c, float width, double z)
{
	auto l = CSetOfLines::Create();
	l->setColor_u8(c);
	l->setLineWidth(width);
	l->setLocation(0, 0, z);
	return l;
}

void addPath(mrpt::opengl::COpenGLScene& s, const mrpt_gbaram::Trajectory& path, double dz)
{
	if (path.size() < 2) return;
	auto l = lines(ViewColours::path, 2.5f, 1 * dz);
	for (std::size_t i = 1; i < path.size(); i++)
		l->appendLine(path[i - 1].pose.x, path[i - 1].pose.y, 0, path[i].pose.x, path[i].pose.y, 0);
	s.insert(l);
}

void addScan(mrpt::opengl::COpenGLScene& s, const std::vector<mrpt::math::TPoint2D>& pts, double dz)
{
	auto pc = mrpt::opengl::CPointCloud::Create();
	pc->setColor_u8(ViewColours::scan);
	pc->setPointSize(3.0f);
	pc->setLocation(0, 0, 3 * dz);
	for (const auto& p : pts) pc->insertPoint(p.x, p.y, 0);
	s.insert(pc);
}

void addPopulation(
	mrpt::opengl::COpenGLScene& s, const std::vector<mrpt_gbaram::MatchCandidate>& pop, double dz)
{
	if (pop.empty()) return;
	double lo = pop[0].fitness, hi = pop[0].fitness;
	for (const auto& c : pop)
	{
		lo = std::min(lo, c.fitness);
		hi = std::max(hi, c.fitness);
	}
	auto pc = mrpt::opengl::CPointCloudColoured::Create();
	pc->setPointSize(5.0f);
	pc->setLocation(0, 0, 4 * dz);
	for (const auto& c : pop)
	{
		// Blue: the worst of the population, red: the best.
		const float v = hi > lo ? static_cast<float>((c.fitness - lo) / (hi - lo)) : 1.0f;
		const auto col = mrpt::img::colormap(mrpt::img::cmJET, v);
		pc->push_back(
			static_cast<float>(c.pose.x), static_cast<float>(c.pose.y), 0, col.R, col.G, col.B);
	}
	s.insert(pc);
}

/** A cross at the prediction, an arrow at the estimate. */
void addPoses(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, double dz)
{
	const double r = 0.3;
	if (f.predicted)
	{
		auto l = lines(ViewColours::prediction, 2.0f, 5 * dz);
		const auto& p = *f.predicted;
		l->appendLine(p.x - r, p.y - r, 0, p.x + r, p.y + r, 0);
		l->appendLine(p.x - r, p.y + r, 0, p.x + r, p.y - r, 0);
		s.insert(l);
	}
	if (f.pose)
	{
		auto l = lines(ViewColours::pose, 3.0f, 5 * dz);
		const auto& p = *f.pose;
		const double c = std::cos(p.phi), sn = std::sin(p.phi);
		const double tipX = p.x + 2 * r * c, tipY = p.y + 2 * r * sn;
		l->appendLine(p.x, p.y, 0, tipX, tipY, 0);
		l->appendLine(
			tipX, tipY, 0, tipX - r * std::cos(p.phi - 0.5), tipY - r * std::sin(p.phi - 0.5), 0);
		l->appendLine(
			tipX, tipY, 0, tipX - r * std::cos(p.phi + 0.5), tipY - r * std::sin(p.phi + 0.5), 0);
		s.insert(l);
	}
}

void addLinks(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, double dz)
{
	const auto& t = f.topology;
	if (t.numEdges() == 0) return;
	auto l = lines(ViewColours::links, 2.0f, 2 * dz);
	for (const auto& e : t.edges())
	{
		const auto &a = t.place(e.source), &b = t.place(e.target);
		l->appendLine(a.x, a.y, 0, b.x, b.y, 0);
	}
	s.insert(l);
}

void addRoute(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, double dz)
{
	if (f.route.size() < 2) return;
	auto l = lines(ViewColours::route, 6.0f, 2.5 * dz);
	for (std::size_t i = 1; i < f.route.size(); i++)
	{
		const auto &a = f.topology.place(f.route[i - 1]), &b = f.topology.place(f.route[i]);
		l->appendLine(a.x, a.y, 0, b.x, b.y, 0);
	}
	s.insert(l);
}

void addPlaces(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, double dz)
{
	const auto& t = f.topology;
	for (std::size_t i = 0; i < t.numPlaces(); i++)
	{
		const auto& p = t.place(i);
		const bool sel = std::find(f.selected.begin(), f.selected.end(), i) != f.selected.end();
		auto d = mrpt::opengl::CDisk::Create(sel ? 0.45f : 0.25f, 0.0f);
		d->setColor_u8(sel ? mrpt::img::TColor(0, 170, 0) : ViewColours::places);
		d->setLocation(p.x, p.y, 6 * dz);
		s.insert(d);
		auto txt = mrpt::opengl::CText::Create(std::to_string(i));
		txt->setColor_u8(mrpt::img::TColor(0, 0, 0));
		txt->setLocation(p.x + 0.3, p.y + 0.3, 7 * dz);
		s.insert(txt);
	}
}
}  // namespace

mrpt::opengl::CSetOfObjects::Ptr ViewScene::gridObject(const ViewFrame& f)
{
	if (grid_ && f.grid_version == grid_version_ && f.grid == grid_ptr_) return grid_;
	const auto& g = *f.grid;
	auto plane = mrpt::opengl::CTexturedPlane::Create(
		g.getXMin(), g.getXMax(), g.getYMin(), g.getYMax());
	plane->assignImage(gridTexture(g));
	plane->CRenderizableShaderTexturedTriangles::enableLight(false);
	grid_ = mrpt::opengl::CSetOfObjects::Create();
	grid_->insert(plane);
	grid_version_ = f.grid_version;
	grid_ptr_ = f.grid;
	return grid_;
}

void ViewScene::fill(
	mrpt::opengl::COpenGLScene& scene, const ViewFrame& f, const ViewLayers& l, double zoom)
{
	scene.clear();
	scene.getViewport()->setCustomBackgroundColor({0.85f, 0.85f, 0.88f, 1.0f});
	// The layers are flat, one above the other: under MRPT's orthographic
	// camera, a layer hides the one below only when the heights differ by
	// about 1 % of the zoom distance or more, so the heights follow it. The
	// view from above does not see the heights.
	const double dz = 0.002 * zoom;
	if (l.grid && f.grid)
	{
		auto g = gridObject(f);
		g->setLocation(0, 0, -0.02 * zoom);
		scene.insert(g);
	}
	if (l.path) addPath(scene, f.path, dz);
	if (l.links) addLinks(scene, f, dz);
	if (l.route) addRoute(scene, f, dz);
	if (l.scan) addScan(scene, f.scan, dz);
	if (l.population) addPopulation(scene, f.population, dz);
	if (l.prediction) addPoses(scene, f, dz);
	if (l.places) addPlaces(scene, f, dz);
}

mrpt::img::CImage renderPicture(
	const ViewFrame& f, const ViewLayers& l, const ViewCamera& cam, unsigned width, unsigned height)
{
	mrpt::opengl::COpenGLScene scene;
	ViewScene vs;
	vs.fill(scene, f, l, cam.zoom);
	mrpt::img::CImage map;
	try
	{
		mrpt::opengl::CFBORender fbo(width, height);
		cam.apply(fbo.getCamera(scene));
		fbo.render_RGB(scene, map);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(std::string("offscreen rendering failed: ") + e.what());
	}
	mrpt::img::CImage out(width + kPanelWidth, height, mrpt::img::CH_RGB);
	out.filledRectangle(
		0, 0, width + kPanelWidth - 1, height - 1, mrpt::img::TColor(255, 255, 255));
	out.drawImage(0, 0, map);
	out.selectTextFont("9x15");
	int y = 10;
	for (const auto& line : f.panel)
	{
		out.textOut(static_cast<int>(width) + 10, y, line, mrpt::img::TColor(0, 0, 0));
		y += 18;
	}
	return out;
}

}  // namespace gbaram_apps
