#include "proofs_check/model_free/cm_smc_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "proofs_check/model_free/cstr_sliding_dynamics.hpp"

namespace smcv::proofs_check {

ReturnTimeBound return_time_bound(const ReturnTimeInput& in) {
  ReturnTimeBound b;
  const double layer = in.psi - in.delta, start = in.sigma1 + in.delta;
  const double rate = in.kappa * in.psi;                       // k' >= kappa psi outside the layer
  const double k1 = std::max(0.0, in.k1 - rate * in.h);        // the held gain's lag
  const double gamma = in.m_m * in.u_max - in.v_M;             // the slope once the gain has reached u_max
  if (!(gamma > 0) || !(layer > 0)) return b;
  b.exists = true;
  const double excess = start - layer;
  if (excess <= 0) return {true, in.h, start, in.k1 + in.kappa * start * in.h};
  const double a = 0.5 * in.m_m * rate;                        // S(tau) = start - beta tau - a tau^2 (phase 1)
  const double beta = in.m_m * std::min(k1, in.u_max) - in.v_M;
  const double tau_sat = std::max(0.0, (in.u_max - k1) / rate);
  auto S1 = [&](double tau) { return start - beta * tau - a * tau * tau; };
  // Phase 1: the first root of a tau^2 + beta tau - excess = 0 (positive: excess > 0, a > 0).
  const double disc = beta * beta + 4 * a * excess;
  const double root = beta >= 0 ? 2 * excess / (beta + std::sqrt(disc)) : (-beta + std::sqrt(disc)) / (2 * a);
  const double T = root <= tau_sat ? root : tau_sat + (S1(tau_sat) - layer) / gamma;   // phase 2: slope -gamma
  const double vertex = beta < 0 ? -beta / (2 * a) : 0.0;     // S's maximum in phase 1
  b.sigma_peak = S1(std::min({vertex, tau_sat, T}));
  b.T = T + in.h;
  // k' = kappa |sigma_est| <= kappa (sigma_peak + delta) over the excursion and its last step.
  b.gain_peak = in.k1 + in.kappa * (b.sigma_peak + in.delta) * b.T;
  return b;
}

std::vector<core::Hypothesis> check(const CstrBox& b) {
  const bool finite = std::isfinite(b.x1_lo) && std::isfinite(b.x1_hi) && std::isfinite(b.x2_lo) && std::isfinite(b.x2_hi);
  return {{"0 < x1_lo < x1_hi", "(4.93)", finite && 0 < b.x1_lo && b.x1_lo < b.x1_hi,
           fmt::format("x1 in [{}, {}] mol/l", b.x1_lo, b.x1_hi)},
          {"0 < x2_lo < x2_hi", "(4.93)", finite && 0 < b.x2_lo && b.x2_lo < b.x2_hi,
           fmt::format("x2 in [{}, {}] K", b.x2_lo, b.x2_hi)}};
}

CstrSlidingBounds cstr_sliding_bounds(const plants::CstrParams& p, const CstrBox& box, double lambda, double u_max,
                                      int n, double per_minute) {
  CstrSlidingBounds r;
  r.cells = n * n;
  double v_hi = 0, m_lo = std::numeric_limits<double>::infinity(), m_hi = 0, z_hi = 0;
  double v_grid = 0, m_grid_lo = std::numeric_limits<double>::infinity(), m_grid_hi = 0, z_grid = 0;
  bool positive = true, rank = true;
  auto at = [](double lo, double hi, int i, int n) { return lo + (hi - lo) * i / n; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Interval x1(at(box.x1_lo, box.x1_hi, i, n), i + 1 == n ? box.x1_hi : at(box.x1_lo, box.x1_hi, i + 1, n));
      const Interval x2(at(box.x2_lo, box.x2_hi, j, n), j + 1 == n ? box.x2_hi : at(box.x2_lo, box.x2_hi, j + 1, n));
      const auto s = cstr_sliding(p, x1, x2, lambda, per_minute);
      v_hi = std::max({v_hi, std::abs(s.v.lower()), std::abs(s.v.upper())});
      r.v_sup = i + j == 0 ? s.v.upper() : std::max(r.v_sup, s.v.upper());
      r.v_inf = i + j == 0 ? s.v.lower() : std::min(r.v_inf, s.v.lower());
      m_lo = std::min(m_lo, s.m.lower());
      m_hi = std::max(m_hi, s.m.upper());
      const Interval zdd = abs(s.z_dd_free) + abs(s.m) * Interval(u_max);   // |z''| <= |L^2 h| + |m| u_max
      z_hi = std::max(z_hi, zdd.upper());
      const Interval f1 = s.f1, f2 = s.f2 + plants::cstr_input_gain(p)(1) * Interval(-u_max, u_max);   // (4.76)
      r.x1_rate_M = std::max({r.x1_rate_M, std::abs(f1.lower()), std::abs(f1.upper())});
      r.x2_rate_M = std::max({r.x2_rate_M, std::abs(f2.lower()), std::abs(f2.upper())});
      positive &= s.m.lower() > 0;
      rank &= s.dphi2_dx2.upper() < 0 || s.dphi2_dx2.lower() > 0;
      for (double a : {x1.lower(), x1.upper()})
        for (double c : {x2.lower(), x2.upper()}) {
          const auto g = cstr_sliding(p, a, c, lambda, per_minute);
          v_grid = std::max(v_grid, std::abs(g.v));
          m_grid_lo = std::min(m_grid_lo, g.m);
          m_grid_hi = std::max(m_grid_hi, g.m);
          z_grid = std::max(z_grid, std::abs(g.z_dd_free) + std::abs(g.m) * u_max);
        }
    }
  r.v_M = {v_grid, v_grid, v_hi};
  r.m_m = {m_grid_lo, m_lo, m_grid_lo};
  r.m_M = {m_grid_hi, m_grid_hi, m_hi};
  r.z_dd_M = {z_grid, z_grid, z_hi};
  r.m_positive = positive;
  r.full_rank = rank;
  return r;
}

ExcursionCertificate certify_excursion(const plants::CstrParams& p, double x1, double x2, double sigma_sign,
                                       ReturnTimeInput in, double lambda, double scale, double per_minute, double r1,
                                       double r2, int n) {
  ExcursionCertificate first;
  for (int attempt = 0; attempt < 3; ++attempt, r1 *= 0.5, r2 *= 0.5) {   // radii r, r/2, r/4
    ExcursionCertificate c;
    c.box = {std::max(x1 - r1, 1e-9), x1 + r1, std::max(x2 - r2, 1.0), x2 + r2};
    const auto b = cstr_sliding_bounds(p, c.box, lambda, in.u_max, n, per_minute);
    in.v_M = c.v_M = std::max(0.0, sigma_sign > 0 ? b.v_sup : -b.v_inf) * scale;
    in.m_m = c.m_m = b.m_m.lo * scale;
    in.delta = 0.5 * in.h * b.z_dd_M.hi * scale;   // the backward difference's error on this box
    c.bound = return_time_bound(in);
    const double T_min = c.bound.T / per_minute;
    if (!b.m_positive || !b.full_rank) {
      c.why = "m > 0 (4.87) or (4.93) not certified on the box";
    } else if (!c.bound.exists) {
      c.why = fmt::format("m_m u_max = {:.4g} <= v_M = {:.4g} on the box +-({:.3g} mol/l, {:.3g} K) (4.73)",
                          c.m_m * in.u_max, c.v_M, r1, r2);
    } else {
      c.certified = true;
      c.invariant = b.x1_rate_M * T_min <= r1 && b.x2_rate_M * T_min <= r2;
      return c;
    }
    if (attempt == 0) first = c;
  }
  return first;
}

}  // namespace smcv::proofs_check
