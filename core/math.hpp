#pragma once
// Scalar helpers used by the sliding mode laws.
#include <cmath>
#include <numbers>

namespace smcv::core {

// sgn with sgn(0) = 0, as in the thesis' relay laws.
constexpr double sgn(double a) { return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0); }

// Saturation (5.55): sgn(a) for |a| >= 1, a otherwise.
constexpr double sat(double a) { return a >= 1.0 ? 1.0 : (a <= -1.0 ? -1.0 : a); }

constexpr double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Signed power |a|^p sgn(a), the terminal term of (5.39).
inline double signed_pow(double a, double p) { return sgn(a) * std::pow(std::abs(a), p); }

}  // namespace smcv::core
