// The interval enclosures behind `smcverify reach`: Algorithm 2's and 3's control
// and the Euler step over a box contain every point evaluation of the controller (controllers/
// constrained_smc/csmc.cpp) and every step of the loop under admissible Psi, Gamma; the paving encloses
// the exact reachable sets of linear maps. Each test also runs a broken variant it must catch.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"
#include "controllers/constrained_smc/csmc.hpp"
#include "core/random.hpp"

using namespace smcv;
using numerics::Interval;
using proofs_check::StateBox;

namespace {

constexpr unsigned long long kSeed = 20261214;

analysis::SisoScenario example() {
  return analysis::load_siso_scenario(std::string(SMCV_SOURCE_DIR) + "/scenarios/siso_constrained.yaml");
}

bool in(double v, const Interval& x) { return v >= x.lower() && v <= x.upper(); }

// Random boxes over the states the loop visits (both constraint layers, the sigma_r layer, er near 0),
// random points in them under random admissible Psi, Gamma of `truth`; returns the points whose control
// or next state escapes the enclosure built for `enclosed`.
int escapes(const analysis::SisoScenario& s, bool ideal, const proofs_check::PlantBounds& enclosed,
            const proofs_check::PlantBounds& truth, int boxes) {
  const proofs_check::LoopEnclosure loop(s.params, ideal, s.bound, enclosed, s.dt);
  core::Rng rng = core::make_rng(kSeed, ideal ? 2 : 3);
  int out = 0;
  for (int b = 0; b < boxes; ++b) {
    const double e = core::uniform(rng, -0.6, 0.6), w_e = core::uniform(rng, 1e-4, 2e-2);
    const double y = core::uniform(rng, -1.2, 1.2) * s.bound.value(e), w_y = core::uniform(rng, 1e-3, 5e-2);
    const StateBox box{Interval(e, e + w_e), Interval(y, y + w_y)};
    const Interval u_box = loop.control(box);
    const StateBox next = loop.step(box), natural = loop.natural_step(box);
    for (int k = 0; k < 20; ++k) {
      const double pe = core::uniform(rng, e, e + w_e), py = core::uniform(rng, y, y + w_y);
      controllers::Csmc ctrl(s.params, ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical);
      const double l = s.bound.value(pe), l_dot = s.bound.rate(pe, py);
      const double u = ctrl.step({pe, py, {l - s.params.eps_c[0], l - s.params.eps_c[1]}, {l_dot, l_dot}});
      const double psi = core::uniform(rng, -truth.Psi_M, truth.Psi_M), gamma = core::uniform(rng, truth.Gamma_m, truth.Gamma_M);
      const double ne = pe - s.dt * py, ny = py + s.dt * (psi + gamma * u);
      if (!in(u, u_box) || !in(ne, next.er) || !in(ny, next.ydot) || !in(ny, natural.ydot)) ++out;
    }
  }
  return out;
}

}  // namespace

TEST(CsmcEnclosure, ContainsEveryPointOfAlgorithms2And3) {
  const auto s = example();
  std::printf("seed %llu\n", kSeed);
  for (const bool ideal : {false, true}) {
    EXPECT_EQ(escapes(s, ideal, s.plant, s.plant, 400), 0) << (ideal ? "Algorithm 2" : "Algorithm 3");
    // Broken: the enclosure assumes Gamma = Gamma_m, the points use all of [Gamma_m, Gamma_M].
    proofs_check::PlantBounds narrow = s.plant;
    narrow.Gamma_M = narrow.Gamma_m;
    const int broken = escapes(s, ideal, narrow, s.plant, 400);
    std::printf("%s: an enclosure with Gamma = Gamma_m only misses %d of 8000 points\n", ideal ? "Algorithm 2" : "Algorithm 3", broken);
    EXPECT_GT(broken, 0);
  }
}

