/* mrpt_gbaram — internal: the library's sources include the checked INI
 * readers under this name; they are public in <mrpt_gbaram/OptionRead.h>. */
#pragma once

#include <mrpt_gbaram/OptionRead.h>
