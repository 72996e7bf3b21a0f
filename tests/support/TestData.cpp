/* gbaram_test — data locations and scratch folders for the tests. */
#include "TestData.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#ifndef GBARAM_DATA_DIR
#error "GBARAM_DATA_DIR must be defined by the build (tests/CMakeLists.txt)"
#endif
#ifndef GBARAM_SOURCE_CONFIG_DIR
#error "GBARAM_SOURCE_CONFIG_DIR must be defined by the build (gbaram_apps)"
#endif

namespace gbaram_test
{
std::string dataDir()
{
	if (const char* env = std::getenv("GBARAM_DATA_DIR"); env && *env) return env;
	return GBARAM_DATA_DIR;
}

std::string radishFile(const std::string& name)
{
	return dataDir() + "/radish/" + name;
}

std::string senaRawlog()
{
	return "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
}

bool fileExists(const std::string& path)
{
	std::error_code ec;
	return std::filesystem::is_regular_file(path, ec);
}

std::filesystem::path makeTempDir(const std::string& tag)
{
	namespace fs = std::filesystem;
	static std::atomic<unsigned> counter{0};
	// pid + counter make names unique within a machine; the random part
	// guards against stale folders left behind by an earlier, killed run.
	std::mt19937_64 rng(
		static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
		(static_cast<uint64_t>(::getpid()) << 32));
	const fs::path base = fs::temp_directory_path();
	for (int attempt = 0; attempt < 100; attempt++)
	{
		const fs::path p = base /
			("gbaram_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
			 "_" + std::to_string(rng() % 1000000));
		std::error_code ec;
		if (fs::create_directory(p, ec)) return p;	// false if it already existed
	}
	throw std::runtime_error("makeTempDir: could not create a folder under " + base.string());
}

std::string configDir()
{
	return GBARAM_SOURCE_CONFIG_DIR;
}

}  // namespace gbaram_test
