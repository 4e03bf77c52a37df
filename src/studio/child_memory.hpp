// The memory bound of a studio child process (child_job, symbolic_child): RLIMIT_AS on the child's
// address space, so that a synthesis or a controller that grows without end fails in its own process
// (bad_alloc, or killed) instead of taking the machine from the server.
//
// Not under AddressSanitizer: its shadow memory reserves terabytes of address space up front, and
// any RLIMIT_AS a run could live with would make every allocation fail.
#pragma once

#include <sys/resource.h>

#include <cstddef>

namespace mnemo::studio {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif

// Called in the child, after fork, before any work.
inline void limit_child_memory(std::size_t bytes) {
  if (kAddressSanitizer) return;
  rlimit memory{bytes, bytes};
  ::setrlimit(RLIMIT_AS, &memory);
}

}  // namespace mnemo::studio
