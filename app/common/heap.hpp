#pragma once

namespace ppfc::app {

// Keeps the memory the process frees for its own later allocations instead
// of handing it back to the kernel (glibc's mallopt: no trimming of the heap
// top, blocks up to 32 MB from the heap rather than from their own mmap).
// Building a plant frees and reallocates buffers of megabytes (the skin's
// STL and tiles, MuJoCo's compiler); with glibc's defaults each came back as
// fresh pages, faulted in one by one, and on the development VM that was a
// third of the 65 ms a plant took to build (docs/performance.md). Call once,
// first thing in main. False where the C library has no such settings.
bool keep_freed_memory();

}  // namespace ppfc::app
