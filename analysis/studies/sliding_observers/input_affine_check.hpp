#pragma once
// The differentiator as the observer of an input-affine plant whose output is not a state
// (2.189)-(2.193), checked by a seeded campaign on the family below, n = 2 on even runs and 3 on odd:
//   x_i' = x_(i+1) (i < n),  x_n' = -sum_i k_i x_i - gamma sin x_1 + (1 + delta cos x_1) u,
//   y = h(x) = x_1 + beta sin x_1,  u = a sin(w t),
// k_i the coefficients of prod (s + p_i), p_i in [1, 2], gamma in [0, 0.3], delta in [0, 0.5], beta in
// [0.2, 0.6] (h monotone), a in [0.2, 1], w in [0.5, 2]. Its relative degree is n (L_g L_f^i h = 0 for
// i < n - 1; b = L_g L_f^(n-1) h = h'(x_1) (1 + delta cos x_1) >= (1 - beta)(1 - delta)), so Phi (2.191) is a diffeomorphism onto companion
// form (2.192). Per run, before any simulation:
//   the relative degree: sup |L_g L_f^i h| (i < n - 1) and inf b certified over the box |x_i| <= 2
//     (interval branch-and-bound, proofs_check/plant/supremum_bracket.hpp): a run whose b is not certified
//     positive or whose L_g L_f^i h are not certified zero verifies nothing;
//   L (2.184) = the certified sup |y^(n+1)| over the box, |u| <= a, |u'| <= a w (plants::output_rate);
//     the bracket's attained value (a local maximum by Ipopt) is its second formulation, L / attained
//     reported.
// The claim: over each run's second half, sup |x^ - x| has the order 2 in the sampling step tau (the
// order of z_(n-1), the least accurate of the estimates Phi^-1 takes), and every z_i the order n + 1 - i
// of Levant (2003) in the new coordinates, fitted over 4 steps within 0.25 min(1, order). A run that
// leaves the box verifies nothing (not counted); Newton's inverse failing is a violation.
#include <array>

#include "analysis/common/method_check.hpp"
#include "core/dual.hpp"

namespace smcv::analysis {

// The family above as a dynamics object (plants/relative_degree.hpp's kind); p = (k_1..k_n, gamma,
// delta, beta).
template <int n>
struct OutputChain {
  static constexpr int kParameters = n + 3;
  template <class X, class Q>
  X f(const X& x, const Q& p) const {
    using namespace smcv::plant_math;
    X dx = x;
    for (int i = 0; i + 1 < n; ++i) dx[i] = x[i + 1];
    auto last = -(p[n] * sin(x[0]));
    for (int i = 0; i < n; ++i) last = last - p[i] * x[i];
    dx[n - 1] = last;
    return dx;
  }
  template <class X, class Q>
  X g(const X& x, const Q& p) const {
    using namespace smcv::plant_math;
    X gx = x;
    for (auto& gi : gx) gi = 0.0;
    gx[n - 1] = 1.0 + p[n + 1] * cos(x[0]);
    return gx;
  }
  template <class X, class Q>
  auto h(const X& x, const Q& p) const {
    using namespace smcv::plant_math;
    return x[0] + p[n + 2] * sin(x[0]);
  }
};

// The broken variants: the differentiator's L a thousandth of the certified bound (the premise (2.184)
// false where the run's |y^(n+1)| exceeds it), or x^ = z_0..z_(n-1) as if the output were x_1 (the companion reading (2.183) without Phi^-1).
enum class InputAffineVariant { faithful, small_L, without_inverse };

MethodCheck check_input_affine_observer(unsigned long long seed, int runs, InputAffineVariant variant);

}  // namespace smcv::analysis
