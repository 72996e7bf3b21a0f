/* gbaram_apps — what gbaram-view's buttons and keys do, without the window:
 * play / pause, step one scan, speed, jump to scan N (forwards by stepping,
 * backwards by replaying the source from its start), and how far one frame
 * of the window's loop advances. ViewWindow only forwards its widgets'
 * events here, so the controls are tested without a display. */
#pragma once

#include <gbaram_apps/view/ViewSource.h>

#include <cstddef>
#include <optional>

namespace gbaram_apps
{
class ViewControls
{
   public:
	static constexpr int kMinSpeed = 1, kMaxSpeed = 50;	 //!< scans per frame

	explicit ViewControls(ViewSource& src) : src_(src) {}

	bool playing() const { return playing_; }
	/** Play / pause; a source that cannot step (a saved map, a replay at
	 * its end) stays paused. Returns playing(). */
	bool togglePlay();
	int speed() const { return speed_; }
	/** Clamped to [kMinSpeed, kMaxSpeed]. */
	void setSpeed(int scansPerFrame);
	/** One scan; pauses. False when the source cannot step. */
	bool stepOnce();
	/** Go to the state after `n` scans. Forwards, the next frames step
	 * towards it; backwards, the source is replayed from its start (false,
	 * and nothing changes, when it cannot be). n = 0 is the start. */
	bool jumpTo(std::size_t n);
	/** The scan count a jump is still heading for. */
	std::optional<std::size_t> jumpTarget() const { return jump_to_; }

	/** One frame of the window's loop: steps the source towards the jump
	 * target, or by speed() scans while playing, for at most `budgetMs`
	 * [ms]. True when the source moved. Playing stops at the end. */
	bool tick(double budgetMs);
	/** Steps until `target` scans (or the end), for at most `budgetMs`. */
	bool advanceTo(std::size_t target, double budgetMs);

   private:
	ViewSource& src_;
	bool playing_ = false;
	int speed_ = kMinSpeed;
	std::optional<std::size_t> jump_to_;
};

}  // namespace gbaram_apps
