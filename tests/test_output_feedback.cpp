// Output-feedback sliding mode control (2.60)-(2.62): the surface's row-space constraint, its sliding motion by
// a second formulation and by hand, the conditions, and the seeded campaign with the design step removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "controllers/linear_smc/output_feedback.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"
#include "non_vacuity.hpp"
#include "sample_size.hpp"

using namespace smcv;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr unsigned long long kSeed = 2117;

std::vector<double> sorted_real(const Eigen::VectorXcd& v) {
  std::vector<double> r;
  for (const auto& z : v) r.push_back(z.real());
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace

// Checks (2.62): S = F C, S B invertible, and the sliding motion (2.10) against the equivalent-control closed loop
// (I - B (S B)^-1 S) A, whose eigenvalues are m zeros and those of A_s (a second formulation, in x's coordinates).
TEST(OutputFeedback, TheSurfaceIsAFunctionOfTheOutputsAndItsSlidingMotionMatchesTheEquivalentControl) {
  core::Rng rng = core::make_rng(kSeed, 1);
  int designed = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const MatrixXd A = MatrixXd::NullaryExpr(4, 4, [&] { return core::uniform(rng, -1, 1); });
    const MatrixXd B = MatrixXd::NullaryExpr(4, 2, [&] { return core::uniform(rng, -1, 1); });
    const MatrixXd C = MatrixXd::NullaryExpr(3, 4, [&] { return core::uniform(rng, -1, 1); });
    const auto rf = controllers::regular_form(A, B);
    controllers::OutputSurface s;
    try {
      s = controllers::design_output_surface(rf, C, 0.3);
    } catch (const core::InvalidParameter&) {
      continue;
    }
    ++designed;
    EXPECT_LT((s.S - s.F * C).norm(), 1e-10 * s.S.norm());
    EXPECT_LE(s.spectral_abscissa, -0.3);
    const MatrixXd SB = s.S * B;
    const MatrixXd closed = (MatrixXd::Identity(4, 4) - B * SB.inverse() * s.S) * A;
    auto full = sorted_real(Eigen::EigenSolver<MatrixXd>(closed, false).eigenvalues());
    // drop the two eigenvalues nearest zero (the directions off the surface)
    std::sort(full.begin(), full.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    full.erase(full.begin(), full.begin() + 2);
    std::sort(full.begin(), full.end());
    const auto reduced = sorted_real(Eigen::EigenSolver<MatrixXd>(s.A_s, false).eigenvalues());
    for (std::size_t i = 0; i < reduced.size(); ++i) EXPECT_NEAR(full[i], reduced[i], 1e-8) << "trial " << trial;
  }
  EXPECT_GE(designed, 6);
}

// By hand, n = 3, m = 1, B = e3. With y = (x1 + x2, x3), sigma = f (x1 + x2) + x3 (S B = 1) and on sigma = 0,
// x1' = x2, x2' = x3 = -f (x1 + x2): s^2 + f s + f, stable for every f > 0, whatever A's last row. With y = (x1, x3),
// sigma = f x1 + x3 gives s^2 + f: never asymptotically stable, so no design exists (abscissa >= 0).
TEST(OutputFeedback, SlidingPolesByHandAndAnOutputSetWithoutAStableSurfaceIsRefused) {
  MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, 0.3, -0.7, 0.2;
  const MatrixXd B = (MatrixXd(3, 1) << 0, 0, 1).finished();
  const MatrixXd C1 = (MatrixXd(2, 3) << 1, 1, 0, 0, 0, 1).finished();
  const auto rf = controllers::regular_form(A, B);
  const auto s = controllers::design_output_surface(rf, C1, 1.0);
  const double f = s.S(0, 0) / s.S(0, 2);
  EXPECT_NEAR(s.S(0, 1) / s.S(0, 2), f, 1e-9);
  const std::complex<double> disc = std::sqrt(std::complex<double>(f * f - 4 * f));
  const double by_hand = std::max(((-f + disc) / 2.0).real(), ((-f - disc) / 2.0).real());
  EXPECT_NEAR(s.spectral_abscissa, by_hand, 1e-9);
  EXPECT_LE(by_hand, -1.0);
  const MatrixXd C2 = (MatrixXd(2, 3) << 1, 0, 0, 0, 0, 1).finished();
  try {
    controllers::design_output_surface(rf, C2, 0.1);
    ADD_FAILURE() << "y = (x1, x3) admits no stable sliding motion";
  } catch (const core::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("(2.62)"), std::string::npos) << e.what();
  }
}

