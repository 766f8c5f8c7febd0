#pragma once
// core/math.hpp's operations on xsimd batches of doubles, one lane per simulated run: the laws and
// models written on a generic scalar run on them unchanged. Included only by the batched kernels'
// translation units (compiled per instruction set with -ffp-contract=off, so sums and products round
// as the double versions do; pow, sin and cos are xsimd's, within a few ulps of libm's).
#include <utility>

#include <xsimd/xsimd.hpp>

#include "core/math.hpp"

namespace smcv::core {

template <class Arch>
struct ScalarOps<xsimd::batch<double, Arch>> {
  using B = xsimd::batch<double, Arch>;
  using Mask = xsimd::batch_bool<double, Arch>;
  static B sgn(const B& a) { return xsimd::select(a > B(0.0), B(1.0), xsimd::select(a < B(0.0), B(-1.0), B(0.0))); }
  static B sat(const B& a) { return xsimd::select(a >= B(1.0), B(1.0), xsimd::select(a <= B(-1.0), B(-1.0), a)); }   // (5.55)
  static B abs(const B& a) { return xsimd::abs(a); }
  static B square(const B& a) { return a * a; }
  static B pow(const B& a, const B& p) { return xsimd::pow(a, p); }
  // xsimd::pow's own value for a > 0, exp(p log a), without its selects for a = 0, a < 0 and odd or integral p.
  static B pow_positive(const B& a, const B& p) { return xsimd::exp(p * xsimd::log(a)); }
  static B max(const B& a, const B& b) { return xsimd::max(a, b); }
  static B min(const B& a, const B& b) { return xsimd::min(a, b); }
  static B copysign(const B& a, const B& s) { return xsimd::copysign(a, s); }
  static B sqrt(const B& a) { return xsimd::sqrt(a); }
  static std::pair<B, B> sincos(const B& a) { return xsimd::sincos(a); }
  static B select(const Mask& m, const B& a, const B& b) { return xsimd::select(m, a, b); }
};

template <class Arch>
struct MaskOps<xsimd::batch_bool<double, Arch>> {
  static bool any(const xsimd::batch_bool<double, Arch>& m) { return xsimd::any(m); }
};

}  // namespace smcv::core
