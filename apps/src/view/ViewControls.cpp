#include <gbaram_apps/view/ViewControls.h>

#include <algorithm>
#include <chrono>

namespace gbaram_apps
{
bool ViewControls::togglePlay()
{
	playing_ = !playing_ && src_.canStep();
	return playing_;
}

void ViewControls::setSpeed(int scansPerFrame)
{
	speed_ = std::clamp(scansPerFrame, kMinSpeed, kMaxSpeed);
}

bool ViewControls::stepOnce()
{
	playing_ = false;
	jump_to_.reset();
	return src_.canStep() && src_.step();
}

bool ViewControls::jumpTo(std::size_t n)
{
	if (n < src_.position() && !src_.rewind()) return false;
	playing_ = false;
	jump_to_ = n;
	if (src_.position() >= n) jump_to_.reset();
	return true;
}

bool ViewControls::advanceTo(std::size_t target, double budgetMs)
{
	const auto t0 = std::chrono::steady_clock::now();
	bool moved = false;
	while (src_.position() < target && src_.canStep())
	{
		moved = src_.step() || moved;
		const std::chrono::duration<double, std::milli> d = std::chrono::steady_clock::now() - t0;
		if (d.count() > budgetMs) break;
	}
	return moved;
}

bool ViewControls::tick(double budgetMs)
{
	bool moved = false;
	if (jump_to_)
	{
		moved = advanceTo(*jump_to_, budgetMs);
		if (src_.position() >= *jump_to_ || !src_.canStep()) jump_to_.reset();
	}
	else if (playing_)
		moved = advanceTo(src_.position() + static_cast<std::size_t>(speed_), budgetMs);
	if (!src_.canStep()) playing_ = false;
	return moved;
}

}  // namespace gbaram_apps
