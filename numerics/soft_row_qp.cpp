#include "numerics/soft_row_qp.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace smcv::numerics {

SoftRowQp::SoftRowQp(int n, int rows) : box_(n) {
  if (rows < 1) throw core::InvalidParameter("rows", rows, "the soft-constrained QP has at least one row", "(B.6)");
  H_.resize(n, n);
  AV_.resize(rows, n);
  q_.resize(n);
  xhat_.resize(n);
  p_.resize(n);
  r_.resize(rows);
  Ap_.resize(rows);
  violated_.resize(rows);
  previous_.resize(rows);
}

int SoftRowQp::violated_rows(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  r_.noalias() = A * x;
  r_ -= b;
  int k = 0;
  for (int i = 0; i < r_.size(); ++i)
    if (r_(i) > 0) violated_(k++) = i;
  return k;
}

SoftRowQpStatus SoftRowQp::solve(const Eigen::MatrixXd& G, const Eigen::VectorXd& d, const Eigen::MatrixXd& A,
                                 const Eigen::VectorXd& b, double w, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                 Eigen::VectorXd& x) {
  SoftRowQpStatus st;
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i) x(i) = std::clamp(x(i), lo(i), hi(i));
  int k = violated_rows(A, b, x);
  while (st.newton_steps < max_newton_steps()) {
    // The model of the rows violated at x: H = G + w A_V^T A_V, q = d - w A_V^T b_V (lower triangles).
    for (int j = 0; j < k; ++j) AV_.row(j) = A.row(violated_(j));
    H_.triangularView<Eigen::Lower>() = G;
    q_ = d;
    if (k > 0) {
      H_.selfadjointView<Eigen::Lower>().rankUpdate(AV_.topRows(k).transpose(), w);
      for (int j = 0; j < k; ++j) q_ -= (w * b(violated_(j))) * A.row(violated_(j)).transpose();
    }
    xhat_ = x;
    const BoxQpStatus inner = box_.solve(H_, q_, lo, hi, xhat_);
    ++st.newton_steps;
    st.factorizations += inner.iterations;
    if (!inner.ok) return st;
    // The same rows violated at x^: optimal.
    for (int j = 0; j < k; ++j) previous_(j) = violated_(j);
    const int k_prev = k;
    k = violated_rows(A, b, xhat_);
    bool same = k == k_prev;
    for (int j = 0; same && j < k; ++j) same = violated_(j) == previous_(j);
    if (same) {
      x = xhat_;
      st.ok = x.allFinite();
      st.violated = k;
      return st;
    }
    // Else the minimizer of f on [x, x^]: phi'(t) = p^T (G x + d) + t p^T G p + w sum_i (A p)_i max(0, r_i + t (A p)_i),
    // nondecreasing and piecewise linear; phi'(0) < 0. Safeguarded Newton on its root in [0, 1].
    p_ = xhat_ - x;
    r_.noalias() = A * x;
    r_ -= b;
    Ap_.noalias() = A * p_;
    q_.noalias() = G.selfadjointView<Eigen::Lower>() * x;
    q_ += d;
    const double quadratic_slope = p_.dot(q_);   // p^T (G x + d)
    xhat_.noalias() = G.selfadjointView<Eigen::Lower>() * p_;
    const double curvature = p_.dot(xhat_);
    auto dphi = [&](double t, double* second) {
      double v = quadratic_slope + t * curvature, s = curvature;
      for (int i = 0; i < r_.size(); ++i) {
        const double ri = r_(i) + t * Ap_(i);
        if (ri > 0) v += w * Ap_(i) * ri, s += w * Ap_(i) * Ap_(i);
      }
      if (second) *second = s;
      return v;
    };
    if (dphi(0.0, nullptr) >= 0) {   // x^ - x is no descent direction: x minimizes f_V, whose gradient at x is f's
      st.ok = x.allFinite();
      st.violated = violated_rows(A, b, x);
      return st;
    }
    double t = 1;
    if (dphi(1.0, nullptr) > 0) {
      double t_lo = 0, t_hi = 1;
      t = 0;
      for (int it = 0; it < 100 && t_hi - t_lo > 1e-15; ++it) {
        double s = 0;
        const double v = dphi(t, &s);
        if (v == 0) break;
        (v < 0 ? t_lo : t_hi) = t;
        const double newton = s > 0 ? t - v / s : -1;
        t = newton > t_lo && newton < t_hi ? newton : 0.5 * (t_lo + t_hi);
      }
    }
    for (int i = 0; i < n; ++i) x(i) = std::clamp(x(i) + t * p_(i), lo(i), hi(i));
    if (!x.allFinite()) return st;
    k = violated_rows(A, b, x);
  }
  return st;
}

}  // namespace smcv::numerics
