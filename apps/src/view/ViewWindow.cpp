#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/view/ViewControls.h>
#include <gbaram_apps/view/ViewWindow.h>
#include <mrpt/gui/CDisplayWindowGUI.h>
#include <mrpt/math/TLine3D.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace gbaram_apps
{
mrpt::img::CImage screenshotPicture(const ViewFrame& f, const ViewWindowOptions& o)
{
	const ViewCamera cam = fitCamera(contentBox(f), o.picture_width, o.picture_height);
	return renderPicture(f, o.layers, cam, o.picture_width, o.picture_height);
}

namespace
{
constexpr int kPanelLines = 19;

class ViewWindow : public mrpt::gui::CDisplayWindowGUI
{
   public:
	ViewWindow(ViewSource& src, const ViewWindowOptions& o)
		: CDisplayWindowGUI(src.title(), o.width, o.height), src_(src), o_(o), ctl_(src)
	{
		background_scene = mrpt::opengl::COpenGLScene::Create();
		camera().setCameraProjective(false);
		buildControls();
		refresh(true);
		addLoopCallback([this]() { tick(); });
		addKeyboardCallback([this](int key, int, int action, int) { return onKey(key, action); });
	}
	/** Set when the screenshot could not be written. */
	std::string error;

   protected:
	bool mouseButtonEvent(
		const nanogui::Vector2i& p, int button, bool down, int modifiers) override;

   private:
	void buildControls();
	void addLayerBoxes(nanogui::Widget* w);
	void tick();
	void togglePlay();
	void stepOnce();
	/** The play button's caption follows ctl_.playing(). */
	void showPlaying();
	void refresh(bool fit);
	void fitNow();
	bool onKey(int key, int action);
	void savePicture();
	void finishScreenshot();

	ViewSource& src_;
	ViewWindowOptions o_;
	ViewControls ctl_;
	ViewScene scene_;
	ViewFrame frame_;
	bool auto_fit_ = true;
	nanogui::Button* play_ = nullptr;
	std::vector<nanogui::Label*> lines_;
	nanogui::Vector2i press_{0, 0};
	float fitted_zoom_ = 0;
	float filled_zoom_ = 1;	 //!< the zoom the scene's layers are stacked for
};

void ViewWindow::buildControls()
{
	auto* w = createManagedSubWindow("gbaram-view");
	w->setPosition({5, 5});
	w->setLayout(new nanogui::GroupLayout(6, 4, 8, 8));
	auto* row = new nanogui::Widget(w);
	row->setLayout(
		new nanogui::BoxLayout(nanogui::Orientation::Horizontal, nanogui::Alignment::Middle, 0, 4));
	const bool replay = src_.canStep();
	play_ = new nanogui::Button(row, "Play");
	play_->setCallback([this]() { togglePlay(); });
	(new nanogui::Button(row, "Step"))->setCallback([this]() { stepOnce(); });
	(new nanogui::Button(row, "Fit"))->setCallback([this]() { fitNow(); });
	(new nanogui::Button(row, "Save picture"))->setCallback([this]() { savePicture(); });
	play_->setEnabled(replay);
	auto* speed = new nanogui::Label(w, "speed: 1 scan / frame");
	auto* slider = new nanogui::Slider(w);
	slider->setRange(
		{static_cast<float>(ViewControls::kMinSpeed), static_cast<float>(ViewControls::kMaxSpeed)});
	slider->setValue(static_cast<float>(ctl_.speed()));
	slider->setCallback([this, speed](float v) {
		ctl_.setSpeed(static_cast<int>(std::lround(v)));
		speed->setCaption("speed: " + std::to_string(ctl_.speed()) + " scans / frame");
	});
	auto* jrow = new nanogui::Widget(w);
	jrow->setLayout(
		new nanogui::BoxLayout(nanogui::Orientation::Horizontal, nanogui::Alignment::Middle, 0, 4));
	new nanogui::Label(jrow, "jump to scan");
	auto* box = new nanogui::IntBox<int>(jrow, 1);
	box->setEditable(true);
	box->setFixedWidth(90);
	box->setMinValue(0);
	(new nanogui::Button(jrow, "Go"))->setCallback([this, box]() {
		const std::size_t before = src_.position();
		if (!ctl_.jumpTo(static_cast<std::size_t>(std::max(0, box->value()))))
			lines_.back()->setCaption("cannot go back in a saved map");
		else if (src_.position() < before)
			refresh(false);	 // rewound: the replay starts again
		showPlaying();
	});
	addLayerBoxes(w);
	for (int i = 0; i < kPanelLines; i++)
	{
		lines_.push_back(new nanogui::Label(w, " "));
		lines_.back()->setFixedWidth(300);
	}
	performLayout();
}

void ViewWindow::addLayerBoxes(nanogui::Widget* w)
{
	auto* grid = new nanogui::Widget(w);
	grid->setLayout(new nanogui::GridLayout(
		nanogui::Orientation::Horizontal, 2, nanogui::Alignment::Minimum, 0, 3));
	for (const auto& name : viewLayerNames())
	{
		bool* flag = layerFlag(o_.layers, name);
		auto* cb = new nanogui::CheckBox(grid, name);
		cb->setChecked(*flag);
		cb->setCallback([this, flag](bool on) {
			*flag = on;
			refresh(false);
		});
	}
}

void ViewWindow::fitNow()
{
	const ViewCamera c = fitCamera(contentBox(frame_), width(), height());
	camera().setCameraPointing(static_cast<float>(c.cx), static_cast<float>(c.cy), 0);
	camera().setZoomDistance(static_cast<float>(c.zoom));
	camera().setElevationDegrees(90);
	camera().setAzimuthDegrees(-90);
	fitted_zoom_ = camera().getZoomDistance();
	auto_fit_ = true;
}

void ViewWindow::refresh(bool fit)
{
	frame_ = src_.frame();
	// Follow the growing map until the user zooms or pans.
	if (auto_fit_ && fitted_zoom_ != 0 && camera().getZoomDistance() != fitted_zoom_)
		auto_fit_ = false;
	if (fit || auto_fit_) fitNow();
	{
		std::lock_guard<std::mutex> lock(background_scene_mtx);
		filled_zoom_ = camera().getZoomDistance();
		scene_.fill(*background_scene, frame_, o_.layers, filled_zoom_, height());
	}
	for (int i = 0; i < kPanelLines; i++)
		lines_[i]->setCaption(
			i < static_cast<int>(frame_.panel.size()) ? frame_.panel[i] : std::string(" "));
}

void ViewWindow::showPlaying()
{
	play_->setCaption(ctl_.playing() ? "Pause" : "Play");
}

void ViewWindow::togglePlay()
{
	ctl_.togglePlay();
	showPlaying();
}

void ViewWindow::stepOnce()
{
	if (ctl_.stepOnce()) refresh(false);
	showPlaying();
}

void ViewWindow::tick()
{
	if (!o_.screenshot.empty())
	{
		const std::size_t target = o_.after_scans ? *o_.after_scans : static_cast<std::size_t>(-1);
		if (ctl_.advanceTo(target, 100)) refresh(false);
		if (src_.position() >= target || !src_.canStep()) finishScreenshot();
		return;
	}
	// The layers' heights follow the zoom (ViewScene::fill).
	const float z = camera().getZoomDistance();
	const bool zoomed = z > 1.25f * filled_zoom_ || z < 0.8f * filled_zoom_;
	const bool wasPlaying = ctl_.playing();
	if (ctl_.tick(50) || zoomed) refresh(false);
	if (wasPlaying != ctl_.playing()) showPlaying();
}

void ViewWindow::finishScreenshot()
{
	try
	{
		saveImageAtomically(o_.screenshot, screenshotPicture(src_.frame(), o_));
	}
	catch (const std::exception& e)
	{
		error = e.what();
	}
	o_.screenshot.clear();
	setVisible(false);
	nanogui::leave();
}

void ViewWindow::savePicture()
{
	ViewCamera c;
	c.cx = camera().getCameraPointingX();
	c.cy = camera().getCameraPointingY();
	c.zoom = camera().getZoomDistance();
	const std::string file = "gbaram-view-" + std::to_string(src_.position()) + ".png";
	try
	{
		saveImageAtomically(file, renderPicture(frame_, o_.layers, c, width(), height()));
		lines_.back()->setCaption("saved " + file);
	}
	catch (const std::exception& e)
	{
		lines_.back()->setCaption(std::string("not saved: ") + e.what());
	}
}

bool ViewWindow::onKey(int key, int action)
{
	if (action != GLFW_PRESS) return false;
	if (key == GLFW_KEY_SPACE)
		togglePlay();
	else if (key == GLFW_KEY_N)
		stepOnce();
	else if (key == GLFW_KEY_F)
		fitNow();
	else if (key == GLFW_KEY_S)
		savePicture();
	else
		return false;
	return true;
}

bool ViewWindow::mouseButtonEvent(const nanogui::Vector2i& p, int button, bool down, int modifiers)
{
	const bool onWidget = findWidget(p) != this;
	const bool handled = CDisplayWindowGUI::mouseButtonEvent(p, button, down, modifiers);
	if (button != GLFW_MOUSE_BUTTON_LEFT || onWidget) return handled;
	if (down)
	{
		press_ = p;
		return handled;
	}
	if (std::abs(p.x() - press_.x()) + std::abs(p.y() - press_.y()) > 4) return handled;
	mrpt::math::TLine3D ray;
	background_scene->getViewport()->get3DRayForPixelCoord(p.x(), p.y(), ray);
	if (std::abs(ray.director[2]) < 1e-9) return handled;
	const double t = -ray.pBase.z / ray.director[2];
	const double x = ray.pBase.x + t * ray.director[0], y = ray.pBase.y + t * ray.director[1];
	// 15 pixels around the place.
	const double radius = 15.0 * camera().getZoomDistance() / (2.0 * height());
	if (src_.click(x, y, radius)) refresh(false);
	return true;
}
}  // namespace

int runViewWindow(ViewSource& source, const ViewWindowOptions& options, std::ostream& err)
{
	std::string error;
	try
	{
		nanogui::init();
	}
	catch (const std::exception& e)
	{
		err << "gbaram-view: no display (" << e.what() << ")\n";
		return 1;
	}
	try
	{
		ViewWindow win(source, options);
		win.drawAll();
		win.setVisible(true);
		nanogui::mainloop(20);
		error = win.error;
	}
	catch (const std::exception& e)
	{
		error = e.what();
	}
	nanogui::shutdown();
	if (error.empty()) return 0;
	err << "gbaram-view: error: " << error << "\n";
	return 1;
}

}  // namespace gbaram_apps
