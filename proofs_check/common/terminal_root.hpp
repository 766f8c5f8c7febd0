#pragma once
// The bound equation alpha e + beta e^gamma = c, e >= 0, of (5.101), (5.119), (5.124), (5.126):
// solved with Ipopt and certified by Boost.Interval. The left side is strictly increasing on
// e >= 0, so [lo, hi] with F([lo]) < c < F([hi]) (interval evaluations) encloses the unique root.
#include "core/records.hpp"
#include "proofs_check/common/certified.hpp"

namespace smcv::proofs_check {

// Interval enclosure of alpha e + beta e^gamma.
inline Interval terminal_lhs(const Interval& alpha, double beta, double gamma, const Interval& e) {
  return alpha * e + Interval(beta) * pow_nonneg(e, gamma);
}

// Throws std::runtime_error (with Ipopt's status) when Ipopt does not converge or the root
// cannot be certified.
// `alpha` is an enclosure of the exact alpha of (5.41); Ipopt works with its midpoint.
core::Certified solve_terminal_equation(const Interval& alpha, double beta, double gamma,
                                        const Interval& c, bool certify = true);

}  // namespace smcv::proofs_check
