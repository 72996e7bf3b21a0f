# Links with LLVM's lld (Debian package lld, installed by tools/setup.sh)
# when the compiler accepts -fuse-ld=lld, GCC and Clang alike. Measured on
# the 2-core CI machine (issue 12): one test program of the ASan build links
# in 1.2 s instead of 6.2 s with GNU ld (gold: 1.9 s, with a warning per
# ASan symbol), and .ci/run links about 70 programs in each of its two
# builds. GBARAM_LLD=OFF keeps the default linker.
option(GBARAM_LLD "Link with lld if the compiler accepts -fuse-ld=lld" ON)
if(GBARAM_LLD AND CMAKE_VERSION VERSION_GREATER_EQUAL 3.18)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld GBARAM_HAVE_LLD)
  if(GBARAM_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  else()
    message(STATUS "mrpt_gbaram: lld not found, linking with the default linker")
  endif()
endif()
