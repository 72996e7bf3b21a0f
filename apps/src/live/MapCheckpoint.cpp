#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/live/MapCheckpoint.h>
#include <gbaram_apps/io/OutputFolder.h>

#include <filesystem>
#include <sstream>

namespace gbaram_apps
{
namespace fs = std::filesystem;

void saveHybridMapInOrder(const std::string& dir, const HybridMap& map)
{
	fs::create_directories(dir);
	const fs::path d(dir);
	std::ostringstream g, o;
	map.topology.writeGraphML(g);
	map.topology.writeDot(o);
	writeTextAtomically((d / "topology.graphml").string(), g.str());
	writeTextAtomically((d / "topology.dot").string(), o.str());
	writeGzAtomically((d / "grid.gridmap.gz").string(), map.grid);
	saveImageAtomically((d / "hybrid.png").string(), hybridImage(map.grid, map.topology));
	writeTextAtomically(
		(d / "trajectory.txt").string(), trajectoryText(map.trajectory, &map.scan_places));
}

MapCheckpoint::MapCheckpoint(std::string dir) : dir_(std::move(dir)) {}

MapCheckpoint::~MapCheckpoint() { wait(); }

bool MapCheckpoint::startWrite(HybridMap map, std::string extraName, std::string extraText)
{
	if (busy_) return false;
	wait();
	busy_ = true;
	th_ = std::thread([this, m = std::move(map), n = std::move(extraName), t = std::move(extraText)] {
		try
		{
			saveHybridMapInOrder(dir_, m);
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
