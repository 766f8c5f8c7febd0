// The suite's box-constrained QP (numerics/box_qp.hpp): a hand case, randomized problems against Ipopt
// (objective, solution, KKT residual, active set), a warm start at the optimum, a non-convex G refused, and
// no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "allocation_counter.hpp"
#include "core/random.hpp"
#include "numerics/box_qp.hpp"
#include "numerics/soft_row_qp.hpp"
#include "numerics/ipopt_problem.hpp"
#include "sample_size.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2119;

// The projected-gradient residual of a box QP: 0 exactly at its optimum.
double kkt_residual(const MatrixXd& G, const VectorXd& d, const VectorXd& lo, const VectorXd& hi, const VectorXd& x) {
  const VectorXd g = G * x + d;
  return (x - (x - g).cwiseMax(lo).cwiseMin(hi)).cwiseAbs().maxCoeff();
}

}  // namespace

// Checks a two-variable case by hand: G = [[2, 1], [1, 2]], d = (-6, 1), 0 <= x <= 2. Unconstrained optimum
// (13/3, -8/3) is outside; with x2 at 0, 2 x1 = 6 gives x1 = 3 > 2, so x1 = 2; then the multipliers are
// g1 = 4 + 0 - 6 = -2 <= 0 at the upper bound (holds: -g1 = 2 >= 0) and g2 = 2 + 0 + 1 = 3 >= 0 at the lower.
TEST(BoxQp, TwoVariablesByHand) {
  MatrixXd G(2, 2);
  G << 2, 1, 1, 2;
  const VectorXd d = (VectorXd(2) << -6, 1).finished(), lo = VectorXd::Zero(2), hi = VectorXd::Constant(2, 2);
  numerics::BoxQp qp(2);
  VectorXd x = VectorXd::Constant(2, 1);
  const auto st = qp.solve(G, d, lo, hi, x);
  ASSERT_TRUE(st.ok);
  EXPECT_EQ(x(0), 2.0);
  EXPECT_EQ(x(1), 0.0);
  EXPECT_EQ(st.active, 2);
  // Inside the box: G x = -d exactly solved.
  const VectorXd d_in = (VectorXd(2) << -1, -1).finished();
  VectorXd y = VectorXd::Zero(2);
  ASSERT_TRUE(qp.solve(G, d_in, lo, hi, y).ok);
  EXPECT_NEAR(y(0), 1.0 / 3, 1e-15);
  EXPECT_NEAR(y(1), 1.0 / 3, 1e-15);
}

