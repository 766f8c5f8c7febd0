// The scalar operations laws are written with (core/math.hpp) agree on every scalar type: each xsimd
// lane (core/simd_math.hpp, the default instruction set here) equals the double version, edge values
// included (sgn(0) = 0, sat below -1 and above 1, select, min / max); pow and sincos within a few ulp
// of libm. And one generic law, Algorithms 2 and 3 (constrained_law), run on lanes is the double
// law lane by lane, through every branch.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <xsimd/xsimd.hpp>

#include "controllers/constrained_smc/csmc_laws.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "core/simd_math.hpp"

using namespace smcv;
using B = xsimd::batch<double>;
constexpr std::size_t N = B::size;

namespace {

B from(const std::array<double, N>& v) { return B::load_unaligned(v.data()); }
std::array<double, N> lanes(const B& b) {
  std::array<double, N> a;
  b.store_unaligned(a.data());
  return a;
}

// Values with every edge case of sgn, sat and the floors, then random ones.
std::vector<double> samples() {
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 1.5, -1.5, -3.0, 3.0, 1e-12, -1e-12, 0.25, -0.75};
  core::Rng rng = core::make_rng(7, 0);
  for (int k = 0; k < 200; ++k) v.push_back(core::uniform(rng, -4.0, 4.0));
  while (v.size() % N) v.push_back(0.5);
  return v;
}

}  // namespace

TEST(ScalarOps, EveryLaneIsTheDoubleOperation) {
  const std::vector<double> v = samples();
  for (std::size_t k = 0; k + N <= v.size(); k += N) {
    std::array<double, N> a, b;
    for (std::size_t i = 0; i < N; ++i) a[i] = v[k + i], b[i] = v[(k + i + 3) % v.size()];
    const B x = from(a), y = from(b);
    const auto sgn = lanes(core::sgn(x)), sat = lanes(core::sat(x)), abs = lanes(core::abs(x));
    const auto mn = lanes(core::min(x, y)), mx = lanes(core::max(x, y)), cs = lanes(core::copysign(x, y));
    const auto sel = lanes(core::select(x < y, x, y));
    const auto pw = lanes(core::pow(core::abs(x), B(0.8)));
    // The terminal gain's power (csmc_laws.hpp): a floored base and gamma - 1 < 0; xsimd's pow to the bit.
    const B floored = core::max(core::abs(x), B(1e-12));
    const auto pp = lanes(core::pow_positive(floored, B(-0.4))), pf = lanes(core::pow(floored, B(-0.4)));
    const auto [s, c] = core::sincos(x);
    const auto sl = lanes(s), cl = lanes(c);
    for (std::size_t i = 0; i < N; ++i) {
      EXPECT_EQ(sgn[i], core::sgn(a[i])) << a[i];
      EXPECT_EQ(sat[i], core::sat(a[i])) << a[i];
      EXPECT_EQ(abs[i], core::abs(a[i]));
      EXPECT_EQ(mn[i], core::min(a[i], b[i]));
      EXPECT_EQ(mx[i], core::max(a[i], b[i]));
      EXPECT_EQ(cs[i], core::copysign(a[i], b[i]));
      EXPECT_EQ(sel[i], core::select(a[i] < b[i], a[i], b[i]));
      EXPECT_NEAR(pw[i], core::pow(core::abs(a[i]), 0.8), 4e-16 * (1 + pw[i]));
      EXPECT_EQ(pp[i], pf[i]) << a[i];
      EXPECT_NEAR(pp[i], core::pow_positive(std::max(std::abs(a[i]), 1e-12), -0.4), 4e-15 * pp[i]) << a[i];
      EXPECT_NEAR(sl[i], std::sin(a[i]), 4e-16);
      EXPECT_NEAR(cl[i], std::cos(a[i]), 4e-16);
    }
  }
  EXPECT_EQ(core::sat(-3.0), -1.0);
  EXPECT_EQ(core::sgn(0.0), 0.0);
  EXPECT_TRUE(core::any(B(1.0) > B(0.5)));
  EXPECT_FALSE(core::any(B(1.0) < B(0.5)));
}

// Algorithms 2 and 3 on lanes against the double law: the tracking branch, each constraint branch,
// both active, the floor of |er|; exact where no pow differs, else within its few ulp.
TEST(ScalarOps, TheLawOnLanesIsTheDoubleLaw) {
  controllers::CsmcParams p;
  p.mu_r = 0.2, p.mu_c = {0.5, 0.5}, p.mu_alpha = 0.1, p.beta = 5, p.gamma = 0.8, p.eps_r = 0.007, p.eps_c = {0.007, 0.007};
  p.eta_m = 0.166, p.eta_dot_M = 1.94, p.Psi_M = 10, p.Gamma_m = 1, p.Gamma_M = 1.2, p.er_floor = 1e-9;
  const double alpha = controllers::alpha(p);
  const std::vector<double> v = samples();
  int branches[3] = {0, 0, 0};
  for (bool ideal : {false, true})
    for (std::size_t k = 0; k + N <= v.size(); k += N) {
      std::array<double, N> er, yd, eta0, eta1, ed;
      for (std::size_t i = 0; i < N; ++i) {
        er[i] = 0.1 * v[k + i], yd[i] = 0.3 * v[(k + i + 5) % v.size()];
        eta0[i] = 0.2 + 0.05 * v[(k + i + 7) % v.size()], eta1[i] = 0.2 - 0.05 * v[(k + i + 11) % v.size()];
        ed[i] = v[(k + i + 13) % v.size()];
      }
      const auto lane_out = controllers::constrained_law<B>(p, alpha, ideal, from(er), from(yd), {from(eta0), from(eta1)},
                                                            {from(ed), from(ed)});
      const auto u = lanes(lane_out.u), sr = lanes(lane_out.sigma_r);
      for (std::size_t i = 0; i < N; ++i) {
        const auto d = controllers::constrained_law<double>(p, alpha, ideal, er[i], yd[i], {eta0[i], eta1[i]}, {ed[i], ed[i]});
        EXPECT_NEAR(u[i], d.u, 1e-13 * (1 + std::abs(d.u))) << er[i] << " " << yd[i];
        EXPECT_NEAR(sr[i], d.sigma_r, 1e-13 * (1 + std::abs(d.sigma_r)));
        ++branches[d.sigma_c[1] > 0 ? 2 : d.sigma_c[0] > 0 ? 1 : 0];
      }
    }
  for (int b : branches) EXPECT_GT(b, 20);   // every branch of Algorithms 2 and 3 was compared
}
