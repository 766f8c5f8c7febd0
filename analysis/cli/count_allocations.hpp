#pragma once
// Counts the global operator new calls of an executable, for `smcverify bench`'s allocations per step:
// include this header in exactly one translation unit of the executable (smcverify's main.cpp; a user's
// own smcverify-like main). It replaces the global allocation functions with counting ones. Eigen's
// dynamic matrices call malloc and are not counted. Under AddressSanitizer the replacement is left out
// (ASan keeps its own operator new) and bench says "allocations not counted".
#if !defined(__SANITIZE_ADDRESS__)
#include <atomic>
#include <cstdlib>
#include <new>

namespace smcv::cli {
inline std::atomic<long long> g_allocations{0};
inline void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace smcv::cli

extern "C" long long smcv_allocation_count() { return smcv::cli::g_allocations.load(std::memory_order_relaxed); }

void* operator new(std::size_t n) { return smcv::cli::counted_alloc(n); }
void* operator new[](std::size_t n) { return smcv::cli::counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return smcv::cli::counted_alloc(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return smcv::cli::counted_alloc(n); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif
