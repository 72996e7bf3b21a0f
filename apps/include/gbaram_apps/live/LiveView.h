/* gbaram_apps — the optional live 2D view of gbaram-slam-live (--view): the
 * grid with places, links and the robot's path, in an MRPT CDisplayWindow.
 * Opens only when a display is there ($DISPLAY or $WAYLAND_DISPLAY set and
 * the window can be created); otherwise it stays off and says why. Never
 * throws. */
#pragma once

#include <gbaram_apps/io/HybridMap.h>

#include <memory>
#include <string>

namespace gbaram_apps
{
class LiveView
{
   public:
	/** nullptr (and `whyNot` set) when there is no display. */
	static std::unique_ptr<LiveView> open(std::string& whyNot);
	~LiveView();
	/** Shows the map; false once the window is closed or failed. */
	bool show(const HybridMap& map);

   private:
	LiveView() = default;
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace gbaram_apps
