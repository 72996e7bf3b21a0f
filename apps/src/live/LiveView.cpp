#include <gbaram_apps/live/LiveView.h>
#include <mrpt/gui/CDisplayWindow.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace gbaram_apps
{
struct LiveView::Impl
{
	mrpt::gui::CDisplayWindow::Ptr win;
};

LiveView::~LiveView() = default;

std::unique_ptr<LiveView> LiveView::open(std::string& whyNot)
{
	const char* x = std::getenv("DISPLAY");
	const char* w = std::getenv("WAYLAND_DISPLAY");
	if ((!x || !*x) && (!w || !*w))
	{
		whyNot = "no display ($DISPLAY and $WAYLAND_DISPLAY unset)";
		return nullptr;
	}
	if (x && x[0] == ':' && (!w || !*w))
	{
		// Local X display ":N[.S]": its socket must exist, otherwise the GUI
		// toolkit would only fail after a long time-out.
		const std::string n = std::string(x + 1).substr(0, std::string(x + 1).find('.'));
		if (!std::filesystem::exists("/tmp/.X11-unix/X" + n))
		{
			whyNot = std::string("no X server for DISPLAY=") + x;
			return nullptr;
		}
	}
	try
	{
		std::unique_ptr<LiveView> v(new LiveView());
		v->impl_ = std::make_unique<Impl>();
		v->impl_->win = mrpt::gui::CDisplayWindow::Create("gbaram-slam-live", 800, 600);
		if (!v->impl_->win || !v->impl_->win->isOpen())
		{
			whyNot = "the window could not be opened";
			return nullptr;
		}
		return v;
	}
	catch (const std::exception& e)
	{
		whyNot = std::string("the window could not be opened: ") + e.what();
		return nullptr;
	}
}

bool LiveView::show(const HybridMap& map)
{
	try
	{
		if (!impl_->win || !impl_->win->isOpen()) return false;
		// Sized for the 800 x 600 window.
		mrpt_gbaram::MapPictureOptions o;
		o.max_side_px = 800;
		o.small_side_px = 560;
		o.panel_width_px = 220;
		o.scale_bar_max_px = 160;
		o.title = "gbaram-slam-live: " + std::to_string(map.trajectory.size()) + " scans";
		impl_->win->showImage(
			hybridPicture(map.grid, map.topology, &map.trajectory, {}, o).image());
		return true;
	}
	catch (const std::exception&)
	{
		impl_->win.reset();
		return false;
	}
}

}  // namespace gbaram_apps
