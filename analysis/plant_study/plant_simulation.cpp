#include "analysis/plant_study/plant_simulation.hpp"

#include <cmath>

#include <Eigen/Core>
#include <fmt/format.h>

#include "analysis/common/monitor.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

PlantSetup draw_plant_run(const PlantScenario& s, unsigned long long seed, int index) {
  core::Rng rng = core::make_rng(seed, static_cast<std::uint64_t>(index));
  PlantSetup x;
  for (const auto& r : s.start) x.x0.push_back(core::uniform(rng, r[0], r[1]));
  const bool vertex = core::uniform(rng, 0, 1) < 0.5;
  for (const auto& r : s.parameter_box)
    x.p.push_back(vertex ? (core::uniform(rng, 0, 1) < 0.5 ? r[0] : r[1]) : core::uniform(rng, r[0], r[1]));
  return x;
}

SisoRun simulate_plant(const PlantModel& m, const PlantScenario& sc, const SisoChecks& c, const PlantSetup& setup,
                       PlantTrace* trace) {
  const SisoScenario& s = sc.loop;
  const auto n = static_cast<Eigen::Index>(m.states.size());
  controllers::Csmc ctrl(s.params, s.ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical);
  const auto& jb = c.bounds;
  Worst constraint, sigma_domain, er_domain;
  SisoRun r;
  auto fail = [&](std::string why) {
    if (!r.assumptions_hold) return;
    r.assumptions_hold = false;
    r.assumption_detail = std::move(why);
  };
  for (std::size_t i = 0; i < setup.x0.size(); ++i)
    if (setup.x0[i] < sc.start[i][0] || setup.x0[i] > sc.start[i][1])
      fail(fmt::format("(5.146): the start {} = {:.6g} is outside initial.{}", m.states[i].name, setup.x0[i], m.states[i].name));
  const double* p = setup.p.data();
  auto field = [&](const Eigen::VectorXd& x, double u) {
    Eigen::VectorXd xdot(n);
    m.field(x.data(), p, u, xdot.data());
    return xdot;
  };
  plants::RelativeDegreeForm<double> f;   // at the sampling instant: the controller's and the monitors'
  auto control = [&](long, double, const Eigen::VectorXd& x) -> Sample<double, Eigen::VectorXd> {
    f = m.form(x.data(), p);
    const double u = siso_input(ctrl, s, {sc.w - f.y, f.ydot});
    return {u, field(x, u)};
  };
  auto observe = [&](long k, double, const Eigen::VectorXd& x, const Sample<double, Eigen::VectorXd>& held) {
    const double t = static_cast<double>(k) * s.dt;
    const double er = sc.w - f.y, yd = f.ydot, sigma = ctrl.state().sigma_r;
    constraint.update(c.bound.value(er), std::abs(yd), t, c.constraint);                                  // Theorem 8, (5.31)-(5.32)
    if (t >= jb.tau1.hi) sigma_domain.update(jb.sigma_r_domain, std::abs(sigma), t, c.sigma_domain);     // Theorem 12, (5.95)
    if (t >= jb.tf.hi) er_domain.update(jb.er_M.hi, std::abs(er), t, c.er);                              // Theorem 14, (5.118)
    if (trace) {
      trace->t.push_back(t), trace->y.push_back(f.y), trace->ydot.push_back(yd), trace->u.push_back(held.input);
      trace->sigma_r.push_back(sigma), trace->l.push_back(c.bound.value(er));
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& v = m.states[static_cast<std::size_t>(i)];
      if (!(x(i) >= v.lo && x(i) <= v.hi))
        fail(fmt::format("(5.34): {} = {:.6g} {} at t = {:.4g} s left the operating box [{}, {}] where the bracket is certified",
                         v.name, x(i), v.unit, t, v.lo, v.hi));
    }
    if (k == s.steps) return;   // the last instant is observed, not integrated
    if (std::abs(f.psi) > c.assumed.Psi_M || f.gamma < c.assumed.Gamma_m || f.gamma > c.assumed.Gamma_M)
      fail(fmt::format("(5.34): Psi = {:.4g}, Gamma = {:.4g} at t = {:.4g} s outside |Psi| <= {:g}, Gamma in [{:g}, {:g}]", f.psi,
                       f.gamma, t, c.assumed.Psi_M, c.assumed.Gamma_m, c.assumed.Gamma_M));
    if (!(std::abs(held.input) <= m.input.hi))
      fail(fmt::format("the input limit: |{}| = {:.6g} {} at t = {:.4g} s exceeds {} {}", m.input.name, std::abs(held.input),
                       m.input.unit, t, m.input.hi, m.input.unit));
  };
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(setup.x0.data(), n);
  double t = 0;
  run_sampled(x, t, {s.dt, Integration::kRk4, static_cast<long>(s.steps)}, control, field, observe,
              [](long, double, const Eigen::VectorXd&) { return false; });
  r.verdicts = {verdict("constraints (5.31)-(5.32)", "y/s", constraint, r.assumptions_hold, r.assumption_detail),
                verdict("sigma_r domain (5.95)", "y/s", sigma_domain, r.assumptions_hold, r.assumption_detail),
                verdict("|er| <= er_M (5.118)", "y", er_domain, r.assumptions_hold, r.assumption_detail)};
  r.passed = r.assumptions_hold;
  for (const auto& v : r.verdicts) r.passed &= v.outcome != core::Outcome::kViolated;
  return r;
}

}  // namespace smcv::analysis
