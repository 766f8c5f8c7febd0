#include "estimators/common/covariance.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

namespace smcv::estimators {

std::vector<core::Hypothesis> check_positive_definite(const core::Mat2& R, const char* field, const char* eq) {
  const bool finite = R.allFinite();
  const bool symmetric = finite && R(0, 1) == R(1, 0);
  const bool pd = symmetric && R(0, 0) > 0 && R.determinant() > 0;
  return {{fmt::format("{} positive definite", field), eq, pd,
           fmt::format("{} = [[{}, {}], [{}, {}]] must be symmetric positive definite", field, R(0, 0), R(0, 1),
                       R(1, 0), R(1, 1))}};
}

std::vector<core::Hypothesis> check_positive_semidefinite(const core::Mat2& Q, const char* field, const char* eq) {
  const bool finite = Q.allFinite();
  const bool symmetric = finite && Q(0, 1) == Q(1, 0);
  const bool psd = symmetric && Q(0, 0) >= 0 && Q(1, 1) >= 0 && Q(0, 0) * Q(1, 1) - Q(0, 1) * Q(0, 1) >= 0;
  return {{fmt::format("{} positive semidefinite", field), eq, psd,
           fmt::format("{} = [[{}, {}], [{}, {}]] must be symmetric positive semidefinite (q11, q22 >= 0, "
                       "q11 q22 >= q12^2)", field, Q(0, 0), Q(0, 1), Q(1, 0), Q(1, 1))}};
}

core::Mat2 psd_repair(const core::Mat2& p_star, const core::Mat2& R, double eta) {
  const double a = p_star(0, 0), b = 0.5 * (p_star(0, 1) + p_star(1, 0)), c = p_star(1, 1);
  const double mean = 0.5 * (a + c), half = 0.5 * (a - c);
  const double radius = std::hypot(half, b);
  const double l1 = mean + radius, l2 = mean - radius;
  // Unit eigenvector of l1; the second is its normal. b = 0: the axes (a >= c keeps l1 = a).
  core::Mat2 L;
  if (b == 0) {
    L = a >= c ? core::Mat2::Identity() : (core::Mat2() << 0, 1, 1, 0).finished();
  } else {
    // (l1 - c, b) and (b, l1 - a) both span the eigenspace; the longer one has no cancellation.
    const core::Vec2 v1(l1 - c, b), v2(b, l1 - a);
    const core::Vec2 v = (v1.squaredNorm() >= v2.squaredNorm() ? v1 : v2).normalized();
    L << v(0), -v(1), v(1), v(0);
  }
  const core::Mat2 r_t = L.transpose() * R * L;                               // R~ (3.66)
  const double d1 = l1 > 0 ? l1 : eta * r_t(0, 0);                             // (3.66)
  const double d2 = l2 > 0 ? l2 : eta * r_t(1, 1);
  return L * core::Vec2(d1, d2).asDiagonal() * L.transpose();                // (3.67)
}

Eigen::MatrixXd psd_repair_general(const Eigen::MatrixXd& p_star, const Eigen::MatrixXd& R, double eta) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (p_star + p_star.transpose()));   // (3.65)
  const Eigen::MatrixXd& L = es.eigenvectors();
  const Eigen::MatrixXd r_t = L.transpose() * R * L;
  Eigen::VectorXd d = es.eigenvalues();
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (!(d(i) > 0)) d(i) = eta * r_t(i, i);                                   // (3.66)
  return L * d.asDiagonal() * L.transpose();                                   // (3.67)
}

}  // namespace smcv::estimators
