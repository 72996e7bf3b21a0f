# Precompiled headers: the heavy third-party headers (MRPT, Eigen through
# MRPT, Boost.Graph, GoogleTest, the standard library) are parsed once per
# PCH instead of once per source file. Measured on the 2-core CI machine
# under load (issue 12), the library's sources one at a time:
#   Clang, the ASan build: the PCH takes 28 s, then a file 2.8 to 16.7 s
#     instead of 9.8 to 26.9 s (half the time): ON by default.
#   GCC, Release: the PCH is 300 MB and takes 79 s; a file then takes
#     about 2 s less on average, some more (loading the PCH costs GCC
#     seconds), which does not pay for it: OFF by default.
#
# Only third-party headers go in: a project header in a PCH would rebuild
# every file when it changes and would hide a missing include. Each source
# file still includes what it uses (the PCH only makes that cheap).
#
# One PCH per "host" target, reused by the targets of the same kind (GCC
# uses a PCH only when it was built with the same -fPIC / -fPIE and the
# macros it saw are defined the same way; more macros are fine, so a host
# has the fewest):
#   mrpt_gbaram        its own (Ceres' glog macros are private to it)
#   gbaram_io          its own; the other static libraries reuse it
#   the first test     its own (with gtest.h); the other tests reuse it
# GBARAM_PCH=OFF builds without them (as the GCC build of .ci/run does, so
# a missing include still fails CI).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(GBARAM_PCH_DEFAULT ON)
else()
  set(GBARAM_PCH_DEFAULT OFF)
endif()
option(GBARAM_PCH "Precompile the heavy third-party headers (default: on with Clang)"
  ${GBARAM_PCH_DEFAULT})

set(GBARAM_PCH_HEADERS
  <algorithm> <chrono> <cmath> <cstdint> <cstdio> <cstdlib> <cstring> <filesystem>
  <fstream> <functional> <limits> <map> <memory> <optional> <random> <sstream>
  <stdexcept> <string> <utility> <vector>
  <mrpt/config/CConfigFileBase.h> <mrpt/config/CConfigFileMemory.h>
  <mrpt/config/CLoadableOptions.h> <mrpt/core/bits_math.h> <mrpt/img/CImage.h>
  <mrpt/maps/COccupancyGridMap2D.h> <mrpt/math/TPose2D.h> <mrpt/math/wrap2pi.h>
  <mrpt/obs/CObservation2DRangeScan.h> <mrpt/poses/CPose2D.h> <mrpt/poses/CPose3D.h>
  <mrpt/serialization/CArchive.h> <mrpt/slam/CMetricMapBuilder.h> <mrpt/system/datetime.h>
  <boost/graph/adjacency_list.hpp>)

# Gives `target` its own PCH of GBARAM_PCH_HEADERS and ARGN.
function(gbaram_pch target)
  if(GBARAM_PCH)
    target_precompile_headers(${target} PRIVATE ${GBARAM_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

# `target` reuses the PCH of `host` (made by gbaram_pch).
function(gbaram_pch_reuse target host)
  if(GBARAM_PCH)
    target_precompile_headers(${target} REUSE_FROM ${host})
  endif()
endfunction()
