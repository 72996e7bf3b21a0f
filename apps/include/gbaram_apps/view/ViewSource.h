/* gbaram_apps — what a gbaram-view window shows: a replay of a log through
 * the builder (ReplaySession) or a saved hybrid map (ExploreSession). The
 * window only talks to this interface. */
#pragma once

#include <gbaram_apps/view/ViewFrame.h>
#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <string>

namespace gbaram_apps
{
class ViewSource
{
   public:
	virtual ~ViewSource() = default;
	/** Whether step() can advance (a replay that has not ended). */
	virtual bool canStep() const = 0;
	/** Processes one more scan; false when there is nothing more to do. */
	virtual bool step() = 0;
	/** Back to the state before the first scan, so that stepping again
	 * gives the same states as the first time. False when the source
	 * cannot (a saved map has no start to go back to). */
	virtual bool rewind() { return false; }
	/** Scans processed so far (0 for a saved map). */
	virtual std::size_t position() const = 0;
	/** What to draw now. */
	virtual ViewFrame frame() const = 0;
	/** A click on the map at world point (x, y), with `radius` [m] the
	 * click's tolerance. Returns whether the view changed. */
	virtual bool click(double x, double y, double radius) = 0;
	/** For window titles: "replay of LOG" or "map DIR". */
	virtual std::string title() const = 0;
};

}  // namespace gbaram_apps
