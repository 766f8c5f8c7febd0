#include "analysis/studies/sliding_observers/input_affine_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/random.hpp"
#include "estimators/sliding_observers/input_affine_observer.hpp"
#include "numerics/interval.hpp"
#include "plants/lie_coordinates.hpp"
#include "proofs_check/plant/supremum_bracket.hpp"

namespace smcv::analysis {

namespace {

using numerics::Interval;

constexpr double kBox = 2;   // |x_i| <= kBox: where L and the relative degree are certified

template <int n>
struct ChainRun {
  std::array<double, n + 3> p{};
  std::array<double, n> x0{};
  double a = 0, w = 0;
};

template <int n>
ChainRun<n> draw(core::Rng& rng) {
  ChainRun<n> r;
  std::array<double, n + 1> c{};   // prod (s + p_i) = s^n + c_(n-1) s^(n-1) + ... + c_0
  c[0] = 1;
  for (int i = 0; i < n; ++i) {
    const double pole = core::uniform(rng, 1, 2);
    for (int j = i + 1; j > 0; --j) c[j] = c[j] * pole + c[j - 1];   // multiply by (s + pole), lowest first
    c[0] *= pole;
  }
  for (int i = 0; i < n; ++i) r.p[i] = c[i];
  r.p[n] = core::uniform(rng, 0, 0.3);
  r.p[n + 1] = core::uniform(rng, 0, 0.5);
  r.p[n + 2] = core::uniform(rng, 0.2, 0.6);
  r.a = core::uniform(rng, 0.2, 1), r.w = core::uniform(rng, 0.5, 2);
  for (auto& x : r.x0) x = core::uniform(rng, -1, 1);
  return r;
}

// The certified quantities of one run: L of (2.184) (with the attained value below it) and whether the
// relative degree is n on the box.
struct Certificates {
  double L = 0, attained = 0;
  double b_min = 0;            // certified inf b over the box
  double zero_gains_sup = 0;   // certified sup |L_g L_f^i h|, i < n - 1
  bool relative_degree = false;
};

template <int n>
Certificates certify(const ChainRun<n>& run) {
  const OutputChain<n> plant;
  std::array<Interval, n + 3> P;
  for (int i = 0; i < n + 3; ++i) P[i] = Interval(run.p[i]);
  auto state = [](const std::vector<double>& v) {
    std::array<double, n> x;
    std::copy_n(v.begin(), n, x.begin());
    return x;
  };
  auto state_box = [](const std::vector<Interval>& v) {
    std::array<Interval, n> x;
    std::copy_n(v.begin(), n, x.begin());
    return x;
  };
  proofs_check::BracketOptions o;
  o.relative_gap = 0.1;   // L within 10 % of the supremum: a looser L only slows the differentiator
  o.samples = 32;
  Certificates c;
  // L: sup |y^(n+1)| over x in the box, |u| <= a, |u'| <= a w (u = a sin(w t)).
  proofs_check::Box box{std::vector<double>(n, -kBox), std::vector<double>(n, kBox)};
  box.lo.push_back(-run.a), box.hi.push_back(run.a);
  box.lo.push_back(-run.a * run.w), box.hi.push_back(run.a * run.w);
  const proofs_check::BoxFunction rate{
      [&](const std::vector<double>& v) {
        return std::abs(plants::output_rate<n>(plant, state(v), run.p, v[n], v[n + 1]));
      },
      [&](const std::vector<Interval>& v) {
        return boost::numeric::abs(plants::output_rate<n>(plant, state_box(v), P, v[n], v[n + 1]));
      }};
  const auto L = proofs_check::supremum_bracket(rate, box, o);
  c.L = L.certified, c.attained = L.attained;
  // b > 0 and L_g L_f^i h = 0 (i < n - 1) over the state box.
  const proofs_check::Box states{std::vector<double>(n, -kBox), std::vector<double>(n, kBox)};
  const proofs_check::BoxFunction minus_b{
      [&](const std::vector<double>& v) { return -plants::input_gains<n>(plant, state(v), run.p)[n - 1]; },
      [&](const std::vector<Interval>& v) { return -plants::input_gains<n>(plant, state_box(v), P)[n - 1]; }};
  c.b_min = -proofs_check::supremum_bracket(minus_b, states, o).certified;
  for (int i = 0; i + 1 < n; ++i) {
    const proofs_check::BoxFunction gain{
        [&, i](const std::vector<double>& v) { return std::abs(plants::input_gains<n>(plant, state(v), run.p)[i]); },
        [&, i](const std::vector<Interval>& v) { return boost::numeric::abs(plants::input_gains<n>(plant, state_box(v), P)[i]); }};
    c.zero_gains_sup = std::max(c.zero_gains_sup, proofs_check::supremum_bracket(gain, states, o).certified);
  }
  // Zero to rounding: the enclosure of a structural zero is a few subnormals wide (numerics/interval.hpp
  // moves every tiny result outward).
  c.relative_degree = c.b_min > 0 && c.zero_gains_sup <= 1e-12 * c.b_min;
  return c;
}

struct RunOutcome {
  bool counted = false;   // in the box throughout, the relative degree certified
  double worst = 0;       // worst |fitted - order| / tolerance
  double lo = HUGE_VAL, hi = -HUGE_VAL;   // fitted - order, over the estimates
  bool inverse_failed = false;
  double L_over_attained = 0;   // the certified L over the attained sup (Ipopt)
  double L_over_run = 0;   // the certified L over the largest |y^(n+1)| the run reached
};

template <int n>
RunOutcome observe_run(const ChainRun<n>& run, InputAffineVariant variant) {
  RunOutcome out;
  const Certificates cert = certify<n>(run);
  out.L_over_attained = cert.L / cert.attained;
  if (!cert.relative_degree) return out;
  const OutputChain<n> plant;
  const double L = variant == InputAffineVariant::small_L ? 1e-3 * cert.L : cert.L;
  const std::vector<double> taus{2e-3, 1e-3, 5e-4, 2.5e-4};
  constexpr double t_end = 20;
  std::vector<double> x_sups;
  std::array<std::vector<double>, n + 1> z_sups;
  bool in_box = true;
  double run_rate = 0;
  for (const double tau : taus) {
    estimators::InputAffineObserver<n, OutputChain<n>, std::array<double, n + 3>> obs(plant, run.p, L);
    std::array<double, n> x = run.x0;
    std::array<double, n> centre{};
    obs.reset(plant.h(x, run.p), centre);
    auto field = [&](const std::array<double, n>& y, double t) {
      const auto f = plant.f(y, run.p), g = plant.g(y, run.p);
      std::array<double, n> dy;
      for (int i = 0; i < n; ++i) dy[i] = f[i] + g[i] * run.a * std::sin(run.w * t);
      return dy;
    };
    auto axpy = [](const std::array<double, n>& y, double s, const std::array<double, n>& k) {
      std::array<double, n> r;
      for (int i = 0; i < n; ++i) r[i] = y[i] + s * k[i];
      return r;
    };
    double x_sup = 0;
    std::array<double, n + 1> z_sup{};
    const auto steps = static_cast<long>(std::llround(t_end / tau));
    const std::array<double, n>* estimate = nullptr;   // the explicit step's estimate for this sample
    for (long k = 0; k <= steps; ++k) {
      const double t = k * tau;
      for (int i = 0; i < n; ++i) in_box = in_box && std::abs(x[i]) <= kBox;
      if (tau == taus.front()) {   // the premise as the run met it: |y^(n+1)| <= L (2.184)
        const double u = run.a * std::sin(run.w * t), u_dot = run.a * run.w * std::cos(run.w * t);
        run_rate = std::max(run_rate, std::abs(plants::output_rate<n>(plant, x, run.p, u, u_dot)));
      }
      if (estimate && t > 0.5 * t_end) {
        const auto zeta = plants::lie_coordinates<n>(plant, x, run.p);
        const auto terms = plants::companion_terms<n>(plant, x, run.p);
        const auto& z = obs.differentiator().z();
        for (int i = 0; i < n; ++i) z_sup[i] = std::max(z_sup[i], std::abs(z[i] - zeta[i]));
        z_sup[n] = std::max(z_sup[n], std::abs(z[n] - (terms.a + terms.b * run.a * std::sin(run.w * t))));
        const auto& xh = variant == InputAffineVariant::without_inverse ? obs.zeta_hat() : *estimate;
        for (int i = 0; i < n; ++i) x_sup = std::max(x_sup, std::abs(xh[i] - x[i]));
        out.inverse_failed = out.inverse_failed || !obs.converged();
      }
      if (k == steps) break;
      estimate = &obs.step(plant.h(x, run.p), tau);   // y = h(x) (2.190), sampled
      const auto k1 = field(x, t), k2 = field(axpy(x, 0.5 * tau, k1), t + 0.5 * tau);
      const auto k3 = field(axpy(x, 0.5 * tau, k2), t + 0.5 * tau), k4 = field(axpy(x, tau, k3), t + tau);
      for (int i = 0; i < n; ++i) x[i] += tau / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    x_sups.push_back(x_sup);
    for (int i = 0; i <= n; ++i) z_sups[i].push_back(z_sup[i]);
  }
  if (!in_box) return out;
  out.counted = true;
  out.L_over_run = cert.L / run_rate;
  auto fit = [&](const std::vector<double>& sups, double order) {
    const double fitted = log_slope(taus, sups), tolerance = 0.25 * std::min(1.0, order);
    out.worst = std::max(out.worst, std::isfinite(fitted) ? std::abs(fitted - order) / tolerance : 1e9);
    out.lo = std::min(out.lo, fitted - order), out.hi = std::max(out.hi, fitted - order);
  };
  fit(x_sups, 2);
  for (int i = 0; i <= n; ++i) fit(z_sups[i], n + 1 - i);
  if (out.inverse_failed) out.worst = std::max(out.worst, 1e9);
  return out;
}

}  // namespace

MethodCheck check_input_affine_observer(unsigned long long seed, int runs, InputAffineVariant variant) {
  core::Rng rng = core::make_rng(seed, 41);
  MethodCheck out{"differentiator as observer of an input-affine plant (2.189)-(2.193)",
                  "x^ = Phi^-1(z) -> x with order 2 in tau, z_i -> y^(i) with n + 1 - i", "(2.189)-(2.193)", 0, 0, 0, ""};
  int not_counted = 0, inverse_failed = 0;
  double lo = HUGE_VAL, hi = -HUGE_VAL, L_gap = 0, conservative_lo = HUGE_VAL, conservative_hi = 0;
  for (int run = 0; run < runs; ++run) {
    const RunOutcome r = run % 2 == 0 ? observe_run<2>(draw<2>(rng), variant) : observe_run<3>(draw<3>(rng), variant);
    L_gap = std::max(L_gap, r.L_over_attained);
    if (!r.counted) {
      ++not_counted;
      continue;
    }
    inverse_failed += r.inverse_failed;
    conservative_lo = std::min(conservative_lo, r.L_over_run), conservative_hi = std::max(conservative_hi, r.L_over_run);
    lo = std::min(lo, r.lo), hi = std::max(hi, r.hi);
    count(out, r.worst, 1.0, 0.0);
  }
  const char* what = variant == InputAffineVariant::small_L ? "; L x 0.001"
                     : variant == InputAffineVariant::without_inverse ? "; x^ = z (no Phi^-1)" : "";
  out.note = fmt::format("y = x1 + beta sin x1 on chains of n = 2, 3 states{}; L certified over |x_i| <= {:g} (at most {:.3g} x the "
                         "attained sup |y^(n+1)|, {:.3g} ... {:.3g} x the largest a run reached: a bound over the box); fitted - theory in "
                         "[{:.3g}, {:.3g}]; {} runs not counted (left the box or relative degree not certified), Newton's inverse failed in {}",
                         what, kBox, L_gap, conservative_lo, conservative_hi, lo, hi, not_counted, inverse_failed);
  return out;
}

}  // namespace smcv::analysis