TEST(CsmcEnclosure, MeanValueFormContractsInsideTheBoundaryLayer) {
  // Inside the sigma_r layer the loop contracts y' by 1 - dt Gamma |du/dy'| per step; the natural
  // extension grows it by 1 + dt Gamma |du/dy'|. With Psi = 0 and Gamma = 1 (no spread of their own)
  // the mean-value form must contract the box and the natural extension must not.
  const auto s = example();
  const proofs_check::LoopEnclosure loop(s.params, false, s.bound, {0.0, 1.0, 1.0}, s.dt);
  const double alpha = controllers::alpha(s.params), e = 0.02;
  const double y = alpha * e + s.params.beta * std::pow(e, s.params.gamma);   // on sigma_r = 0
  const StateBox box{Interval(e, e + 1e-6), Interval(y - 1e-3, y + 1e-3)};
  const double mv = boost::numeric::width(loop.step(box).ydot), nat = boost::numeric::width(loop.natural_step(box).ydot);
  std::printf("y' width after one step: mean-value %.4g, natural %.4g (box %.4g)\n", mv, nat, 2e-3);
  EXPECT_LT(mv, 2e-3);
  EXPECT_GT(nat, 2e-3);
}

// A user's plant between two samples: the input held over dt, y'' = Psi(t) + Gamma(t) u with Psi(t),
// Gamma(t) varying inside (5.34) (here sinusoids of a random phase). The held-input step contains the
// state one period later, integrated finely (200 RK4 sub-steps), from random boxes and from point
// boxes; the Euler step of the family, which drops er's dt^2/2 (Psi + Gamma u), misses it on point boxes.
TEST(CsmcEnclosure, TheHeldInputStepContainsTheContinuousPlantOneSampleLater) {
  const auto s = example();
  const proofs_check::LoopEnclosure held(s.params, false, s.bound, s.plant, s.dt, true);
  const proofs_check::LoopEnclosure euler(s.params, false, s.bound, s.plant, s.dt);
  core::Rng rng = core::make_rng(kSeed, 4);
  int held_out = 0, euler_out = 0, points = 0;
  for (int b = 0; b < 400; ++b) {
    const bool point = b % 2 == 0;
    const double e = core::uniform(rng, -0.6, 0.6), w_e = point ? 0.0 : core::uniform(rng, 1e-4, 2e-2);
    const double y = core::uniform(rng, -1.2, 1.2) * s.bound.value(e), w_y = point ? 0.0 : core::uniform(rng, 1e-3, 5e-2);
    const StateBox box{Interval(e, e + w_e), Interval(y, y + w_y)};
    const StateBox next = held.step(box), next_euler = euler.step(box);
    for (int k = 0; k < (point ? 1 : 10); ++k) {
      const double pe = core::uniform(rng, e, e + w_e), py = core::uniform(rng, y, y + w_y);
      controllers::Csmc ctrl(s.params, controllers::CsmcVariant::kPractical);
      const double l = s.bound.value(pe), l_dot = s.bound.rate(pe, py);
      const double u = ctrl.step({pe, py, {l - s.params.eps_c[0], l - s.params.eps_c[1]}, {l_dot, l_dot}});
      const double phase = core::uniform(rng, 0, 6.283185307179586), rate = core::uniform(rng, 1, 20) / s.dt;
      auto accel = [&](double t) {
        const double psi = s.plant.Psi_M * std::sin(rate * t + phase);
        const double gamma = s.plant.Gamma_m + (s.plant.Gamma_M - s.plant.Gamma_m) * 0.5 * (1 + std::cos(rate * t + 2 * phase));
        return psi + gamma * u;
      };
      // er' = -y', y'' = accel(t): RK4 with h = dt / 200.
      double er = pe, yd = py;
      const int n = 200;
      const double h = s.dt / n;
      for (int i = 0; i < n; ++i) {
        const double t = i * h;
        const double k1e = -yd, k1y = accel(t);
        const double k2e = -(yd + 0.5 * h * k1y), k2y = accel(t + 0.5 * h);
        const double k3e = -(yd + 0.5 * h * k2y), k3y = k2y;
        const double k4e = -(yd + h * k3y), k4y = accel(t + h);
        er += h / 6 * (k1e + 2 * k2e + 2 * k3e + k4e), yd += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
      }
      held_out += !in(er, next.er) || !in(yd, next.ydot);
      if (point) ++points, euler_out += !in(er, next_euler.er);
    }
  }
  std::printf("held-input step: %d points outside; the Euler step misses %d of %d point boxes\n", held_out, euler_out, points);
  EXPECT_EQ(held_out, 0);
  EXPECT_GT(euler_out, points / 2);
}

