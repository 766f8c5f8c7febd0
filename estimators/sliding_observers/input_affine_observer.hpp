#pragma once
// The differentiator as the state observer of an input-affine plant x' = f(x) + g(x) u, y = h(x) of
// relative degree n equal to its number of states (2.189)-(2.193): in the coordinates zeta = Phi(x)
// (2.191) the plant is in companion form, y^(n) = a(zeta) + b(zeta) u (2.192), so Levant's differentiator
// of order n on the measured y = zeta_1 (2.193) estimates zeta_i = y^(i-1) by z_(i-1) (2.185)-(2.188),
// given L >= sup |y^(n+1)| (2.184) along the plant's runs. The state estimate is x^ = Phi^-1(z_0..z_(n-1)),
// found by Newton's method on Phi(x) = z with the Jacobian (2.197) (nonsingular where Phi is a
// diffeomorphism), started from the previous estimate. The thesis stops at "all transformed states can
// be estimated"; the inverse is the step that gives the plant's own states back.
//
// `D` is a dynamics object of plants/relative_degree.hpp's kind, its parameters the nominal ones (the
// observer needs the model for Phi^-1, the differentiator does not). Step: no allocation, no exceptions.
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include <Eigen/Core>
#include <Eigen/LU>

#include "estimators/sliding_observers/levant_differentiator.hpp"
#include "plants/lie_coordinates.hpp"

namespace smcv::estimators {

constexpr int kMaxInverseIterations = 20;

// Newton's method on Phi(x) = zeta from `x`: at most kMaxInverseIterations steps, stopping when the
// step is below 1e-12 (1 + |x|) in every component. Returns whether it stopped so (false: singular
// Jacobian, a non-finite iterate or no convergence; `x` is then the last finite iterate).
template <int n, class D, class Q>
bool invert_lie_coordinates(const D& dynamics, const Q& p, const std::array<double, n>& zeta, std::array<double, n>& x) {
  using Vec = Eigen::Matrix<double, n, 1>;
  using Mat = Eigen::Matrix<double, n, n>;
  for (int it = 0; it < kMaxInverseIterations; ++it) {
    const auto phi = plants::lie_coordinates<n>(dynamics, x, p);
    const auto J = plants::lie_jacobian<n>(dynamics, x, p);
    Vec r;
    Mat M;
    for (int i = 0; i < n; ++i) {
      r(i) = phi[static_cast<std::size_t>(i)] - zeta[static_cast<std::size_t>(i)];
      for (int j = 0; j < n; ++j) M(i, j) = J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
    const Eigen::PartialPivLU<Mat> lu(M);
    if (!(std::abs(lu.determinant()) > 0)) return false;
    const Vec step = lu.solve(r);
    bool small = true;
    std::array<double, n> next = x;
    for (int i = 0; i < n; ++i) {
      auto& xi = next[static_cast<std::size_t>(i)];
      xi -= step(i);
      if (!std::isfinite(xi)) return false;
      small = small && std::abs(step(i)) <= 1e-12 * (1 + std::abs(xi));
    }
    x = next;
    if (small) return true;
  }
  return false;
}

template <int n, class D, class Q>
class InputAffineObserver {
 public:
  static_assert(n >= 1 && n <= kMaxDifferentiatorOrder, "the differentiator has orders 1..5");
  // `L` bounds |y^(n+1)| (2.184) along the runs (plants::output_rate, certified over a box by the caller);
  // throws core::InvalidParameter for an L the differentiator refuses.
  InputAffineObserver(D dynamics, Q nominal, double L)
      : dynamics_(std::move(dynamics)), p_(std::move(nominal)),
        d_({n, L, levant_2003_lambdas(), DifferentiatorForm::recursive, numerics::Discretization::explicit_euler, true}) {}

  // z starts at (y0, 0, ...); x^ at x0, the first Newton start.
  void reset(double y0, const std::array<double, n>& x0) {
    d_.reset(y0);
    x_ = x0;
    converged_ = true;
  }
  // One sample y, tau after the previous one; x^ (as z, the estimate at the next sample's time).
  const std::array<double, n>& step(double y, double tau) {
    const auto& z = d_.step(y, tau);
    for (int i = 0; i < n; ++i) zeta_[static_cast<std::size_t>(i)] = z[static_cast<std::size_t>(i)];
    converged_ = invert_lie_coordinates<n>(dynamics_, p_, zeta_, x_);
    return x_;
  }
  const std::array<double, n>& x_hat() const { return x_; }
  const std::array<double, n>& zeta_hat() const { return zeta_; }   // z_0..z_(n-1): Phi(x) estimated
  const LevantDifferentiator& differentiator() const { return d_; }
  bool converged() const { return converged_; }   // the last inverse met its tolerance

 private:
  D dynamics_;
  Q p_;
  LevantDifferentiator d_;
  std::array<double, n> x_{}, zeta_{};
  bool converged_ = true;
};

}  // namespace smcv::estimators