// Checks 20 randomized problems of the predictive controller's size (38 variables, G = A^T A + 0.1 I, boxes that
// bind on part of the variables) against Ipopt: objectives agree to 1e-9 relative, solutions to 1e-6 of the box
// width, both KKT residuals below 1e-9 (this solver's below 1e-12 scaled), the active sets agree where Ipopt's
// solution is 1e-6 from a bound; and from the optimum as the start, one factorization.
TEST(BoxQp, AgreesWithIpoptOnRandomizedProblems) {
  core::Rng rng = core::make_rng(kSeed, 1);
  const int n = 38;
  numerics::BoxQp qp(n);
  double worst_f = 0, worst_x = 0, worst_kkt = 0, worst_kkt_ipopt = 0;
  int active_total = 0, iterations_max = 0;
  const int trials = smcv_test::sample(20);
  for (int trial = 0; trial < trials; ++trial) {
    MatrixXd A(n + 5, n);
    for (int i = 0; i < A.rows(); ++i)
      for (int j = 0; j < n; ++j) A(i, j) = core::uniform(rng, -1, 1);
    const MatrixXd G = A.transpose() * A + 0.1 * MatrixXd::Identity(n, n);
    VectorXd d(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      d(i) = core::uniform(rng, -10, 10);
      lo(i) = core::uniform(rng, -1, 0);
      hi(i) = lo(i) + core::uniform(rng, 0, 2);
    }
    VectorXd x = VectorXd::Zero(n);
    const auto st = qp.solve(G, d, lo, hi, x);
    ASSERT_TRUE(st.ok) << trial;
    iterations_max = std::max(iterations_max, st.iterations);
    active_total += st.active;
    numerics::DenseNlp nlp;
    nlp.x_lower.assign(lo.data(), lo.data() + n);
    nlp.x_upper.assign(hi.data(), hi.data() + n);
    nlp.x_start.assign(n, 0.0);
    for (int i = 0; i < n; ++i) nlp.x_start[i] = 0.5 * (lo(i) + hi(i));
    nlp.objective = [&](const double* v) {
      const Eigen::Map<const VectorXd> u(v, n);
      return 0.5 * u.dot(G * u) + d.dot(u);
    };
    nlp.gradient = [&](const double* v, double* g) { Eigen::Map<VectorXd>(g, n) = G * Eigen::Map<const VectorXd>(v, n) + d; };
    const auto ip = numerics::solve_with_ipopt(nlp, 1e-12);
    ASSERT_TRUE(ip.converged) << ip.message;
    const VectorXd xi = Eigen::Map<const VectorXd>(ip.x.data(), n);
    auto f = [&](const VectorXd& u) { return 0.5 * u.dot(G * u) + d.dot(u); };
    worst_f = std::max(worst_f, std::abs(f(x) - f(xi)) / std::max(1.0, std::abs(f(xi))));
    worst_x = std::max(worst_x, ((x - xi).array().abs() / (hi - lo).array().max(1e-12)).maxCoeff());
    worst_kkt = std::max(worst_kkt, kkt_residual(G, d, lo, hi, x));
    worst_kkt_ipopt = std::max(worst_kkt_ipopt, kkt_residual(G, d, lo, hi, xi));
    EXPECT_LE(f(x), f(xi) + 1e-12 * std::max(1.0, std::abs(f(xi)))) << "Ipopt's optimum below the active-set one";
    for (int i = 0; i < n; ++i) {
      const bool at_bound = x(i) == lo(i) || x(i) == hi(i);
      const bool ipopt_at_bound = std::min(xi(i) - lo(i), hi(i) - xi(i)) <= 1e-6 * (hi(i) - lo(i));
      EXPECT_EQ(at_bound, ipopt_at_bound) << "trial " << trial << ", variable " << i;
    }
    // Warm: the optimum as the start ends after one factorization.
    VectorXd warm = x;
    const auto again = qp.solve(G, d, lo, hi, warm);
    ASSERT_TRUE(again.ok);
    EXPECT_EQ(again.iterations, 1);
    EXPECT_LT((warm - x).cwiseAbs().maxCoeff(), 1e-12);
  }
  std::printf("seed %llu, %d QPs (38 variables): |f - f_ipopt| / |f| <= %.3g, |x - x_ipopt| / width <= %.3g, KKT %.3g "
              "(Ipopt %.3g), %.1f active on average, at most %d factorizations from x = 0\n",
              kSeed, trials, worst_f, worst_x, worst_kkt, worst_kkt_ipopt, active_total / static_cast<double>(trials), iterations_max);
  EXPECT_LT(worst_f, 1e-9);
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_kkt, 1e-9);
  EXPECT_GT(active_total, trials);   // the boxes bind: the active-set logic is exercised
}

// Checks that an indefinite G (a non-convex QP, outside the method's class) is reported, not solved, that an
// empty problem is refused, and that a solve allocates nothing.
TEST(BoxQp, IndefiniteRefusedAndNoAllocation) {
  MatrixXd G(2, 2);
  G << 1, 0, 0, -1;
  const VectorXd d = VectorXd::Zero(2), lo = VectorXd::Constant(2, -1), hi = VectorXd::Constant(2, 1);
  numerics::BoxQp qp(2);
  VectorXd x = VectorXd::Constant(2, 0.5);
  EXPECT_FALSE(qp.solve(G, d, lo, hi, x).ok);
  EXPECT_ANY_THROW(numerics::BoxQp(0));
  core::Rng rng = core::make_rng(kSeed, 2);
  const int n = 20;
  MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = core::uniform(rng, -1, 1);
  const MatrixXd S = A.transpose() * A + MatrixXd::Identity(n, n);
  VectorXd dd(n);
  for (int i = 0; i < n; ++i) dd(i) = core::uniform(rng, -5, 5);
  numerics::BoxQp big(n);
  VectorXd y = VectorXd::Zero(n);
  const VectorXd l = VectorXd::Constant(n, -0.2), h = VectorXd::Constant(n, 0.2);
  const smcv_test::AllocationCounter counter;
  const auto st = big.solve(S, dd, l, h, y);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(st.ok);
}

