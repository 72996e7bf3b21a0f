/* gbaram_apps — is there a display to open a window on? Checked before any
 * GUI toolkit is touched, so that without one an app says so at once
 * instead of crashing or waiting for a time-out. */
#pragma once

#include <string>

namespace gbaram_apps
{
/** True when $DISPLAY is set and, for a local X display ":N[.S]", its
 * socket /tmp/.X11-unix/XN exists. Otherwise false and `whyNot` says why
 * ("DISPLAY is not set", "no X server for DISPLAY=:3"). */
bool displayAvailable(std::string& whyNot);

}  // namespace gbaram_apps
