/* gbaram_apps — files written so that a crash, a Ctrl-C or a full disk
 * midway never leaves a half-written output: write to a temporary file
 * beside the target, check that every write and the close succeeded,
 * fsync it, rename it over the target (atomic on POSIX file systems) and
 * fsync the folder. A failed write removes the temporary file and leaves
 * the old target (or none); the error names the target. */
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace mrpt::serialization
{
class CSerializable;
}

namespace gbaram_apps
{
/** Calls `write(tmpPath)` to produce the file, then fsyncs it, renames
 * tmpPath to `path` and fsyncs the folder. The temporary name
 * (".tmp.<pid>.<name>") keeps the target's extension (some writers, such
 * as CImage::saveToFile, pick the format from it). `write` must throw when
 * it could not write everything. On any exception the temporary file is
 * removed and std::runtime_error "cannot write '<path>': <what>" thrown. */
void writeAtomically(
	const std::string& path, const std::function<void(const std::string& tmpPath)>& write);

/** Writes `bytes` to `path` atomically, with checked POSIX write(),
 * fsync() and close(). */
void writeBytesAtomically(const std::string& path, const std::string& bytes);

/** Writes `text` to `path` atomically (writeBytesAtomically). */
void writeTextAtomically(const std::string& path, const std::string& text);

/** Writes `obj` with MRPT serialization to a gzip file at `path`,
 * atomically (as grid.gridmap.gz and map.simplemap are written): serialized
 * and compressed in memory (zlib, level 1 as CFileGZOutputStream), then
 * writeBytesAtomically. CFileGZInputStream reads it back. */
void writeGzAtomically(const std::string& path, const mrpt::serialization::CSerializable& obj);

/** `data` compressed into a gzip stream (RFC 1952) at zlib `level`.
 * Throws std::runtime_error when zlib fails. */
std::string gzipBytes(const void* data, std::size_t size, int level = 1);

}  // namespace gbaram_apps
