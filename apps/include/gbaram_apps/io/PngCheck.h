/* gbaram_apps — is a PNG file complete? MRPT's CImage::saveToFile (OpenCV,
 * libpng on stdio) does not report a write that failed when the disk
 * filled, so every PNG the apps write is read back and checked before it
 * is renamed into place (saveImageAtomically). */
#pragma once

#include <string>

namespace gbaram_apps
{
/** What is wrong with `bytes` as a PNG file, "" when nothing: the
 * signature, then chunks whose lengths fit and whose CRCs match, IHDR
 * first, at least one IDAT, and IEND as the last chunk, ending exactly at
 * the end of the data. */
std::string pngProblem(const std::string& bytes);

/** Reads `path` and throws std::runtime_error "<what>" (empty file,
 * truncated, bad CRC...) unless it is a complete PNG. */
void requireCompletePng(const std::string& path);

}  // namespace gbaram_apps
