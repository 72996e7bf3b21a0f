#include <gbaram_apps/live/ScanQueue.h>

#include <stdexcept>

namespace gbaram_apps
{
const char* backlogPolicyName(BacklogPolicy p)
{
	return p == BacklogPolicy::ProcessAll ? "process_all" : "drop_oldest";
}

BacklogPolicy parseBacklogPolicy(const std::string& s)
{
	if (s == "process_all") return BacklogPolicy::ProcessAll;
	if (s == "drop_oldest") return BacklogPolicy::DropOldest;
	throw std::invalid_argument("expected process_all or drop_oldest, got '" + s + "'");
}

ScanQueue::ScanQueue(BacklogPolicy policy, std::size_t max) : policy_(policy), max_(max)
{
	if (max_ == 0) throw std::invalid_argument("queue_max must be >= 1");
}

void ScanQueue::push(LiveScan s)
{
	{
		std::lock_guard<std::mutex> lk(mtx_);
		q_.push_back(std::move(s));
		while (q_.size() > max_)
		{
			q_.pop_front();
			dropped_++;
		}
		if (q_.size() > max_depth_) max_depth_ = q_.size();
	}
	cv_.notify_one();
}

std::optional<LiveScan> ScanQueue::pop(std::chrono::milliseconds timeout)
{
	std::unique_lock<std::mutex> lk(mtx_);
	if (!cv_.wait_for(lk, timeout, [&] { return !q_.empty(); })) return std::nullopt;
	LiveScan s = std::move(q_.front());
	q_.pop_front();
	return s;
}

std::size_t ScanQueue::size() const
{
	std::lock_guard<std::mutex> lk(mtx_);
	return q_.size();
}
std::size_t ScanQueue::dropped() const
{
	std::lock_guard<std::mutex> lk(mtx_);
	return dropped_;
}
std::size_t ScanQueue::maxDepth() const
{
	std::lock_guard<std::mutex> lk(mtx_);
	return max_depth_;
}

}  // namespace gbaram_apps
