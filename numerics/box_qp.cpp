#include "numerics/box_qp.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "core/errors.hpp"

namespace smcv::numerics {

BoxQp::BoxQp(int n) {
  if (n < 1) throw core::InvalidParameter("n", n, "the box QP has at least one variable", "(4.40)");
  state_.resize(n);
  free_.resize(n);
  H_.resize(n, n);
  rhs_.resize(n);
  g_.resize(n);
}

BoxQpStatus BoxQp::solve(const Eigen::MatrixXd& G, const Eigen::VectorXd& d, const Eigen::VectorXd& lo,
                         const Eigen::VectorXd& hi, Eigen::VectorXd& x) {
  const int n = size();
  BoxQpStatus st;
  const auto Gs = G.selfadjointView<Eigen::Lower>();
  for (int i = 0; i < n; ++i) x(i) = std::clamp(x(i), lo(i), hi(i));
  // The first working set: the bounds the start touches with the gradient pointing out of the box.
  g_.noalias() = Gs * x;
  g_ += d;
  for (int i = 0; i < n; ++i) {
    const bool fixed = lo(i) == hi(i);
    state_(i) = fixed || (x(i) <= lo(i) && g_(i) >= 0) ? kLower : (x(i) >= hi(i) && g_(i) <= 0) ? kUpper : kFree;
  }
  // A multiplier counts as negative below -tolerance: rounding in g = G x + d is of order eps (|d| + |G| |x|).
  double g_scale = 0;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) g_scale = std::max(g_scale, std::abs(G(i, j)));
  const double tolerance = 1e-12 * (d.cwiseAbs().maxCoeff() + g_scale * std::max(1.0, x.cwiseAbs().maxCoeff()));
  while (st.iterations < max_iterations()) {
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (state_(i) == kFree) free_(k++) = i;
    if (k > 0) {
      // The minimizer over the free variables with the others at their bounds: G_FF x_F = -(d + G x_W)_F.
      for (int i = 0; i < n; ++i) rhs_(i) = state_(i) == kFree ? 0.0 : x(i);
      g_.noalias() = Gs * rhs_;
      g_ += d;
      for (int a = 0; a < k; ++a)
        for (int b = 0; b <= a; ++b) H_(a, b) = G(free_(a), free_(b));   // free_ ascending: the lower triangle
      Eigen::Ref<Eigen::MatrixXd> Hk = H_.topLeftCorner(k, k);
      const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Hk);
      ++st.iterations;
      if (llt.info() != Eigen::Success) return st;
      auto y = rhs_.head(k);
      for (int a = 0; a < k; ++a) y(a) = -g_(free_(a));
      llt.solveInPlace(y);
      // The step toward it, as far as the box allows; the first bound met joins W.
      double alpha = 1;
      int block = -1;
      signed char side = kFree;
      for (int a = 0; a < k; ++a) {
        const int i = free_(a);
        const double p = y(a) - x(i);
        if (p < 0 && x(i) + p < lo(i)) {
          const double t = (lo(i) - x(i)) / p;
          if (t < alpha) alpha = t, block = i, side = kLower;
        } else if (p > 0 && x(i) + p > hi(i)) {
          const double t = (hi(i) - x(i)) / p;
          if (t < alpha) alpha = t, block = i, side = kUpper;
        }
      }
      for (int a = 0; a < k; ++a) {
        const int i = free_(a);
        x(i) = block < 0 ? y(a) : std::clamp(x(i) + alpha * (y(a) - x(i)), lo(i), hi(i));
      }
      if (!x.allFinite()) return st;
      if (block >= 0) {
        x(block) = side == kLower ? lo(block) : hi(block);
        state_(block) = side;
        continue;
      }
    }
    // At the minimizer over W: release the bound with the most negative multiplier, or stop.
    g_.noalias() = Gs * x;
    g_ += d;
    int release = -1;
    double most_negative = -tolerance;
    for (int i = 0; i < n; ++i) {
      if (state_(i) == kFree || lo(i) == hi(i)) continue;
      const double lambda = state_(i) == kLower ? g_(i) : -g_(i);
      if (lambda < most_negative) most_negative = lambda, release = i;
    }
    if (release < 0) {
      st.ok = true;
      st.active = n - k;
      return st;
    }
    state_(release) = kFree;
  }
  return st;
}

}  // namespace smcv::numerics
