/* gbaram-live-lag — measures gbaram-slam-live's end-to-end lag: the SCIP 2.0
 * emulator (built-in room, a UTM-30LX: 1081 steps, 40 Hz, real rate) and
 * LiveSlamApp in one process, so that the time each scan left the emulator's
 * socket and the time its pose was known are on the same clock. Lag of
 * scan k = pose known - scan written to the socket (includes the TCP
 * loopback, CHokuyoURG's parsing, the sensor thread, the queue and the
 * SSGA). A measurement, not a test. */
#pragma once

#include <gbaram_apps/run/AppBase.h>

#include <string>

namespace gbaram_live_lag
{
class LiveLagApp : public gbaram_apps::AppBase
{
   public:
	LiveLagApp();
	/** Runs the measurement, prints the figures, writes OUT/lag.json. */
	int run() override;

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override {}

	double seconds_ = 60, rate_ = 40;
	unsigned beams_ = 1081;
	std::string out_ = "live-lag-out", config_;
};

}  // namespace gbaram_live_lag
