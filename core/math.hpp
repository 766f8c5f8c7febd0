#pragma once
// The scalar operations the laws and models are written with, for every scalar type they run on.
//
// A law or a model is written once, as a template on its scalar T, with the functions below: double
// (here), xsimd batches of doubles, one lane per simulated run (core/simd_math.hpp), and the certified
// interval type (numerics/interval_jet.hpp). For double they are the plain functions; another
// type provides ScalarOps<T> (its operations) and MaskOps<M> (any() over its comparison results), and
// the templates below forward to them. Comparisons (a < b) give bool for double and a lane mask for
// batches; select(mask, a, b) picks per lane, so a branch of a law is written as a select.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace smcv::core {

template <class T>
struct ScalarOps;   // specialized by each non-double scalar type
template <class M>
struct MaskOps;     // specialized by each non-bool mask type

// A scalar type other than double that a law can run on.
template <class T>
concept Lanes = requires { typename ScalarOps<T>::Mask; };

// A scalar whose values are sets (the certified intervals): a formula that the other types evaluate in
// a fast form which, on sets, loses tightness to the dependency problem (x appearing twice) is
// evaluated in its direct form instead.
template <class T>
concept SetValued = Lanes<T> && ScalarOps<T>::kSetValued;

// sgn with sgn(0) = 0, as in the thesis' relay laws.
constexpr double sgn(double a) { return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0); }

// Saturation (5.55): sgn(a) for |a| >= 1, a otherwise.
constexpr double sat(double a) { return a >= 1.0 ? 1.0 : (a <= -1.0 ? -1.0 : a); }

inline double abs(double a) { return std::abs(a); }
inline double square(double a) { return a * a; }
inline double pow(double a, double p) { return std::pow(a, p); }
// a^p where the caller guarantees a > 0 (a floor taken before it): a type may skip pow's cases for a <= 0.
inline double pow_positive(double a, double p) { return std::pow(a, p); }
inline double max(double a, double b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }
inline double copysign(double a, double s) { return std::copysign(a, s); }
inline double sqrt(double a) { return std::sqrt(a); }
inline std::pair<double, double> sincos(double a) { return {std::sin(a), std::cos(a)}; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool any(bool m) { return m; }

template <Lanes T>
T sgn(const T& a) { return ScalarOps<T>::sgn(a); }
template <Lanes T>
T sat(const T& a) { return ScalarOps<T>::sat(a); }
template <Lanes T>
T abs(const T& a) { return ScalarOps<T>::abs(a); }
template <Lanes T>
T square(const T& a) { return ScalarOps<T>::square(a); }
template <Lanes T>
T pow(const T& a, const T& p) { return ScalarOps<T>::pow(a, p); }
template <Lanes T>
T pow_positive(const T& a, const T& p) {
  if constexpr (requires { ScalarOps<T>::pow_positive(a, p); }) return ScalarOps<T>::pow_positive(a, p);
  else return ScalarOps<T>::pow(a, p);
}
template <Lanes T>
T max(const T& a, const T& b) { return ScalarOps<T>::max(a, b); }
template <Lanes T>
T min(const T& a, const T& b) { return ScalarOps<T>::min(a, b); }
template <Lanes T>
T copysign(const T& a, const T& s) { return ScalarOps<T>::copysign(a, s); }
template <Lanes T>
T sqrt(const T& a) { return ScalarOps<T>::sqrt(a); }
template <Lanes T>
std::pair<T, T> sincos(const T& a) { return ScalarOps<T>::sincos(a); }   // {sin a, cos a}
template <Lanes T>
T select(const typename ScalarOps<T>::Mask& m, const T& a, const T& b) { return ScalarOps<T>::select(m, a, b); }
template <class M>
  requires requires(const M& m) { MaskOps<M>::any(m); }
bool any(const M& m) { return MaskOps<M>::any(m); }

constexpr double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Signed power |a|^p sgn(a), the terminal term of (5.39).
template <class T>
T signed_pow(const T& a, double p) { return sgn(a) * pow(abs(a), T(p)); }
template <SetValued T>
T signed_pow(const T& a, double p) { return ScalarOps<T>::signed_pow(a, p); }   // monotone, one evaluation

// a on the branch where a > 0, for a formula that a select takes only there: max(a, 0), which is a
// itself at every point of the branch. A set keeps only its positive part, and its gradient is a's:
// on the branch the function is a.
template <class T>
T where_positive(const T& a) { return max(a, T(0.0)); }
template <SetValued T>
T where_positive(const T& a) { return ScalarOps<T>::where_positive(a); }

}  // namespace smcv::core
