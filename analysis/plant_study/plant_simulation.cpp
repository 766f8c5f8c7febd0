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

PlantAssumptions::PlantAssumptions(const PlantModel& m, const PlantScenario& s, const PlantSetup& setup, std::string where)
    : m_(m), where_(std::move(where)) {
  for (std::size_t i = 0; i < setup.x0.size(); ++i)
    if (setup.x0[i] < s.start[i][0] || setup.x0[i] > s.start[i][1])
      fail(fmt::format("(5.146): the start {} = {:.6g} is outside initial.{}", m.states[i].name, setup.x0[i], m.states[i].name));
}

void PlantAssumptions::fail(std::string why) {
  if (!hold_) return;
  hold_ = false;
  detail_ = std::move(why);
}

void PlantAssumptions::observe(const Eigen::VectorXd& x, double u, double t, bool held) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const auto& v = m_.states[static_cast<std::size_t>(i)];
    if (!(x(i) >= v.lo && x(i) <= v.hi))
      fail(fmt::format("{} = {:.6g} {} at t = {:.4g} s left the operating box [{}, {}] where {}", v.name, x(i), v.unit, t, v.lo, v.hi,
                       where_));
  }
  if (held && !(std::abs(u) <= m_.input.hi))
    fail(fmt::format("the input limit: |{}| = {:.6g} {} at t = {:.4g} s exceeds {} {}", m_.input.name, std::abs(u), m_.input.unit, t,
                     m_.input.hi, m_.input.unit));
}

void PlantAssumptions::finish(SisoRun& r, std::vector<core::Verdict> verdicts) const {
  r.verdicts = std::move(verdicts);
  r.assumptions_hold = hold_, r.assumption_detail = detail_;
  r.passed = hold_;
  for (const auto& v : r.verdicts) r.passed &= v.outcome != core::Outcome::kViolated;
}

Eigen::VectorXd plant_field(const PlantModel& m, const double* p, const Eigen::VectorXd& x, double u) {
  Eigen::VectorXd xdot(x.size());
  m.field(x.data(), p, u, xdot.data());
  return xdot;
}

SisoRun simulate_plant(const PlantModel& m, const PlantScenario& sc, const SisoChecks& c, const PlantSetup& setup,
                       PlantTrace* trace) {
  const SisoScenario& s = sc.loop;
  controllers::Csmc ctrl(s.params, s.ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical);
  const auto& jb = c.bounds;
  Worst constraint, sigma_domain, er_domain;
  PlantAssumptions a(m, sc, setup, "the bracket of (5.34) is certified");
  const double* p = setup.p.data();
  auto field = [&](const Eigen::VectorXd& x, double u) { return plant_field(m, p, x, u); };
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
    a.observe(x, held.input, t, k != s.steps);   // the last instant is observed, not integrated
    if (k != s.steps && (std::abs(f.psi) > c.assumed.Psi_M || f.gamma < c.assumed.Gamma_m || f.gamma > c.assumed.Gamma_M))
      a.fail(fmt::format("(5.34): Psi = {:.4g}, Gamma = {:.4g} at t = {:.4g} s outside |Psi| <= {:g}, Gamma in [{:g}, {:g}]", f.psi,
                         f.gamma, t, c.assumed.Psi_M, c.assumed.Gamma_m, c.assumed.Gamma_M));
  };
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(setup.x0.data(), static_cast<Eigen::Index>(setup.x0.size()));
  double t = 0;
  run_sampled(x, t, {s.dt, Integration::kRk4, static_cast<long>(s.steps)}, control, field, observe,
              [](long, double, const Eigen::VectorXd&) { return false; });
  SisoRun r;
  a.finish(r, {verdict("constraints (5.31)-(5.32)", "y/s", constraint, a.hold(), a.detail()),
               verdict("sigma_r domain (5.95)", "y/s", sigma_domain, a.hold(), a.detail()),
               verdict("|er| <= er_M (5.118)", "y", er_domain, a.hold(), a.detail())});
  return r;
}

}  // namespace smcv::analysis
