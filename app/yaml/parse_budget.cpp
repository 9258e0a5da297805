#include "yaml/parse_budget.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

// This file replaces the program's global operator new and delete (the
// standard allows one replacement per program): allocation as usual, plus a
// per-thread budget that is only armed inside a ParseBudget. It is linked
// whenever the scenario loader is, since scenario_loader.cpp uses ParseBudget.

namespace ppfc::app::detail {
namespace {
thread_local bool armed = false;
thread_local std::size_t left = 0;
}  // namespace

ParseBudget::ParseBudget(std::size_t bytes) {
  armed = true;
  left = bytes;
}
ParseBudget::~ParseBudget() { armed = false; }

}  // namespace ppfc::app::detail

namespace {

// counts size against an armed budget; throws std::bad_alloc past it
void charge(std::size_t size) {
  using namespace ppfc::app::detail;
  if (!armed) return;
  if (size > left) {
    armed = false;  // the handlers that unwind may allocate
    throw std::bad_alloc();
  }
  left -= size;
}

void* allocate(std::size_t size) {
  charge(size);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  charge(size);
  const std::size_t a = std::max(static_cast<std::size_t>(alignment), sizeof(void*));
  void* p = nullptr;
  if (posix_memalign(&p, a, size ? size : 1) != 0) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
