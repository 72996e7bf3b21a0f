#include <gbaram_apps/view/ViewScene.h>
#include <mrpt/img/color_maps.h>
#include <mrpt/opengl/CDisk.h>
#include <mrpt/opengl/CFBORender.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfTriangles.h>
#include <mrpt/opengl/CText.h>
#include <mrpt/opengl/CTexturedPlane.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace gbaram_apps
{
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
using Segments = std::vector<std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D>>;

/** How the layers are stacked and sized for one camera (see fill()). */
struct Stack
{
	double dz;	//!< height step between layers [m]
	double mpp;	 //!< metres per pixel
};

/** Segments as flat bands `px` pixels wide (OpenGL core profiles draw
 * lines one pixel wide whatever the width asked for). */
mrpt::opengl::CSetOfTriangles::Ptr bands(
	const Segments& segs, const mrpt::img::TColor& c, double px, double z, const Stack& st)
{
	auto t = mrpt::opengl::CSetOfTriangles::Create();
	t->enableLight(false);
	const double hw = 0.5 * px * st.mpp;
	auto vertex = [&](double x, double y) {
		return mrpt::math::TPoint3Df(static_cast<float>(x), static_cast<float>(y), 0.0f);
	};
	for (const auto& [a, b] : segs)
	{
		const double len = std::hypot(b.x - a.x, b.y - a.y);
		// A zero-length segment becomes a square dot.
		const double ux = len > 0 ? (b.x - a.x) / len : 1.0, uy = len > 0 ? (b.y - a.y) / len : 0.0;
		const double nx = -uy * hw, ny = ux * hw, ex = ux * hw, ey = uy * hw;
		const auto p1 = vertex(a.x - ex + nx, a.y - ey + ny),
				   p2 = vertex(b.x + ex + nx, b.y + ey + ny);
		const auto p3 = vertex(b.x + ex - nx, b.y + ey - ny),
				   p4 = vertex(a.x - ex - nx, a.y - ey - ny);
		for (auto tri : {mrpt::opengl::TTriangle(p1, p2, p3), mrpt::opengl::TTriangle(p1, p3, p4)})
		{
			for (auto& v : tri.vertices)
			{
				v.xyzrgba.r = c.R;
				v.xyzrgba.g = c.G;
				v.xyzrgba.b = c.B;
				v.xyzrgba.a = 255;
			}
			t->insertTriangle(tri);
		}
	}
	t->setColor_u8(c);
	t->setLocation(0, 0, z);
	return t;
}

void addPath(mrpt::opengl::COpenGLScene& s, const mrpt_gbaram::Trajectory& path, const Stack& st)
{
	if (path.size() < 2) return;
	Segments segs;
	for (std::size_t i = 1; i < path.size(); i++)
		segs.push_back(
			{{path[i - 1].pose.x, path[i - 1].pose.y}, {path[i].pose.x, path[i].pose.y}});
	s.insert(bands(segs, ViewColours::path, 3.0, 1 * st.dz, st));
}

void addScan(
	mrpt::opengl::COpenGLScene& s, const std::vector<mrpt::math::TPoint2D>& pts, const Stack& st)
{
	auto pc = mrpt::opengl::CPointCloud::Create();
	pc->setColor_u8(ViewColours::scan);
	pc->setPointSize(3.0f);
	pc->setLocation(0, 0, 3 * st.dz);
	for (const auto& p : pts) pc->insertPoint(p.x, p.y, 0);
	s.insert(pc);
}

void addPopulation(
	mrpt::opengl::COpenGLScene& s, const std::vector<mrpt_gbaram::MatchCandidate>& pop,
	const Stack& st)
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
	pc->setLocation(0, 0, 4 * st.dz);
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
void addPoses(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, const Stack& st)
{
	const double r = 8 * st.mpp;  // 8 pixels
	if (f.predicted)
	{
		const auto& p = *f.predicted;
		const Segments cross = {
			{{p.x - r, p.y - r}, {p.x + r, p.y + r}}, {{p.x - r, p.y + r}, {p.x + r, p.y - r}}};
		s.insert(bands(cross, ViewColours::prediction, 2.0, 5 * st.dz, st));
	}
	if (f.pose)
	{
		const auto& p = *f.pose;
		const mrpt::math::TPoint2D tip(
			p.x + 2 * r * std::cos(p.phi), p.y + 2 * r * std::sin(p.phi));
		const Segments arrow = {
			{{p.x, p.y}, tip},
			{tip, {tip.x - r * std::cos(p.phi - 0.5), tip.y - r * std::sin(p.phi - 0.5)}},
			{tip, {tip.x - r * std::cos(p.phi + 0.5), tip.y - r * std::sin(p.phi + 0.5)}}};
		s.insert(bands(arrow, ViewColours::pose, 3.0, 5 * st.dz, st));
	}
}

void addLinks(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, const Stack& st)
{
	const auto& t = f.topology;
	Segments segs;
	for (const auto& e : t.edges())
	{
		const auto &a = t.place(e.source), &b = t.place(e.target);
		segs.push_back({{a.x, a.y}, {b.x, b.y}});
	}
	if (!segs.empty()) s.insert(bands(segs, ViewColours::links, 2.0, 2 * st.dz, st));
}

/** Rejected searches thin, switched-off and proposed ones thicker,
 * accepted ones thickest and on top. */
void addLoops(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, const Stack& st)
{
	using O = mrpt_gbaram::LoopAttempt::Outcome;
	const struct
	{
		O outcome;
		mrpt::img::TColor colour;
		double px;
	} kinds[] = {
		{O::Rejected, ViewColours::loop_rejected, 1.5},
		{O::SwitchedOff, ViewColours::loop_switched_off, 2.0},
		{O::Proposed, ViewColours::loop_proposed, 2.5},
		{O::Accepted, ViewColours::loop_accepted, 3.5}};
	for (std::size_t k = 0; k < std::size(kinds); k++)
	{
		// Both ends get a square mark: most loops join keyframes a few
		// metres apart, too short a line to see on a whole map.
		Segments segs, ends;
		for (const auto& l : f.loops)
			if (l.outcome == kinds[k].outcome)
			{
				segs.push_back({l.from, l.to});
				ends.push_back({l.from, l.from});
				ends.push_back({l.to, l.to});
			}
		const double z = (6.2 + 0.1 * k) * st.dz;  // above the places
		if (segs.empty()) continue;
		s.insert(bands(segs, kinds[k].colour, kinds[k].px, z, st));
		s.insert(bands(ends, kinds[k].colour, 3 * kinds[k].px, z, st));
	}
}

void addRoute(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, const Stack& st)
{
	Segments segs;
	for (std::size_t i = 1; i < f.route.size(); i++)
	{
		const auto &a = f.topology.place(f.route[i - 1]), &b = f.topology.place(f.route[i]);
		segs.push_back({{a.x, a.y}, {b.x, b.y}});
	}
	if (!segs.empty()) s.insert(bands(segs, ViewColours::route, 7.0, 2.5 * st.dz, st));
}

void addPlaces(mrpt::opengl::COpenGLScene& s, const ViewFrame& f, const Stack& st)
{
	const auto& t = f.topology;
	for (std::size_t i = 0; i < t.numPlaces(); i++)
	{
		const auto& p = t.place(i);
		const bool sel = std::find(f.selected.begin(), f.selected.end(), i) != f.selected.end();
		auto d = mrpt::opengl::CDisk::Create(static_cast<float>((sel ? 9 : 5) * st.mpp), 0.0f);
		d->setColor_u8(sel ? mrpt::img::TColor(0, 170, 0) : ViewColours::places);
		d->setLocation(p.x, p.y, 6 * st.dz);
		s.insert(d);
		auto txt = mrpt::opengl::CText::Create(std::to_string(i));
		txt->setColor_u8(mrpt::img::TColor(0, 0, 0));
		txt->setLocation(p.x + 6 * st.mpp, p.y + 6 * st.mpp, 7 * st.dz);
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
	mrpt::opengl::COpenGLScene& scene, const ViewFrame& f, const ViewLayers& l, double zoom,
	unsigned heightPx)
{
	scene.clear();
	scene.getViewport()->setCustomBackgroundColor({0.85f, 0.85f, 0.88f, 1.0f});
	// The layers are flat, one above the other: under MRPT's orthographic
	// camera, a layer hides the one below only when the heights differ by
	// about 1 % of the zoom distance or more, so the heights follow it. The
	// view from above does not see the heights.
	const Stack st{0.002 * zoom, zoom / (2.0 * std::max(1u, heightPx))};
	if (l.grid && f.grid)
	{
		auto g = gridObject(f);
		g->setLocation(0, 0, -0.02 * zoom);
		scene.insert(g);
	}
	if (l.path) addPath(scene, f.path, st);
	if (l.links) addLinks(scene, f, st);
	if (l.loops) addLoops(scene, f, st);
	if (l.route) addRoute(scene, f, st);
	if (l.scan) addScan(scene, f.scan, st);
	if (l.population) addPopulation(scene, f.population, st);
	if (l.prediction) addPoses(scene, f, st);
	if (l.places) addPlaces(scene, f, st);
}

mrpt::img::CImage renderPicture(
	const ViewFrame& f, const ViewLayers& l, const ViewCamera& cam, unsigned width, unsigned height)
{
	mrpt::opengl::COpenGLScene scene;
	ViewScene vs;
	vs.fill(scene, f, l, cam.zoom, height);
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