// Checks (2.61) and rank(C B) = m.
TEST(OutputFeedback, ConditionsName261AndTheRankOfCB) {
  const MatrixXd A = MatrixXd::Identity(5, 5), B = MatrixXd::Identity(5, 1);
  const MatrixXd C = MatrixXd::Identity(2, 5);   // m + p + 1 = 4 < 5
  const auto h = controllers::output_feedback_conditions(A, B, C);
  EXPECT_FALSE(core::all_hold(h));
  EXPECT_TRUE(std::any_of(h.begin(), h.end(), [](const core::Hypothesis& x) { return x.equation == "(2.61)" && !x.holds; }));
  const MatrixXd C0 = (MatrixXd(3, 5) << 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0).finished();   // C B = 0
  const auto h0 = controllers::output_feedback_conditions(A, B, C0);
  EXPECT_TRUE(std::any_of(h0.begin(), h0.end(), [](const core::Hypothesis& x) { return x.id == "rank(C B) = m" && !x.holds; }));
  EXPECT_TRUE(core::all_hold(controllers::output_feedback_conditions(A, B, MatrixXd::Identity(3, 5))));
}

// Checks (2.39) for sigma = F y and the sliding motion's envelope (2.10); the surface without its design is caught.
TEST(OutputFeedback, ReachesWithin239AndSlidesInsideTheEnvelopeAndTheUndesignedSurfaceIsCaught) {
  const int runs = smcv_test::sample(12);
  const auto good = analysis::check_output_feedback(kSeed, runs, false);
  for (const auto& c : good)
    std::printf("%s: %d runs, %d violations, worst %.3f; %s\n", c.method.c_str(), c.runs, c.violations, c.worst_ratio, c.note.c_str());
  ASSERT_EQ(good.size(), 2u);
  EXPECT_EQ(good[0].violations, 0);
  EXPECT_EQ(good[1].violations, 0);
  EXPECT_GE(good[0].runs, runs / 2);
  const auto bad = analysis::check_output_feedback(kSeed, smcv_test::sample(10), true);
  std::printf("K = 0: %d of %d runs outside the designed surface's envelope\n", bad[1].violations, bad[1].runs);
  if constexpr (smcv_test::kWholeSample) {
    // (2.39) with the margin gamma alone: rho is sized for ||x|| = x_M, far above what the runs' states ask for, so
    // the bound is conservative by construction (the worst ratio this seed gave, 0.020, is the floor's record).
    smcv_test::expect_not_vacuous(good[0].worst_ratio, 0.020, "the output-feedback reaching time (2.39)");
    smcv_test::expect_not_vacuous(good[1].worst_ratio, 0.692, "the sliding motion's envelope (2.10)");
    EXPECT_GT(bad[1].violations, 0);
  }
}

TEST(OutputFeedback, StepUsesTheOutputsOnlyAndDoesNotAllocate) {
  MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, 0.3, -0.7, 0.2;
  const MatrixXd B = (MatrixXd(3, 1) << 0, 0, 1).finished(), C = (MatrixXd(2, 3) << 1, 1, 0, 0, 0, 1).finished();
  const auto s = controllers::design_output_surface(controllers::regular_form(A, B), C, 1.0);
  controllers::OutputFeedbackSmc c({A, B, C, s.F, -MatrixXd::Identity(1, 1), 4, 0.5, 0.2});
  const VectorXd y = (VectorXd(2) << 0.3, -0.1).finished();
  const smcv_test::AllocationCounter news;
  const double u = c.step(y)(0);
  EXPECT_EQ(news.count(), 0);
  // sigma = F y, u = -(S B)^-1 (-Upsilon sigma + rho sgn(sigma)) for m = 1, P2 = 1/2
  const double sigma = (s.F * y)(0), SB = (s.S * B)(0, 0);
  EXPECT_NEAR(u, -(sigma + c.rho() * (sigma > 0 ? 1 : -1)) / SB, 1e-12);
  controllers::OutputFeedbackParams bad{A, B, C, MatrixXd::Ones(1, 3), -MatrixXd::Identity(1, 1), 4, 0.5, 0.2};
  EXPECT_THROW(controllers::OutputFeedbackSmc{bad}, core::InvalidParameter);   // F must be m x p
}
