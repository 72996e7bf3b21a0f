#include <gbaram_apps/live/LiveView.h>
#include <gbaram_apps/run/DisplayCheck.h>
#include <mrpt/gui/CDisplayWindow.h>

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
	if (!displayAvailable(whyNot, /*waylandToo=*/true)) return nullptr;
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
