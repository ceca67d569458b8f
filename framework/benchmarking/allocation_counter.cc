#include "hpomdp/framework/benchmarking/allocation_counter.h"

// Eigen allocates with std::malloc, not operator new, so counting operator new
// alone would miss it. On glibc (without AddressSanitizer, which owns malloc
// itself) this file therefore replaces malloc, calloc, realloc, aligned_alloc,
// posix_memalign and memalign, forwarding to glibc's __libc_* entry points;
// libstdc++'s operator new calls malloc, so it is counted too. (glibc declares
// these noexcept in C++, so they are here too.) Elsewhere only operator new is
// replaced. The replacements live in this object file together with the
// counter, so whoever uses the counter links them exactly once.

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define HPOMDP_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HPOMDP_COUNT_MALLOC 0
#endif
#endif
#if !defined(HPOMDP_COUNT_MALLOC)
#if defined(__GLIBC__)
#define HPOMDP_COUNT_MALLOC 1
#else
#define HPOMDP_COUNT_MALLOC 0
#endif
#endif

namespace hpomdp::benchmarking {
namespace {

std::atomic<bool> g_counting{false};
std::atomic<int64_t> g_allocations{0};

inline void CountAllocation() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace

bool CountsMalloc() { return HPOMDP_COUNT_MALLOC != 0; }

AllocationCounter::AllocationCounter() {
  g_allocations.store(0);
  g_counting.store(true);
}

AllocationCounter::~AllocationCounter() { g_counting.store(false); }

void AllocationCounter::Pause() { g_counting.store(false, std::memory_order_relaxed); }

void AllocationCounter::Resume() { g_counting.store(true, std::memory_order_relaxed); }

int64_t AllocationCounter::count() const { return g_allocations.load(); }

#if !HPOMDP_COUNT_MALLOC
namespace {
void* CountedNew(std::size_t size, std::size_t alignment) {
  CountAllocation();
  if (size == 0) size = 1;
  void* p = alignment <= alignof(std::max_align_t)
                ? std::malloc(size)
                : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace
#endif

}  // namespace hpomdp::benchmarking

#if HPOMDP_COUNT_MALLOC

using hpomdp::benchmarking::CountAllocation;

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t size) noexcept {
  CountAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  CountAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  CountAllocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  CountAllocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  CountAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  CountAllocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }
}  // extern "C"

#else  // count operator new only

using hpomdp::benchmarking::CountedNew;

void* operator new(std::size_t size) { return CountedNew(size, alignof(std::max_align_t)); }
void* operator new[](std::size_t size) { return CountedNew(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  return CountedNew(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return CountedNew(size, static_cast<std::size_t>(alignment));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#endif
