/* gbaram_apps — command-line option values, checked the same way in every
 * app. Each throws std::invalid_argument "<opt>: expected ..., got '<v>'". */
#pragma once

#include <cstdint>
#include <string>

namespace gbaram_apps
{
/** "on"/"true"/"1" or "off"/"false"/"0". */
bool parseOnOffArg(const std::string& v, const std::string& opt);

/** A non-negative integer that fits in 64 bits. */
uint64_t parseUnsignedArg(const std::string& v, const std::string& opt);

/** A finite number > 0; `what` names it in the message ("seconds"). */
double parsePositiveArg(const std::string& v, const std::string& opt, const std::string& what);

}  // namespace gbaram_apps
