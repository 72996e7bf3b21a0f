/* gbaram_apps — the periodic rewrite of the hybrid map folder during a live
 * run, in a background thread so that SLAM does not wait for the disk.
 *
 * saveHybridMap replaces each file atomically, in an order that keeps the
 * folder loadable (loadHybridMap) after a kill at any moment (HybridMap.h). */
#pragma once

#include <gbaram_apps/io/HybridMap.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace gbaram_apps
{
class MapCheckpoint
{
   public:
	explicit MapCheckpoint(std::string dir);
	~MapCheckpoint();
	MapCheckpoint(const MapCheckpoint&) = delete;
	MapCheckpoint& operator=(const MapCheckpoint&) = delete;

	/** Starts writing `map` unless a write is still running (then returns
	 * false and the map is skipped). */
	bool startWrite(HybridMap map, std::string extraName = {}, std::string extraText = {});
	/** Waits for the running write. */
	void wait();
	std::size_t written() const { return written_; }
	/** The last write error ("" if none); cleared when read. */
	std::string takeError();

   private:
	std::string dir_;
	std::thread th_;
	std::atomic<bool> busy_{false};
	std::atomic<std::size_t> written_{0};
	std::mutex mtx_;
	std::string error_;
};

}  // namespace gbaram_apps
