/* gbaram_test — where the tests find their data, and scratch folders. */
#pragma once

#include <filesystem>
#include <string>

namespace gbaram_test
{
/** The repository's datasets/ folder: env var GBARAM_DATA_DIR if set,
 * otherwise the GBARAM_DATA_DIR the build was configured with. */
std::string dataDir();

/** dataDir() + "/radish/" + name (e.g. "intel.clf.gz"). */
std::string radishFile(const std::string& name);

/** The SENA one-loop rawlog shipped by the Debian mrpt datasets package. */
std::string senaRawlog();

/** True if `path` names an existing regular file (or a symlink to one). */
bool fileExists(const std::string& path);

/** Creates and returns a new, empty, uniquely named folder
 * <temp_directory_path()>/gbaram_<tag>_<unique>. The caller removes it. */
std::filesystem::path makeTempDir(const std::string& tag);

/** The source tree's config/ folder (GBARAM_SOURCE_CONFIG_DIR). */
std::string configDir();

}  // namespace gbaram_test
