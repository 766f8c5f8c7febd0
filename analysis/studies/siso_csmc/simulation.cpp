#include "analysis/studies/siso_csmc/simulation.hpp"

#include <cmath>
#include <tuple>

#include "analysis/common/command_output.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "core/errors.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "plants/siso_rd2.hpp"

namespace smcv::analysis {

SisoChecks siso_checks(const SisoScenario& s) {
  SisoChecks c;
  c.bounds = proofs_check::theorem14(siso_problem(s));
  c.assumed = {s.params.Psi_M, s.params.Gamma_m, s.params.Gamma_M};
  c.bound = s.bound;
  const JointTolerances t = channel_tolerances(s.params, s.bound, c.bounds, s.dt);   // as the robot's joints
  c.constraint = t.constraint, c.sigma_domain = t.sigma_domain, c.er = t.er;
  return c;
}

// The claims' hypotheses (Theorems 8-14, Corollary 15) and the dt checks, before any run.
SisoChecks checked_siso(const SisoScenario& s, bool accept_coarse_dt) {
  SisoChecks c = siso_checks(s);
  require_hypotheses(c.bounds.hypotheses);
  if (!c.bounds.in_domain_of_attraction)
    throw core::InvalidParameter(fmt::format("initial: the box er in [{:g}, {:g}], y' in [{:g}, {:g}] leaves -l(er) <= y' <= l(er) "
                                             "(Corollary 15, (5.146))", s.initial.er_lo, s.initial.er_hi, s.initial.ydot_lo,
                                             s.initial.ydot_hi));
  std::vector<std::string> coarse;
  for (const auto& [name, unit, t] : {std::tuple{"constraints (5.31)-(5.32)", "y/s", &c.constraint},
                                      std::tuple{"sigma_r domain (5.95)", "y/s", &c.sigma_domain},
                                      std::tuple{"|er| <= er_M (5.118)", "y", &c.er}})
    if (!t->meaningful()) coarse.push_back(coarse_line(name, unit, *t));
  require_meaningful(coarse, "simulation.dt", s.dt, accept_coarse_dt);
  return c;
}

SisoDisturbance draw_disturbance(const SisoScenario& s, core::Rng& rng) {
  SisoDisturbance d;
  d.hold_steps = s.hold_steps;
  const long long levels = (s.steps + s.hold_steps - 1) / s.hold_steps + 1;
  const bool at_bounds = core::uniform(rng, 0, 1) < 0.5;
  for (long long k = 0; k < levels; ++k) {
    const double a = core::uniform(rng, 0, 1), b = core::uniform(rng, 0, 1);
    if (at_bounds) {
      d.psi.push_back(a < 0.5 ? -s.plant.Psi_M : s.plant.Psi_M);
      d.gamma.push_back(b < 0.5 ? s.plant.Gamma_m : s.plant.Gamma_M);
    } else {
      d.psi.push_back(s.plant.Psi_M * (2 * a - 1));
      d.gamma.push_back(s.plant.Gamma_m + b * (s.plant.Gamma_M - s.plant.Gamma_m));
    }
  }
  return d;
}

core::Vec2 siso_field(const core::Vec2& x, const SisoHeld& h) {
  return {-x(1), plants::siso_acceleration(h.psi, h.gamma, h.u)};
}

double siso_input(controllers::Csmc& ctrl, const SisoScenario& s, const core::Vec2& x) {
  const double l = s.bound.value(x(0)), l_dot = s.bound.rate(x(0), x(1));
  return ctrl.step({x(0), x(1), {l - s.params.eps_c[0], l - s.params.eps_c[1]}, {l_dot, l_dot}});
}

SisoRun simulate_siso(const SisoScenario& s, const SisoChecks& c, const SisoStart& start, const SisoDisturbance& d,
                      bool trace) {
  controllers::Csmc ctrl(s.params, s.ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical);
  const auto& jb = c.bounds;
  Worst constraint, sigma_domain, er_domain;
  SisoRun r;
  if (trace) r.er.reserve(s.steps + 1), r.ydot.reserve(s.steps + 1), r.sigma_r.reserve(s.steps + 1);
  // The state (er, y_r'); held over each interval: the input and the drawn Psi and Gamma.
  auto control = [&](long k, double, const core::Vec2& x) -> Sample<SisoHeld, core::Vec2> {
    const SisoHeld h{siso_input(ctrl, s, x), d.psi_at(k), d.gamma_at(k)};
    return {h, siso_field(x, h)};
  };
  auto observe = [&](long k, double, const core::Vec2& x, const Sample<SisoHeld, core::Vec2>& held) {
    const double t = static_cast<double>(k) * s.dt;   // the instants as the scenario counts them, k dt
    const double er = x(0), yd = x(1), sigma = ctrl.state().sigma_r;
    constraint.update(c.bound.value(er), std::abs(yd), t, c.constraint);                      // Theorem 8, (5.31)-(5.32)
    if (t >= jb.tau1.hi) sigma_domain.update(jb.sigma_r_domain, std::abs(sigma), t, c.sigma_domain);   // Theorem 12, (5.95)
    if (t >= jb.tf.hi) er_domain.update(jb.er_M.hi, std::abs(er), t, c.er);                   // Theorem 14, (5.118)
    if (trace) r.er.push_back(er), r.ydot.push_back(yd), r.sigma_r.push_back(sigma);
    if (k == s.steps) return;   // the last instant is observed, not integrated
    const double psi = held.input.psi, gamma = held.input.gamma;
    if (r.assumptions_hold && (std::abs(psi) > c.assumed.Psi_M || gamma < c.assumed.Gamma_m || gamma > c.assumed.Gamma_M)) {
      r.assumptions_hold = false;
      r.assumption_detail = fmt::format("(5.34): Psi = {:.4g}, Gamma = {:.4g} at t = {:.4g} outside |Psi| <= {:g}, "
                                        "Gamma in [{:g}, {:g}]", psi, gamma, t, c.assumed.Psi_M, c.assumed.Gamma_m, c.assumed.Gamma_M);
    }
  };
  core::Vec2 x{start.er, start.ydot};
  double t = 0;
  run_sampled(x, t, {s.dt, Integration::kEuler, static_cast<long>(s.steps)}, control, siso_field, observe,
              [](long, double, const core::Vec2&) { return false; });
  const bool start_inside = start.er >= s.initial.er_lo && start.er <= s.initial.er_hi &&
                            start.ydot >= s.initial.ydot_lo && start.ydot <= s.initial.ydot_hi;
  if (!start_inside && r.assumptions_hold) {
    r.assumptions_hold = false;
    r.assumption_detail = fmt::format("(5.146): the start ({:.6g}, {:.6g}) is outside the initial box", start.er, start.ydot);
  }
  r.verdicts = {verdict("constraints (5.31)-(5.32)", "y/s", constraint, r.assumptions_hold, r.assumption_detail),
                verdict("sigma_r domain (5.95)", "y/s", sigma_domain, r.assumptions_hold, r.assumption_detail),
                verdict("|er| <= er_M (5.118)", "y", er_domain, r.assumptions_hold, r.assumption_detail)};
  r.passed = r.assumptions_hold;
  for (const auto& v : r.verdicts) r.passed &= v.outcome != core::Outcome::kViolated;
  return r;
}

}  // namespace smcv::analysis
