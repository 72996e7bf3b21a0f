/* gbaram_apps — gbaram-view's camera: an orthographic view straight down on
 * the map plane, x to the right and y up, square pixels. With MRPT's
 * orthographic CCamera, an image `height` pixels tall shows zoom / 2 metres
 * vertically, so px_per_m = 2 * height / zoom. */
#pragma once

#include <gbaram_apps/view/ViewFrame.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/opengl/CCamera.h>

namespace gbaram_apps
{
struct ViewCamera
{
	double cx = 0, cy = 0;	//!< world point at the image centre [m]
	double zoom = 20;  //!< MRPT zoom distance; the view is zoom / 2 m tall

	double pxPerMetre(unsigned height) const { return 2.0 * height / zoom; }
	/** Pixel (column, row; row 0 at the top) of a world point in a
	 * width x height image. */
	mrpt::math::TPoint2D toPixel(
		const mrpt::math::TPoint2D& p, unsigned width, unsigned height) const;
	/** The world point under pixel (column, row). */
	mrpt::math::TPoint2D toWorld(double col, double row, unsigned width, unsigned height) const;
	/** Sets an MRPT camera (orthographic, looking down) to this view. */
	void apply(mrpt::opengl::CCamera& cam) const;
};

/** The box a frame's map covers: the centres of the observed grid cells
 * (p(free) not within 0.02 of 0.5), the path and the places; [-1, 1]^2
 * when empty. */
struct ViewBox
{
	double x0 = -1, y0 = -1, x1 = 1, y1 = 1;
};
ViewBox contentBox(const ViewFrame& f);

/** The camera that shows `box` plus a 5 % margin on each side, centred,
 * in a width x height image. */
ViewCamera fitCamera(const ViewBox& box, unsigned width, unsigned height);

}  // namespace gbaram_apps
