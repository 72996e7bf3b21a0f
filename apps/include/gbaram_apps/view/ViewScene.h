/* gbaram_apps — gbaram-view's drawing: a ViewFrame as an MRPT 3D scene (the
 * grid as a texture on the z = 0 plane, the other layers just above it), the
 * same scene rendered offscreen (mrpt::opengl::CFBORender, EGL) into a
 * picture with the panel text beside it (saved with saveImageAtomically,
 * HybridMap.h, which checks the PNG). */
#pragma once

#include <gbaram_apps/view/ViewCamera.h>
#include <gbaram_apps/view/ViewFrame.h>
#include <mrpt/img/CImage.h>
#include <mrpt/img/TColor.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfObjects.h>

#include <string>

namespace gbaram_apps
{
/** The colours of the layers (the tests look for them). */
struct ViewColours
{
	static constexpr mrpt::img::TColor path{20, 80, 230};
	static constexpr mrpt::img::TColor scan{230, 20, 20};
	static constexpr mrpt::img::TColor links{0, 150, 200};
	static constexpr mrpt::img::TColor places{150, 40, 170};
	static constexpr mrpt::img::TColor route{255, 140, 0};
	static constexpr mrpt::img::TColor prediction{230, 0, 230};
	static constexpr mrpt::img::TColor pose{0, 160, 0};
	/** Loop-closure searches (LoopLine) by outcome. */
	static constexpr mrpt::img::TColor loop_accepted{0, 120, 60};
	static constexpr mrpt::img::TColor loop_proposed{220, 190, 0};
	static constexpr mrpt::img::TColor loop_rejected{200, 0, 90};
	static constexpr mrpt::img::TColor loop_switched_off{110, 110, 140};
};

/** Keeps the grid's texture between calls: it is rebuilt only when the
 * frame's grid_version changes. */
class ViewScene
{
   public:
	/** Replaces the content of `scene` with the frame's enabled layers,
	 * stacked and sized (widths in pixels) for a camera at this zoom
	 * distance (ViewCamera::zoom) on a view `heightPx` pixels tall. */
	void fill(
		mrpt::opengl::COpenGLScene& scene, const ViewFrame& f, const ViewLayers& l, double zoom,
		unsigned heightPx);

   private:
	mrpt::opengl::CSetOfObjects::Ptr gridObject(const ViewFrame& f);

	mrpt::opengl::CSetOfObjects::Ptr grid_;
	std::size_t grid_version_ = static_cast<std::size_t>(-1);
	const void* grid_ptr_ = nullptr;
};

/** The grid as an RGB picture, one pixel per cell, row 0 = the lowest y
 * (p(free) 1 white, 0 black, unknown mid grey). */
mrpt::img::CImage gridTexture(const mrpt::maps::COccupancyGridMap2D& grid);

/** Width of the panel stripe right of the map in renderPicture(). */
constexpr unsigned kPanelWidth = 300;

/** Renders the frame offscreen: a width x height picture of the map seen by
 * `cam`, then a kPanelWidth stripe on the right with f.panel's lines.
 * Throws std::runtime_error when no OpenGL (EGL) context can be made. */
mrpt::img::CImage renderPicture(
	const ViewFrame& f, const ViewLayers& l, const ViewCamera& cam, unsigned width,
	unsigned height);

}  // namespace gbaram_apps
