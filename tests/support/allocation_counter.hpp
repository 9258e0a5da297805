#pragma once

// Counts heap allocations by replacing malloc and friends for the whole test
// executable (Eigen allocates with malloc, operator new calls malloc).
// Include in exactly one .cpp file of an executable.

#include <cstddef>
#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace ppfc::test {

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