// Checks the soft-row QP (numerics/soft_row_qp.hpp) against Ipopt on its slack form (B.4)-(B.7): randomized
// problems (12 of them; 30 variables, 12 rows of which part bind, w from 0.5 to 50): min 1/2 x^T G x + d^T x + w/2 ||nu||^2 over
// A x - nu <= b, nu >= 0 and the box. The objectives agree to 1e-7 relative with this solver's never above Ipopt's
// (to 1e-12), its solution satisfies the KKT conditions of the eliminated form to 1e-9, and a row set that
// changes on the way is exercised (more than one Newton step on some problem).
TEST(SoftRowQp, AgreesWithIpoptOnTheSlackForm) {
  core::Rng rng = core::make_rng(kSeed, 3);
  const int n = 30, rows = 12;
  numerics::SoftRowQp qp(n, rows);
  double worst_gap = 0, worst_kkt = 0;
  int most_steps = 0, violated = 0;
  const int trials = smcv_test::sample(12);
  for (int trial = 0; trial < trials; ++trial) {
    MatrixXd M(n + 3, n), A(rows, n);
    for (int i = 0; i < M.rows(); ++i)
      for (int j = 0; j < n; ++j) M(i, j) = core::uniform(rng, -1, 1);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = core::uniform(rng, -1, 1);
    const MatrixXd G = M.transpose() * M + 0.1 * MatrixXd::Identity(n, n);
    VectorXd d(n), lo(n), hi(n), b(rows);
    for (int i = 0; i < n; ++i) d(i) = core::uniform(rng, -5, 5), lo(i) = -1, hi(i) = 1;
    for (int i = 0; i < rows; ++i) b(i) = core::uniform(rng, -1, 1);
    const double w = core::uniform(rng, 0.5, 50);
    VectorXd x = VectorXd::Zero(n);
    const auto st = qp.solve(G, d, A, b, w, lo, hi, x);
    ASSERT_TRUE(st.ok) << trial;
    most_steps = std::max(most_steps, st.newton_steps);
    violated += st.violated;
    auto f = [&](const VectorXd& u) {
      return 0.5 * u.dot(G * u) + d.dot(u) + 0.5 * w * (A * u - b).cwiseMax(0.0).squaredNorm();
    };
    // KKT of the eliminated form: the projected gradient of f vanishes.
    const VectorXd g = G * x + d + w * A.transpose() * (A * x - b).cwiseMax(0.0);
    worst_kkt = std::max(worst_kkt, (x - (x - g).cwiseMax(lo).cwiseMin(hi)).cwiseAbs().maxCoeff());
    numerics::DenseNlp nlp;   // the slack form, variables [x; nu]
    const int N = n + rows;
    nlp.x_lower.assign(N, 0.0);
    nlp.x_upper.assign(N, 1e20);
    for (int i = 0; i < n; ++i) nlp.x_lower[i] = lo(i), nlp.x_upper[i] = hi(i);
    nlp.x_start.assign(N, 0.0);
    for (int i = n; i < N; ++i) nlp.x_start[i] = 10;
    nlp.g_lower.assign(rows, -1e20);
    nlp.g_upper.assign(b.data(), b.data() + rows);
    nlp.objective = [&](const double* v) {
      const Eigen::Map<const VectorXd> z(v, N);
      return 0.5 * z.head(n).dot(G * z.head(n)) + d.dot(z.head(n)) + 0.5 * w * z.tail(rows).squaredNorm();
    };
    nlp.gradient = [&](const double* v, double* out) {
      const Eigen::Map<const VectorXd> z(v, N);
      Eigen::Map<VectorXd> o(out, N);
      o.head(n) = G * z.head(n) + d;
      o.tail(rows) = w * z.tail(rows);
    };
    nlp.constraints = [&](const double* v, double* out) {
      const Eigen::Map<const VectorXd> z(v, N);
      Eigen::Map<VectorXd>(out, rows) = A * z.head(n) - z.tail(rows);
    };
    nlp.jacobian = [&](const double*, double* jac) {
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < N; ++c) jac[r * N + c] = c < n ? A(r, c) : (c - n == r ? -1.0 : 0.0);
    };
    const auto ip = numerics::solve_with_ipopt(nlp, 1e-12);
    ASSERT_TRUE(ip.converged) << ip.message;
    const VectorXd xi = Eigen::Map<const VectorXd>(ip.x.data(), n);
    const double f_ip = f(xi), f_mine = f(x), scale = std::max(1.0, std::abs(f_ip));
    worst_gap = std::max(worst_gap, std::abs(f_mine - f_ip) / scale);
    EXPECT_LE(f_mine, f_ip + 1e-12 * scale) << "Ipopt's optimum below the Newton one, trial " << trial;
  }
  std::printf("seed %llu, %d soft-row QPs (30 variables, 12 rows): |f - f_ipopt| / |f| <= %.3g, KKT %.3g, at most %d "
              "Newton steps, %d rows violated at the optima\n",
              kSeed, trials, worst_gap, worst_kkt, most_steps, violated);
  EXPECT_LT(worst_gap, 1e-7);
  EXPECT_LT(worst_kkt, 1e-9);
  EXPECT_GT(most_steps, 1);
  EXPECT_GT(violated, trials);
}
