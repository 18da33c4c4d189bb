#pragma once
// Counts heap allocations (malloc, calloc, realloc: Eigen, qpOASES and ProxSuite all end up
// there) while `g_counting` is set, by interposing glibc's allocator for the whole program.
// Include it in one test program's single source. Under AddressSanitizer, which owns the
// allocator, counting is unavailable: kAllocationCounting is false and the tests that need it
// skip, saying so.

#include <atomic>
#include <cstddef>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAllocationCounting = false;
#else
constexpr bool kAllocationCounting = true;
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, size);
}
#endif

#define NSPG_REQUIRE_ALLOCATION_COUNTING()                                                  \
  do {                                                                                      \
    if (!kAllocationCounting)                                                               \
      GTEST_SKIP() << "allocation counting is unavailable under AddressSanitizer (it owns " \
                      "malloc); the Release test run checks this";                          \
  } while (0)
