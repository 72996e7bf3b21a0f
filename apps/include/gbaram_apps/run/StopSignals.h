/* gbaram_apps — the signals of the apps. Ctrl-C and SIGTERM as a request
 * to stop, for the run loops: while a StopSignals lives, both signals only
 * set a flag that the loop polls (then it writes what it has and exits);
 * its destructor puts the previous handlers back, also when the loop
 * throws. SIGPIPE is ignored by every app (ignoreBrokenPipe, called by
 * AppBase::initialize): a write to a closed socket or pipe fails with
 * EPIPE, which the writer reports, instead of killing the program. */
#pragma once

namespace gbaram_apps
{
/** Ignores SIGPIPE from now on, for the whole process: a laser driver
 * writing to a TCP link the laser closed (CHokuyoURG over
 * CClientTCPSocket, which sends without MSG_NOSIGNAL) gets EPIPE, an error
 * it reports, and the app reconnects instead of dying with exit code 141.
 * Idempotent. */
void ignoreBrokenPipe();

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
