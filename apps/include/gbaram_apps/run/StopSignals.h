/* gbaram_apps — Ctrl-C and SIGTERM as a request to stop, for the run loops
 * of the apps: while a StopSignals lives, both signals only set a flag that
 * the loop polls (then it writes what it has and exits); its destructor
 * puts the previous handlers back, also when the loop throws. */
#pragma once

namespace gbaram_apps
{
class StopSignals
{
   public:
	/** Clears the flag and installs the handlers. */
	StopSignals();
	~StopSignals();
	StopSignals(const StopSignals&) = delete;
	StopSignals& operator=(const StopSignals&) = delete;

	/** True once SIGINT or SIGTERM arrived. */
	static bool requested();

   private:
	using Handler = void (*)(int);
	Handler old_int_, old_term_;
};

}  // namespace gbaram_apps
