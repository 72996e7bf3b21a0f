/* gbaram_apps — files written so that a crash or Ctrl-C midway never leaves
 * a half-written output: write to a temporary file beside the target, then
 * rename it over the target (atomic on POSIX file systems). */
#pragma once

#include <functional>
#include <string>

namespace mrpt::serialization
{
class CSerializable;
}

namespace gbaram_apps
{
/** Calls `write(tmpPath)` to produce the file, then renames tmpPath to
 * `path`. The temporary name keeps the target's extension (some writers,
 * such as CImage::saveToFile, pick the format from it). On any exception the
 * temporary file is removed and the exception re-thrown with the path. */
void writeAtomically(
	const std::string& path, const std::function<void(const std::string& tmpPath)>& write);

/** Writes `text` to `path` atomically. */
void writeTextAtomically(const std::string& path, const std::string& text);

/** Writes `obj` with MRPT serialization to a gzip file at `path`,
 * atomically (as grid.gridmap.gz and map.simplemap are written). */
void writeGzAtomically(const std::string& path, const mrpt::serialization::CSerializable& obj);

}  // namespace gbaram_apps