namespace {

// x+ = diag(a, b) x + w, |w_i| <= r: the box image is exact, so the paving's hull after N steps is the
// exact reachable box up to the grid's rounding.
struct Linear {
  double a = 0.9, b = 0.95, r = 1e-3;
  StateBox operator()(const StateBox& x) const {
    const Interval w(-r, r);
    return {Interval(a) * x.er + w, Interval(b) * x.ydot + w};
  }
};

// The exact reachable box of x_N from [lo, hi] in one coordinate.
std::pair<double, double> exact(double lo, double hi, double lam, double r, int n) {
  const double p = std::pow(lam, n), c = 0.5 * (lo + hi) * p, rad = 0.5 * (hi - lo) * p + r * (1 - p) / (1 - lam);
  return {c - rad, c + rad};
}

std::pair<double, double> hull_of(const analysis::Paving& p, bool er) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < p.cells.size(); ++k) {
    const StateBox b = p.box(k);
    const Interval& x = er ? b.er : b.ydot;
    lo = std::min(lo, x.lower()), hi = std::max(hi, x.upper());
  }
  return {lo, hi};
}

}  // namespace

TEST(Paving, EnclosesTheExactReachableSetOfALinearMap) {
  const Linear f;
  const double h = 2e-3;
  const int snap = 5, rounds = 8, n = snap * rounds;
  analysis::Paving p{h, h, {}};
  analysis::cover({Interval(0.3, 0.35), Interval(-0.2, -0.15)}, h, h, p.cells);
  std::sort(p.cells.begin(), p.cells.end());
  double least = 1e300;
  for (int k = 0; k < rounds; ++k) {
    auto next = analysis::step_paving(p, 2, snap, f, [](const StateBox& x) { return x.er.lower(); }, 2);
    least = std::min(least, *std::min_element(next.margins.begin(), next.margins.end()));
    p = std::move(next.next);
  }
  const auto ex = exact(0.3, 0.35, f.a, f.r, n), ey = exact(-0.2, -0.15, f.b, f.r, n);
  const auto he = hull_of(p, true), hy = hull_of(p, false);
  std::printf("after %d steps: er exact [%.5f, %.5f] paving [%.5f, %.5f]; y' exact [%.5f, %.5f] paving [%.5f, %.5f]\n", n,
              ex.first, ex.second, he.first, he.second, ey.first, ey.second, hy.first, hy.second);
  EXPECT_LE(he.first, ex.first);
  EXPECT_GE(he.second, ex.second);
  EXPECT_LE(hy.first, ey.first);
  EXPECT_GE(hy.second, ey.second);
  // Each covering rounds out by less than one cell per side and the map contracts what came before:
  // at most h / (1 - lambda^snap) per side in all.
  EXPECT_LE(ex.first - he.first, h / (1 - std::pow(f.a, snap)) + 1e-12);
  EXPECT_LE(he.second - ex.second, h / (1 - std::pow(f.a, snap)) + 1e-12);
  EXPECT_LE(ey.first - hy.first, h / (1 - std::pow(f.b, snap)) + 1e-12);
  EXPECT_LE(hy.second - ey.second, h / (1 - std::pow(f.b, snap)) + 1e-12);
  // The margin callback saw the images: er's lower end never fell below the exact one of its step.
  EXPECT_LE(least, exact(0.3, 0.35, f.a, f.r, n).first + 1e-12);
  // Broken: the paving of a map that forgets the disturbance misses the exact set.
  const auto without = [&](const StateBox& x) { return StateBox{Interval(f.a) * x.er, Interval(f.b) * x.ydot}; };
  analysis::Paving q{h, h, {}};
  analysis::cover({Interval(0.3, 0.35), Interval(-0.2, -0.15)}, h, h, q.cells);
  std::sort(q.cells.begin(), q.cells.end());
  for (int k = 0; k < rounds; ++k) q = analysis::step_paving(q, 2, snap, without, [](const StateBox&) { return 0.0; }, 1).next;
  const auto qe = hull_of(q, true);
  EXPECT_TRUE(qe.first > ex.first || qe.second < ex.second) << "the disturbance-free paving must not cover the exact set";
}

TEST(Paving, ContainsAPointOnACellSide) {
  analysis::Paving p{0.5, 0.5, {{0, 0}}};
  EXPECT_TRUE(p.contains(0.25, 0.25));
  EXPECT_TRUE(p.contains(0.5, 0.5));     // the cell's corner
  EXPECT_TRUE(p.contains(0.0, 0.0));
  EXPECT_FALSE(p.contains(0.75, 0.25));
  EXPECT_FALSE(p.contains(-0.01, 0.25));
}
