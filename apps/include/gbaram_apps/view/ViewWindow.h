/* gbaram_apps — gbaram-view's window: an MRPT CDisplayWindowGUI (nanogui)
 * whose background scene is the map (ViewScene), seen from above; the mouse
 * zooms (wheel, right drag), pans (middle drag or Shift + left drag) and
 * rotates (left drag) as in every MRPT 3D view. A panel holds the controls
 * (play / pause, step, speed, jump to scan N, fit view, save picture, one
 * check box per layer) and the source's text. A left click without drag on
 * a place selects it (explore mode). Keys: space play / pause, n step,
 * f fit, s save picture. */
#pragma once

#include <gbaram_apps/view/ViewCamera.h>
#include <gbaram_apps/view/ViewScene.h>
#include <gbaram_apps/view/ViewSource.h>

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>

namespace gbaram_apps
{
struct ViewWindowOptions
{
	ViewLayers layers;
	/** Not empty: replay up to after_scans (all when unset), write this PNG
	 * (the map as the picture's camera fits it, with the panel) and close. */
	std::string screenshot;
	std::optional<std::size_t> after_scans;
	unsigned width = 1280, height = 800;  //!< window size
	unsigned picture_width = 1000, picture_height = 750;  //!< map part of --screenshot
};

/** Opens the window (nanogui::init ... shutdown) and runs until it is
 * closed or the screenshot is written. Returns the exit code: 0, or 1 when
 * the window or the picture cannot be made (one line on `err`). */
int runViewWindow(ViewSource& source, const ViewWindowOptions& options, std::ostream& err);

/** The picture --screenshot writes: the frame rendered offscreen with the
 * camera fitted to its content. */
mrpt::img::CImage screenshotPicture(const ViewFrame& f, const ViewWindowOptions& options);

}  // namespace gbaram_apps
