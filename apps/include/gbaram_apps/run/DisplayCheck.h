/* gbaram_apps — is there a display to open a window on? Checked before any
 * GUI toolkit is touched, so that without one an app says so at once
 * instead of crashing or waiting for a time-out. Used by gbaram-view (GLFW,
 * X11 only) and gbaram-slam-live --view (wxWidgets, X11 or Wayland). */
#pragma once

#include <string>

namespace gbaram_apps
{
/** True when $DISPLAY is set and, for a local X display ":N[.S]", its
 * socket /tmp/.X11-unix/XN exists; with `waylandToo`, a set
 * $WAYLAND_DISPLAY is enough. Otherwise false and `whyNot` says why
 * ("DISPLAY is not set", "no X server for DISPLAY=:3"). */
bool displayAvailable(std::string& whyNot, bool waylandToo = false);

}  // namespace gbaram_apps
