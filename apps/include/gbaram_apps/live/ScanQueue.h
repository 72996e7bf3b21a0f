/* gbaram_apps — the hand-over between the sensor thread and the SLAM: a
 * FIFO of scans with a stated backlog policy, counted.
 *
 *  - ProcessAll: every scan is processed, in order; when SLAM is slower
 *    than the laser the lag grows. Only beyond `max` queued scans (a memory
 *    bound, 60 s at 40 Hz by default) the oldest is dropped, and counted.
 *  - DropOldest: at most `max` scans wait; a new scan pushes out the oldest
 *    (counted), so the lag stays bounded and scans are lost instead. */
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace gbaram_apps
{
enum class BacklogPolicy
{
	ProcessAll,
	DropOldest
};
const char* backlogPolicyName(BacklogPolicy p);	 //!< "process_all" | "drop_oldest"
/** Throws std::invalid_argument naming the accepted values. */
BacklogPolicy parseBacklogPolicy(const std::string& s);

/** A scan with the (steady) time the sensor thread received it. */
struct LiveScan
{
	mrpt::obs::CObservation2DRangeScan::Ptr scan;
	std::chrono::steady_clock::time_point received;
	std::size_t seq = 0;  //!< 0-based order of arrival
};

class ScanQueue
{
   public:
	ScanQueue(BacklogPolicy policy, std::size_t max);
	void push(LiveScan s);
	/** Waits up to `timeout` for a scan. */
	std::optional<LiveScan> pop(std::chrono::milliseconds timeout);
	std::size_t size() const;
	std::size_t dropped() const;  //!< scans discarded by the policy
	std::size_t maxDepth() const;  //!< largest backlog seen
	BacklogPolicy policy() const { return policy_; }
	std::size_t capacity() const { return max_; }

   private:
	const BacklogPolicy policy_;
	const std::size_t max_;
	mutable std::mutex mtx_;
	std::condition_variable cv_;
	std::deque<LiveScan> q_;
	std::size_t dropped_ = 0, max_depth_ = 0;
};

}  // namespace gbaram_apps
