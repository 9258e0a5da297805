#pragma once

// Counts heap allocations by replacing malloc and friends for the whole test
// executable (Eigen allocates with malloc, operator new calls malloc).
// Include in exactly one .cpp file of an executable.

#include <cstddef>
#include <cstdlib>

// AddressSanitizer brings its own malloc: there the counter is off, and the
// tests that need it skip (the regular build runs them)
#if defined(__SANITIZE_ADDRESS__)
#define PPFC_ALLOCATION_COUNTING 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PPFC_ALLOCATION_COUNTING 0
#endif
#endif
#ifndef PPFC_ALLOCATION_COUNTING
#define PPFC_ALLOCATION_COUNTING 1
#endif

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace ppfc::test {

inline constexpr bool kAllocationCounting = PPFC_ALLOCATION_COUNTING;
inline thread_local bool counting_allocations = false;
inline thread_local long allocation_count = 0;

// counts the allocations made while it is alive
class AllocationCounter {
 public:
  AllocationCounter() {
    allocation_count = 0;
    counting_allocations = true;
  }
  ~AllocationCounter() { counting_allocations = false; }
  long count() const { return allocation_count; }
};

inline void note_allocation() {
  if (counting_allocations) ++allocation_count;
}

}  // namespace ppfc::test

#if PPFC_ALLOCATION_COUNTING
extern "C" {
void* malloc(std::size_t size) noexcept {
  ppfc::test::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  ppfc::test::note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  ppfc::test::note_allocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  ppfc::test::note_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  ppfc::test::note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  ppfc::test::note_allocation();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif  // PPFC_ALLOCATION_COUNTING
