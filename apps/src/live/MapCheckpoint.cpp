#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/live/MapCheckpoint.h>

#include <filesystem>

namespace gbaram_apps
{
namespace fs = std::filesystem;

MapCheckpoint::MapCheckpoint(std::string dir) : dir_(std::move(dir)) {}

MapCheckpoint::~MapCheckpoint()
{
	wait();
}

bool MapCheckpoint::startWrite(HybridMap map, std::string extraName, std::string extraText)
{
	if (busy_) return false;
	wait();
	busy_ = true;
	th_ = std::thread(
		[this, m = std::move(map), n = std::move(extraName), t = std::move(extraText)] {
		try
		{
			saveHybridMap(dir_, m);
			if (!n.empty()) writeTextAtomically((fs::path(dir_) / n).string(), t);
			written_++;
		}
		catch (const std::exception& e)
		{
			std::lock_guard<std::mutex> lk(mtx_);
			error_ = e.what();
		}
		busy_ = false;
	});
	return true;
}

void MapCheckpoint::wait()
{
	if (th_.joinable()) th_.join();
}

std::string MapCheckpoint::takeError()
{
	std::lock_guard<std::mutex> lk(mtx_);
	std::string e;
	e.swap(error_);
	return e;
}

}  // namespace gbaram_apps
