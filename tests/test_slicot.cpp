// The SLICOT wrapper against closed-form small cases and against residuals computed with Eigen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "numerics/slicot.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

namespace {

constexpr unsigned long long kSeed = 2111;

MatrixXd random(core::Rng& rng, int r, int c) {
  MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = core::uniform(rng, -1, 1);
  return M;
}

// A with every eigenvalue's real part below -margin.
MatrixXd random_hurwitz(core::Rng& rng, int n, double margin) {
  MatrixXd A = random(rng, n, n);
  const double shift = Eigen::EigenSolver<MatrixXd>(A).eigenvalues().real().maxCoeff() + margin;
  return A - shift * MatrixXd::Identity(n, n);
}

std::vector<std::complex<double>> sorted(const VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return s;
}

}  // namespace

TEST(Slicot, LyapunovClosedFormAndResidual) {
  // 1 x 1: 2 a x + q = 0.
  auto s = numerics::solve_lyapunov(MatrixXd::Constant(1, 1, -3), MatrixXd::Constant(1, 1, 2));
  ASSERT_TRUE(s.status.ok) << s.status.what;
  EXPECT_NEAR(s.X(0, 0), 2.0 / 6.0, 1e-15);
  // Diagonal: x_ij = -q_ij / (a_i + a_j).
  const MatrixXd A = Eigen::Vector2d(-1, -4).asDiagonal();
  const MatrixXd Q = (MatrixXd(2, 2) << 2, 1, 1, 8).finished();
  s = numerics::solve_lyapunov(A, Q);
  EXPECT_NEAR(s.X(0, 1), 1.0 / 5.0, 1e-15);
  EXPECT_NEAR(s.X(1, 1), 1.0, 1e-15);
  core::Rng rng = core::make_rng(kSeed, 1);
  for (int n : {3, 6, 10}) {
    const MatrixXd An = random_hurwitz(rng, n, 0.2);
    const MatrixXd G = random(rng, n, n);
    const MatrixXd Qn = G * G.transpose() + MatrixXd::Identity(n, n);
    const auto r = numerics::solve_lyapunov(An, Qn);
    ASSERT_TRUE(r.status.ok);
    const double residual = (An * r.X + r.X * An.transpose() + Qn).norm() / Qn.norm();
    EXPECT_LT(residual, 1e-12) << "n " << n;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(r.X).eigenvalues().minCoeff(), 0) << "Hurwitz A, Q > 0: X > 0";
  }
  // A and -A^T sharing an eigenvalue (1 and -1): reported, not silently returned.
  const auto bad = numerics::solve_lyapunov(Eigen::Vector2d(1, -1).asDiagonal(), MatrixXd::Identity(2, 2));
  EXPECT_FALSE(bad.status.ok);
  EXPECT_EQ(bad.status.routine, "SB03MD");
}

TEST(Slicot, RiccatiClosedFormAndResidual) {
  // Scalar: 2 a x - x^2 b^2 / r + q = 0, x = r (a + sqrt(a^2 + q b^2 / r)) / b^2.
  const double a = 0.5, b = 2, q = 3, r = 0.7;
  auto s = numerics::solve_care(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b), MatrixXd::Constant(1, 1, q),
                              MatrixXd::Constant(1, 1, r));
  ASSERT_TRUE(s.status.ok) << s.status.what;
  EXPECT_NEAR(s.X(0, 0), r * (a + std::sqrt(a * a + q * b * b / r)) / (b * b), 1e-12);
  core::Rng rng = core::make_rng(kSeed, 2);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 2 + trial % 5, m = 1 + trial % 3;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m), G = random(rng, n, n);
    const MatrixXd Q = G * G.transpose() + 0.1 * MatrixXd::Identity(n, n), R = MatrixXd::Identity(m, m) * 0.5;
    const auto c = numerics::solve_care(A, B, Q, R);
    ASSERT_TRUE(c.status.ok) << c.status.what;
    const MatrixXd res = Q + A.transpose() * c.X + c.X * A - c.X * B * R.inverse() * B.transpose() * c.X;
    EXPECT_LT(res.norm(), 1e-9 * (1 + c.X.norm()) * (1 + A.norm())) << "trial " << trial;
    const VectorXcd cl = Eigen::EigenSolver<MatrixXd>(A - B * c.K).eigenvalues();
    EXPECT_LT(cl.real().maxCoeff(), 0) << "the solution stabilizes";
    const auto e = sorted(cl), p = sorted(c.closed_loop_poles);
    for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(e[i] - p[i]), 1e-6 * (1 + std::abs(e[i])));
  }
  EXPECT_THROW(numerics::solve_care(MatrixXd::Zero(2, 2), MatrixXd::Ones(2, 1), MatrixXd::Identity(2, 2),
                                  MatrixXd::Constant(1, 1, -1)),
               core::InvalidParameter);   // R not positive definite
}

