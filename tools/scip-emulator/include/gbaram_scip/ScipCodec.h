/* gbaram_scip — the byte-level rules of Hokuyo's SCIP 2.0 protocol: the
 * line checksum and the 2/3/4-character encoding of numbers. No I/O.
 *
 *  - checksum: (sum of the bytes & 0x3F) + 0x30, one printable character;
 *  - a number of N characters: big-endian groups of 6 bits, each + 0x30
 *    (ranges use 3 characters, up to 262143 mm; timestamps 4 characters);
 *  - a reply line is `payload checksum LF`; scan data is cut into lines of
 *    at most 64 payload characters, each with its own checksum. */
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gbaram_scip
{
/** SCIP 2.0 checksum of `bytes`. */
char checksum(std::string_view bytes);

/** `value` in `chars` characters (2, 3 or 4). Throws std::out_of_range when
 * it does not fit (>= 2^(6*chars)) and std::invalid_argument for another
 * width. */
std::string encode(uint32_t value, int chars);

/** Inverse of encode(); any length 1..4. Throws std::invalid_argument on a
 * character outside 0x30..0x6F. */
uint32_t decode(std::string_view chars);

/** `payload` + checksum(payload) + LF. */
std::string line(std::string_view payload);

/** Encoded data cut into lines of at most 64 characters, each line() framed. */
std::string dataBlock(std::string_view encoded);

}  // namespace gbaram_scip
