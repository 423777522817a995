#pragma once

// LargestAllocation: records the largest single operator new request in a scope, so
// a regression test can prove a reader does not allocate for data that is not there.
// This header REPLACES the global operator new/delete: include it in exactly one
// .cc of a test executable (the replacements cannot be inline).

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace psoloc::testing {

inline std::atomic<size_t>& largest_allocation_bytes() {
  static std::atomic<size_t> bytes{0};
  return bytes;
}

class LargestAllocation {
 public:
  LargestAllocation() { largest_allocation_bytes() = 0; }
  size_t bytes() const { return largest_allocation_bytes().load(); }
};

inline void* counted_allocate(size_t size) {
  size_t seen = largest_allocation_bytes().load(std::memory_order_relaxed);
  while (size > seen && !largest_allocation_bytes().compare_exchange_weak(seen, size)) {
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace psoloc::testing

void* operator new(size_t size) { return psoloc::testing::counted_allocate(size); }
void* operator new[](size_t size) { return psoloc::testing::counted_allocate(size); }
// The nothrow forms must be replaced too: std::stable_sort's temporary buffer uses them
// and frees with the plain delete below (ASan reports a new/free mismatch otherwise).
void* operator new(size_t size, const std::nothrow_t& /*tag*/) noexcept {
  try {
    return psoloc::testing::counted_allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t /*size*/) noexcept { std::free(p); }
void operator delete[](void* p, size_t /*size*/) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }
