#pragma once
// Counts every call of the global operator new in the whole test program, library code included
// (Ceres' habit: Eigen's own EIGEN_RUNTIME_NO_MALLOC sees only Eigen code compiled with that macro,
// so a std::vector or fmt::format added to a step inside a library would pass it). Include this
// header in exactly one translation unit of a test executable: it replaces the global allocation
// functions. Eigen's fixed-size types never allocate; its dynamic ones call malloc, which the tests
// still guard with EIGEN_RUNTIME_NO_MALLOC where the code is visible to them.
#include <atomic>
#include <cstdlib>
#include <new>

namespace smcv_test {

inline std::atomic<long> g_allocations{0};

// Allocations since construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(g_allocations.load()) {}
  long count() const { return g_allocations.load() - start_; }

 private:
  long start_;
};

inline void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace smcv_test

void* operator new(std::size_t n) { return smcv_test::counted_alloc(n); }
void* operator new[](std::size_t n) { return smcv_test::counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return smcv_test::counted_alloc(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return smcv_test::counted_alloc(n); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