TEST(Slicot, PolePlacementClosedFormRandomAndUncontrollable) {
  // Double integrator, poles -1, -2: A + B F = [[0, 1], [f1, f2]], s^2 - f2 s - f1 = (s + 1)(s + 2).
  const MatrixXd A = (MatrixXd(2, 2) << 0, 1, 0, 0).finished(), B = (MatrixXd(2, 1) << 0, 1).finished();
  auto p = numerics::place_poles(A, B, (VectorXcd(2) << -1.0, -2.0).finished());
  ASSERT_TRUE(p.status.ok) << p.status.what;
  EXPECT_NEAR(p.F(0, 0), -2, 1e-12);
  EXPECT_NEAR(p.F(0, 1), -3, 1e-12);
  core::Rng rng = core::make_rng(kSeed, 3);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 3 + trial % 4, m = 1 + trial % 2;
    const MatrixXd An = random(rng, n, n), Bn = random(rng, n, m);
    VectorXcd poles(n);
    int i = 0;
    if (n % 2 == 1) poles(i++) = -core::uniform(rng, 0.5, 3);
    while (i < n) {
      const std::complex<double> z(-core::uniform(rng, 0.5, 3), core::uniform(rng, 0.1, 2));
      poles(i++) = z;
      poles(i++) = std::conj(z);
    }
    const auto r = numerics::place_poles(An, Bn, poles);
    ASSERT_TRUE(r.status.ok) << r.status.what;
    const auto got = sorted(Eigen::EigenSolver<MatrixXd>(An + Bn * r.F).eigenvalues()), want = sorted(poles);
    for (int k = 0; k < n; ++k) EXPECT_LT(std::abs(got[k] - want[k]), 1e-6 * (1 + std::abs(want[k]))) << "trial " << trial;
  }
  // (A, B) with an uncontrollable mode: reported, not a silently wrong gain.
  const MatrixXd Au = Eigen::Vector3d(1, 2, 3).asDiagonal(), Bu = (MatrixXd(3, 1) << 1, 1, 0).finished();
  const auto u = numerics::place_poles(Au, Bu, (VectorXcd(3) << -1.0, -2.0, -3.0).finished());
  EXPECT_FALSE(u.status.ok);
  EXPECT_GE(u.uncontrollable, 1);
  EXPECT_THROW(numerics::place_poles(A, B, (VectorXcd(2) << std::complex<double>(-1, 1), -2.0).finished()),
               core::InvalidParameter);   // a complex pole without its conjugate
}

TEST(Slicot, InvariantZerosOfKnownSystemsAndRosenbrockRankDrop) {
  // G(s) = (s + 2) / ((s + 1)(s + 3)) in controllable canonical form: one zero at -2.
  const MatrixXd A = (MatrixXd(2, 2) << 0, 1, -3, -4).finished(), B = (MatrixXd(2, 1) << 0, 1).finished();
  const MatrixXd C = (MatrixXd(1, 2) << 2, 1).finished(), D = MatrixXd::Zero(1, 1);
  auto z = numerics::invariant_zeros(A, B, C, D);
  ASSERT_TRUE(z.status.ok) << z.status.what;
  ASSERT_EQ(z.zeros.size(), 1);
  EXPECT_NEAR(z.zeros(0).real(), -2, 1e-10);
  EXPECT_EQ(z.normal_rank, 1);
  // 1 / (s + 1)^2: no finite zero.
  z = numerics::invariant_zeros(A, B, (MatrixXd(1, 2) << 1, 0).finished(), D);
  EXPECT_EQ(z.zeros.size(), 0);
  // Random square systems: the Rosenbrock matrix [A - zI, B; C, D] loses rank at every zero.
  core::Rng rng = core::make_rng(kSeed, 4);
  int zeros = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 4, m = 2;
    const MatrixXd An = random(rng, n, n), Bn = random(rng, n, m), Cn = random(rng, m, n), Dn = MatrixXd::Zero(m, m);
    const auto r = numerics::invariant_zeros(An, Bn, Cn, Dn);
    ASSERT_TRUE(r.status.ok);
    for (int k = 0; k < r.zeros.size(); ++k) {
      Eigen::MatrixXcd P(n + m, n + m);
      P << An.cast<std::complex<double>>() - r.zeros(k) * Eigen::MatrixXcd::Identity(n, n), Bn.cast<std::complex<double>>(),
          Cn.cast<std::complex<double>>(), Dn.cast<std::complex<double>>();
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(P).singularValues();
      EXPECT_LT(sv(sv.size() - 1), 1e-8 * sv(0)) << "trial " << trial << " zero " << r.zeros(k);
      ++zeros;
    }
  }
  std::printf("seed %llu: %d zeros of 10 random 4-state, 2x2 systems checked\n", kSeed, zeros);
  EXPECT_GT(zeros, 0);
}
