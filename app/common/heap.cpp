#include "common/heap.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ppfc::app {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int kLargestHeapBlock = 32 << 20;  // glibc's maximum mmap threshold on 64 bits
  constexpr int kNeverTrim = 1 << 30;
  return mallopt(M_MMAP_THRESHOLD, kLargestHeapBlock) == 1 &&
         mallopt(M_TRIM_THRESHOLD, kNeverTrim) == 1;
#else
  return false;
#endif
}

}  // namespace ppfc::app
