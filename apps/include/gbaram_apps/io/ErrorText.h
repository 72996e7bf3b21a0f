/* gbaram_apps — an exception's text as one line. MRPT's exceptions carry a
 * multi-line text ("==== MRPT exception ====", "Message: ...", the
 * location and a call stack); a user gets one line. */
#pragma once

#include <cstddef>
#include <exception>
#include <string>

namespace gbaram_apps
{
/** One line out of an error text: what comes before an MRPT banner on its
 * line (e.g. "file.rawlog: "), joined with the first non-empty "Message:"
 * of the MRPT text; a text without a banner gives its first non-blank
 * line. Control characters become spaces. Never empty: "unknown error". */
std::string oneLineError(const std::string& what);

/** oneLineError(e.what()). */
std::string oneLineError(const std::exception& e);

/** Throws std::runtime_error("PATH:LINE: WHAT"), the error of a bad line in
 * a text file. */
[[noreturn]] void failAtLine(const std::string& path, std::size_t line, const std::string& what);

}  // namespace gbaram_apps
