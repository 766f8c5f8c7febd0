#include "proofs_check/safety/safety_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

#include <fmt/format.h>

#include "proofs_check/common/certified.hpp"
#include "proofs_check/common/terminal_root.hpp"

namespace smcv::proofs_check {

using core::Certified;
using core::Hypothesis;

namespace {

Interval enc(const Certified& c) { return Interval(c.lo, c.hi); }

Certified max_of(const Certified& a, const Certified& b) {
  return {std::max(a.value, b.value), std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}

// (5.260) divided by Omega^2 over a box: u_j = q_j' / Omega, a = alpha2, c = cos q2.
struct SpeedBox {
  Interval q2, u1, u2, a;
  double upper = 0;
  bool operator<(const SpeedBox& o) const { return upper < o.upper; }
};

Interval speed_sq(double d1, const Interval& q2, const Interval& u1, const Interval& u2,
                  const Interval& a) {
  const Interval s = u1 + u2;
  return Interval(d1 * d1) * boost::numeric::square(u1) + boost::numeric::square(a) * boost::numeric::square(s) +
         Interval(2.0 * d1) * a * u1 * s * cos_enc(q2);
}

}  // namespace

PointSpeedBracket point_speed_bracket(double d1, double d2, double rel_tol) {
  PointSpeedBracket out;
  out.claimed = d1 + 2 * d2;
  // Attained: the end effector with q1' = q2' = Omega and q2 = 0 (the arm stretched).
  out.lower = down(std::sqrt(speed_sq(d1, Interval(0.0), Interval(1.0), Interval(1.0), Interval(d2)).lower()), 1);
  // Link 1 points (5.255) move at alpha1 |q1'| <= d1 Omega, the alpha2 = 0 end of link 2.
  std::priority_queue<SpeedBox> queue;
  auto push = [&](SpeedBox b) {
    b.upper = speed_sq(d1, b.q2, b.u1, b.u2, b.a).upper();
    queue.push(b);
    ++out.boxes;
  };
  push({Interval(-std::numbers::pi, std::numbers::pi), Interval(-1.0, 1.0), Interval(-1.0, 1.0),
        Interval(0.0, d2), 0});
  constexpr int kMaxBoxes = 4'000'000;
  while (true) {
    const SpeedBox top = queue.top();
    const double upper = up(std::sqrt(top.upper), 1);   // sqrt rounds to nearest: one ulp up
    if (upper - out.lower <= rel_tol * out.claimed || out.boxes >= kMaxBoxes) {
      out.upper = upper;
      break;
    }
    queue.pop();
    // Split the widest side, widths relative to the initial box.
    const double w[4] = {width(top.q2) / (2 * std::numbers::pi), width(top.u1) / 2, width(top.u2) / 2,
                         width(top.a) / d2};
    const int k = static_cast<int>(std::max_element(w, w + 4) - w);
    SpeedBox lo = top, hi = top;
    auto halve = [](const Interval& x, Interval& l, Interval& h) {
      const double m = median(x);
      l = Interval(x.lower(), m);
      h = Interval(m, x.upper());
    };
    if (k == 0) halve(top.q2, lo.q2, hi.q2);
    if (k == 1) halve(top.u1, lo.u1, hi.u1);
    if (k == 2) halve(top.u2, lo.u2, hi.u2);
    if (k == 3) halve(top.a, lo.a, hi.a);
    push(lo);
    push(hi);
  }
  return out;
}

std::vector<Hypothesis> check(const SafetyProblem& pr) {
  std::vector<Hypothesis> out = controllers::check(pr.graph());
  auto add = [&](const char* name, const char* rule, const char* eq, double v, bool holds, const char* unit) {
    out.push_back({fmt::format("{} {}", name, rule), eq, std::isfinite(v) && holds, fmt::format("{} = {} {}", name, v, unit)});
  };
  add("d1", "> 0", "Table 5.1", pr.d1, pr.d1 > 0, "m");
  add("d2", "> 0", "Table 5.1", pr.d2, pr.d2 > 0, "m");
  add("b", "> 0", "(5.197)", pr.b, pr.b > 0, "m");
  add("r_o", "> 0", "(5.194)", pr.ro, pr.ro > 0, "m");
  add("v_oc,M", ">= 0", "(5.196)", pr.v_max, pr.v_max >= 0, "m/s");
  return out;
}

SafetyBounds theorem20(const SafetyProblem& pr) {
  SafetyBounds r;
  auto add = [&](std::string id, const char* eq, bool holds, std::string detail) {
    r.hypotheses.push_back(Hypothesis{std::move(id), eq, holds, std::move(detail)});
  };
  const controllers::ContourGraph g = pr.graph();
  r.hypotheses = check(pr);
  if (!core::all_hold(r.hypotheses)) return r;
  r.eta_dot_bound = g.m * pr.v_max;   // (5.218): |d l / dt| <= m |p_oc'| <= m v_oc,M
  add("|q'(t0)| <= l_low, so sigma_ci,j(t0) <= eps_ci,j", "(5.222), (5.227)", pr.qdot0_max <= g.l_low,
      fmt::format("max |q_j'(t0)| = {} rad/s, l_ci,j(t0) >= l_low = {} rad/s", pr.qdot0_max, g.l_low));
  for (int j = 0; j < 2; ++j) {
    const auto& p = pr.joints[j];
    for (auto h : controllers::check(p)) {
      h.id = fmt::format("joint {}: {}", j + 1, h.id);
      r.hypotheses.push_back(h);
    }
    add(fmt::format("joint {}: m v_oc,M < eta_dot_M", j + 1), "(5.220)", r.eta_dot_bound < p.eta_dot_M,
        fmt::format("m v_oc,M = {} * {} = {}, eta_dot_M = {}", g.m, pr.v_max, r.eta_dot_bound, p.eta_dot_M));
    add(fmt::format("joint {}: 0 < eta_m < l_low - eps_c", j + 1), "(5.221)",
        p.eta_m > 0 && p.eta_m < g.l_low - controllers::eps_c_max(p),
        fmt::format("eta_m = {}, l_low - eps_c = {}", p.eta_m, g.l_low - controllers::eps_c_max(p)));
    add(fmt::format("joint {}: 0 < mu_e <= eta_m sqrt2", j + 1), "(5.230)",
        pr.mu_e[j] > 0 && pr.mu_e[j] <= p.eta_m * std::numbers::sqrt2,
        fmt::format("mu_e = {}, eta_m sqrt2 = {}", pr.mu_e[j], p.eta_m * std::numbers::sqrt2));
  }
  // Whether the speed inequality the proof rests on holds is certified independently of b.
  r.point_speed = point_speed_bracket(pr.d1, pr.d2);
  add("v_r <= (d1 + 2 d2) Omega over all q2, |q_j'| <= Omega", "(5.262)-(5.264)",
      r.point_speed.upper <= r.point_speed.claimed * (1 + 1e-9),
      fmt::format("sup v_r / Omega in [{:.12g}, {:.12g}] ({} boxes), claimed d1 + 2 d2 = {}",
                  r.point_speed.lower, r.point_speed.upper, r.point_speed.boxes, r.point_speed.claimed));
  if (!core::all_hold(r.hypotheses)) return r;

  const Interval sqrt2 = sqrt2_enc();
  const Interval l_low(g.l_low);
  Certified tau1_max{0, 0, 0}, tau2_max{0, 0, 0}, tau_sum{0, 0, 0};
  for (int j = 0; j < 2; ++j) {
    const auto& p = pr.joints[j];
    auto& jb = r.joints[j];
    const Interval alpha = Interval(p.eta_dot_M) / Interval(p.eta_m) + Interval(p.mu_alpha);   // (5.41)
    const Interval eps_cM(controllers::eps_c_max(p));                                          // (5.231)
    const Interval domain = Interval(p.eps_r) + eps_cM;
    const Interval mu_e(pr.mu_e[j]);
    const Interval rho = min(Interval(p.mu_r) / sqrt2, Interval(p.mu_alpha) * Interval(p.eta_m));
    jb.rho = certified("rho (5.97)", std::min(p.mu_r / std::numbers::sqrt2, p.mu_alpha * p.eta_m), rho);
    jb.sigma_r_domain = p.eps_r + controllers::eps_c_max(p);
    const Interval tau1 = max(Interval(0.0), (l_low - domain) / rho);                           // (5.233)
    jb.tau1 = certified("tau1 (5.233)", std::max(0.0, (g.l_low - p.eps_r - controllers::eps_c_max(p)) / jb.rho.value), tau1);
    jb.er_M_star = solve_terminal_equation(alpha, p.beta, p.gamma, domain + l_low, pr.certify);      // (5.235)
    jb.er_M = solve_terminal_equation(alpha, p.beta, p.gamma, domain + mu_e / sqrt2, pr.certify);   // (5.236)
    const Interval tau2 = (enc(jb.er_M_star) - enc(jb.er_M)) * sqrt2 / mu_e;                         // (5.234)
    jb.tau2 = certified("tau2 (5.234)", (jb.er_M_star.value - jb.er_M.value) * std::numbers::sqrt2 / pr.mu_e[j], tau2);
    jb.qdot_M = certified("q'_M (5.230)", 2 * p.eps_r + 2 * controllers::eps_c_max(p) + pr.mu_e[j] / std::numbers::sqrt2,
                          Interval(2.0) * domain + mu_e / sqrt2);                                     // (5.230)
    tau1_max = max_of(tau1_max, jb.tau1);
    tau2_max = max_of(tau2_max, jb.tau2);
    const Interval sum = enc(jb.tau1) + enc(jb.tau2);
    tau_sum = max_of(tau_sum, certified("tau1 + tau2 (5.244)", jb.tau1.value + jb.tau2.value, sum));
    r.er_M = max_of(r.er_M, jb.er_M);
    r.qdot_M = max_of(r.qdot_M, jb.qdot_M);
  }
  const double reach = pr.d1 + 2 * pr.d2;
  const Interval reach_enc = Interval(pr.d1) + Interval(2.0) * Interval(pr.d2);
  r.v_collision = certified("speed at collision (5.229)", r.qdot_M.value * reach, enc(r.qdot_M) * reach_enc);                  // (5.229)
  r.tau = certified("tau (5.232)", tau1_max.value + tau2_max.value, enc(tau1_max) + enc(tau2_max));             // (5.232)
  r.tau_proof = tau_sum;                                                                           // (5.244)
  auto b_for = [&](const Certified& tau) {                                                         // (5.228)
    return certified("required b (5.228)", (pr.v_max + g.l_low * reach) * tau.value + pr.ro,
                     (Interval(pr.v_max) + l_low * reach_enc) * enc(tau) + Interval(pr.ro));
  };
  r.b_required = b_for(r.tau);
  r.b_required_proof = b_for(r.tau_proof);
  r.b_sufficient = pr.b >= r.b_required.hi;
  add("b >= (v_oc,M + l_low (d1 + 2 d2)) tau + r_o", "(5.228)", r.b_sufficient,
      fmt::format("safety.b_m = {} m must be >= {:.6g} m (certified <= {:.6g}) with tau = {:.6g} s of (5.232)",
                  pr.b, r.b_required.value, r.b_required.hi, r.tau.value));
  // The largest v_oc,M this b admits: (5.228) solved for v_oc,M, and (5.220) (strict).
  const double from_b = (pr.b - pr.ro) / r.tau.hi - g.l_low * reach;
  double from_rate = std::min(pr.joints[0].eta_dot_M, pr.joints[1].eta_dot_M) / g.m;
  r.v_max_admissible = std::min(from_b, std::nextafter(from_rate, 0.0));
  r.v_max_binding = from_b <= from_rate ? "(5.228)" : "(5.220), strict";
  return r;
}

}  // namespace smcv::proofs_check
