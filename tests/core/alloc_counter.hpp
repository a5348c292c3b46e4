#pragma once
// Counts heap use on the calling thread while counting is on: every replaceable global
// operator new / new[] / delete / delete[] (plain, sized, aligned, nothrow) and, through the
// linker's --wrap, malloc / calloc / realloc / free / aligned_alloc / posix_memalign calls made
// from any object file linked into the executable (the core's static library included).
// Link alloc_counter.cpp only into an executable linked with
//   -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=posix_memalign
// Calls made from inside shared libraries (libc, libstdc++) to malloc are not seen by --wrap;
// the core links none that allocate, and operator new is replaced here, not wrapped.
#include <cstddef>

namespace fastnav::test {

struct AllocCounts {
  std::size_t news = 0;     ///< operator new / new[] calls, every overload
  std::size_t deletes = 0;  ///< operator delete / delete[] calls, every overload
  std::size_t mallocs = 0;  ///< malloc, calloc, realloc, aligned_alloc, posix_memalign
  std::size_t frees = 0;    ///< free
  std::size_t total() const noexcept { return news + deletes + mallocs + frees; }
};

/// Resets the counts and starts counting on this thread.
void start_counting() noexcept;
/// Stops counting on this thread and returns what was counted since start_counting().
AllocCounts stop_counting() noexcept;

}  // namespace fastnav::test
