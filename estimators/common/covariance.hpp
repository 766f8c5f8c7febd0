#pragma once
// Covariance checks and the positive-semidefinite repair (3.65)-(3.67) of the combined filter.
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"
#include "core/types.hpp"

namespace smcv::estimators {

// S = L D L^T of a symmetric 2x2 matrix in closed form (the square-root-free Cholesky factor,
// what Eigen's LDLT computes, at a fraction of its cost for this size); `ok` is false unless S is
// positive definite (both pivots > 0) and finite.
struct Ldlt2 {
  double l = 0, inv_d1 = 0, inv_d2 = 0;
  bool ok = false;
  explicit Ldlt2(const core::Mat2& S) {
    const double d1 = S(0, 0);
    if (!(d1 > 0) || !std::isfinite(d1)) return;
    l = S(1, 0) / d1;
    const double d2 = S(1, 1) - l * S(1, 0);
    if (!(d2 > 0) || !std::isfinite(d2)) return;
    inv_d1 = 1 / d1;
    inv_d2 = 1 / d2;
    ok = true;
  }
  // S^-1 B, column by column: L y = b, z = D^-1 y, L^T x = z.
  core::Mat2 solve(const core::Mat2& B) const {
    core::Mat2 X;
    for (int c = 0; c < 2; ++c) {
      const double z1 = B(0, c) * inv_d1, z2 = (B(1, c) - l * B(0, c)) * inv_d2;
      X(1, c) = z2;
      X(0, c) = z1 - l * z2;
    }
    return X;
  }
};

// R symmetric positive definite (3.30); `field` names it in the message.
std::vector<core::Hypothesis> check_positive_definite(const core::Mat2& R, const char* field, const char* eq);
// Q symmetric positive semidefinite ((3.110)-(3.111)).
std::vector<core::Hypothesis> check_positive_semidefinite(const core::Mat2& Q, const char* field, const char* eq);

// (3.65)-(3.67) for n = 2 in closed form: L^T P* L = D*, eigenvalues d*_ii <= 0 replaced by
// eta r~_ii with R~ = L^T R L, P† = L D L^T. No allocation.
core::Mat2 psd_repair(const core::Mat2& p_star, const core::Mat2& R, double eta);

// The same for any n (Eigen's symmetric eigen-solver); the closed form is tested against it.
Eigen::MatrixXd psd_repair_general(const Eigen::MatrixXd& p_star, const Eigen::MatrixXd& R, double eta);

}  // namespace smcv::estimators
