/* Test support: limiting a (child) process's address space, so that a test
 * can show that hostile input makes no huge allocation.
 *
 * Under AddressSanitizer an address-space limit cannot be used: ASan
 * reserves terabytes of virtual memory for its shadow at start-up, so a
 * limited process dies in mmap before the test runs. There the limit is
 * left out, and tools/sanitizers/env.sh sets max_allocation_size_mb
 * instead: a single allocation over 2 GiB ends the program with an ASan
 * report, which fails the test the same way. */
#pragma once

#include <sys/resource.h>

#include <cstdint>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define GBARAM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GBARAM_TEST_ASAN 1
#endif
#endif

namespace gbaram_test
{
constexpr bool kAddressSanitizer =
#ifdef GBARAM_TEST_ASAN
	true;
#else
	false;
#endif

/** Limits this process to `bytes` of address space (not under ASan). */
inline void limitAddressSpace(std::uint64_t bytes)
{
	if (kAddressSanitizer) return;
	const rlimit lim{bytes, bytes};
	setrlimit(RLIMIT_AS, &lim);
}

/** The shell command that does the same for what follows it ("" under
 * ASan), e.g. "ulimit -v 2097152; ". */
inline std::string addressLimitShellPrefix(std::uint64_t bytes)
{
	if (kAddressSanitizer) return {};
	return "ulimit -v " + std::to_string(bytes >> 10) + "; ";
}
}  // namespace gbaram_test
