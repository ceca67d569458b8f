#pragma once

#include <cstdint>

namespace hpomdp::benchmarking {

/// True when the counter sees every heap allocation: malloc, calloc, realloc,
/// aligned_alloc, posix_memalign and memalign are replaced (glibc without
/// AddressSanitizer), so Eigen's allocations, which use std::malloc, are
/// counted. Otherwise only operator new is counted.
bool CountsMalloc();

/// Counts the heap allocations of the whole program (every thread) made while
/// it is running: from construction (or Resume()) to destruction (or Pause()).
/// Used to check that a steady-state step allocates nothing.
///
/// The replacements of malloc & co. (or of operator new) are defined in the
/// same object file of hpomdp::benchmarking as this class, so linking that
/// library and using the counter installs them exactly once per program; do
/// not link another malloc replacement (tcmalloc, jemalloc) with it. One
/// counter at a time: constructing one resets the count.
class AllocationCounter {
 public:
  /// Resets the count to zero and starts counting.
  AllocationCounter();
  /// Stops counting.
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Stops counting, keeping the count (e.g. around a benchmark's own bookkeeping).
  void Pause();
  /// Counts again, adding to the count.
  void Resume();
  /// Allocations counted so far.
  int64_t count() const;
};

}  // namespace hpomdp::benchmarking
