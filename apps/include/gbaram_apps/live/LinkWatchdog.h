/* gbaram_apps — when gbaram-slam-live reports the laser link down, and up
 * again: down once no scan has come for `timeout_s`, up at the first scan
 * after that. Pure logic on time points (the caller passes the clock). */
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace gbaram_apps
{
class LinkWatchdog
{
   public:
	using time_point = std::chrono::steady_clock::time_point;
	explicit LinkWatchdog(double timeout_s) : timeout_s_(timeout_s) {}

	/** `lastScan`: when the last scan arrived (or when the sensor started).
	 * Returns the message to show when the state changes, naming `sensor`. */
	std::optional<std::string> update(
		time_point now, time_point lastScan, const std::string& sensor);

	bool up() const { return up_; }
	std::size_t outages() const { return outages_; }
	double downtimeSeconds() const { return downtime_s_; }

   private:
	double timeout_s_;
	bool up_ = true;
	time_point down_since_{};
	std::size_t outages_ = 0;
	double downtime_s_ = 0;
};

}  // namespace gbaram_apps
