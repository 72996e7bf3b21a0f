#include <gbaram_apps/run/DisplayCheck.h>

#include <cstdlib>
#include <filesystem>

namespace gbaram_apps
{
bool displayAvailable(std::string& whyNot, bool waylandToo)
{
	const char* w = std::getenv("WAYLAND_DISPLAY");
	if (waylandToo && w && *w) return true;
	const char* x = std::getenv("DISPLAY");
	if (!x || !*x)
	{
		whyNot = waylandToo ? "no display ($DISPLAY and $WAYLAND_DISPLAY unset)"
							: "DISPLAY is not set";
		return false;
	}
	const std::string d(x);
	if (d[0] == ':')
	{
		// A local display: without its socket, the toolkit would fail only
		// after trying to connect, or after a long time-out.
		const std::string n = d.substr(
			1, d.find('.') == std::string::npos ? std::string::npos : d.find('.') - 1);
		if (n.empty() || !std::filesystem::exists("/tmp/.X11-unix/X" + n))
		{
			whyNot = "no X server for DISPLAY=" + d;
			return false;
		}
	}
	return true;
}

}  // namespace gbaram_apps
