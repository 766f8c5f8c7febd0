#include "analysis/plant_study/plant_relay.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <fmt/format.h>

#include "analysis/common/monitor.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using numerics::Interval;

namespace {

Interval magnitude(const Interval& v) { return Interval(0.0, std::max(-v.lower(), v.upper())); }

// sup over the operating box x the parameter box of `at` (a point) and `over` (an enclosure), with the
// nominal parameters given to both.
proofs_check::SupremumBracket nominal_bracket(
    const PlantModel& m, const PlantScenario& s, const std::vector<double>& nominal,
    double (*at)(const plants::RelativeDegreeForm<double>&, const plants::RelativeDegreeForm<double>&, double),
    Interval (*over)(const plants::RelativeDegreeForm<Interval>&, const plants::RelativeDegreeForm<Interval>&, double), double lambda) {
  proofs_check::Box box;
  for (const auto& v : m.states) box.lo.push_back(v.lo), box.hi.push_back(v.hi);
  for (const auto& r : s.parameter_box) box.lo.push_back(r[0]), box.hi.push_back(r[1]);
  const std::size_t n = m.states.size();
  std::vector<Interval> pn;
  for (double v : nominal) pn.emplace_back(v);
  proofs_check::BoxFunction f;
  f.at = [&](const std::vector<double>& z) { return at(m.form(z.data(), z.data() + n), m.form(z.data(), nominal.data()), lambda); };
  f.over = [&](const std::vector<Interval>& z) {
    return over(m.enclosure(z.data(), z.data() + n), m.enclosure(z.data(), pn.data()), lambda);
  };
  proofs_check::BracketOptions o;
  o.seed = s.loop.seed;
  return proofs_check::supremum_bracket(f, box, o);
}

}  // namespace

RelayDesign relay_design(const PlantModel& m, const PlantScenario& s) {
  if (!s.relay) throw core::InvalidParameter(fmt::format("{}: no relay section", s.loop.name));
  RelayDesign d;
  d.lambda = s.relay->lambda, d.mu = s.relay->mu, d.dt = s.loop.dt;
  for (const auto& v : m.parameters) d.nominal.push_back(v.nominal);
  using F = plants::RelativeDegreeForm<double>;
  using I = plants::RelativeDegreeForm<Interval>;
  d.a_M = nominal_bracket(m, s, d.nominal, [](const F& t, const F& n, double) { return std::abs(t.psi - n.psi); },
                          [](const I& t, const I& n, double) { return magnitude(t.psi - n.psi); }, d.lambda);
  d.D = nominal_bracket(m, s, d.nominal, [](const F& t, const F& n, double) { return std::abs(t.gamma / n.gamma - 1); },
                        [](const I& t, const I& n, double) { return magnitude(t.gamma / n.gamma - Interval(1.0)); }, d.lambda);
  d.V = nominal_bracket(m, s, d.nominal, [](const F& t, const F& n, double l) { return std::abs(n.psi + l * t.ydot); },
                        [](const I& t, const I& n, double l) { return magnitude(n.psi + Interval(l) * t.ydot); }, d.lambda);
  const double D = d.D.certified;
  d.hypotheses.push_back({"D = sup |Gamma / Gamma~ - 1| < 1", "(2.87)", D < 1,
                          fmt::format("D <= {:.6g} on the operating box x the parameter box", D)});
  if (D < 1) {
    d.k_M = (d.a_M.certified + D * d.V.certified + d.mu / std::numbers::sqrt2) / (1 - D);   // (2.96)-(2.97), m = 1
    d.S = d.a_M.certified + D * d.V.certified + (1 + D) * d.k_M;
    d.band = 2 * d.dt * d.S;
    const auto er = error_range(m, s.w, s.parameter_box);
    d.E = std::max(std::abs(er[0]), std::abs(er[1]));
    d.settle_s = std::max(0.0, std::log(d.E * d.lambda / d.band) / d.lambda);
  }
  const double horizon = static_cast<double>(s.loop.steps) * s.loop.dt;
  d.hypotheses.push_back({"the horizon reaches the convergence claim", "(2.84), (2.77)", D < 1 && horizon > d.settle_s,
                          fmt::format("simulation.steps x dt = {:.4g} s, the settling time ln(E lambda / (2 dt S)) / lambda = {:.4g} s",
                                      horizon, d.settle_s)});
  return d;
}

RelayDesign weakened_relay(const RelayDesign& d, double factor) {
  RelayDesign w = d;
  w.a_M.certified *= factor, w.D.certified *= factor, w.mu *= factor;
  return w;
}

SisoRun simulate_relay(const PlantModel& m, const PlantScenario& sc, const RelayDesign& law, const RelayDesign& d, const PlantSetup& setup,
                       PlantTrace* trace) {
  const SisoScenario& s = sc.loop;
  controllers::MimoRelayParams rp{Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Constant(1, 1, law.D.certified),
                                  Eigen::VectorXd::Constant(1, law.a_M.certified), Eigen::VectorXd::Constant(1, law.mu),
                                  numerics::Discretization::explicit_euler, s.dt};
  controllers::MimoRelaySmc relay(rp);
  PlantAssumptions a(m, sc, setup, "a_M and D of (2.85)-(2.87) are certified");
  const double* p = setup.p.data();
  Eigen::VectorXd sigma_v(1), a_v(1), rho_v(1);
  plants::RelativeDegreeForm<double> f;
  double sigma = 0;
  auto field = [&](const Eigen::VectorXd& x, double u) { return plant_field(m, p, x, u); };
  auto control = [&](long, double, const Eigen::VectorXd& x) -> Sample<double, Eigen::VectorXd> {
    f = m.form(x.data(), p);
    const auto nom = m.form(x.data(), d.nominal.data());
    sigma = f.ydot + law.lambda * (f.y - sc.w);   // (2.77), e = y_r - w (2.78)
    sigma_v(0) = sigma, a_v(0) = nom.psi, rho_v(0) = law.lambda * f.ydot;
    const double u = relay.step(sigma_v, a_v, rho_v)(0) / nom.gamma;   // (2.89) on v = Gamma~ u
    return {u, field(x, u)};
  };
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(setup.x0.data(), static_cast<Eigen::Index>(setup.x0.size()));
  const plants::RelativeDegreeForm<double> f0 = m.form(x.data(), p);
  const double t_r = controllers::relay_reaching_time_bound(f0.ydot + d.lambda * (f0.y - sc.w), d.mu);   // (2.84)
  const Tolerance reach_tol{d.dt, t_r + d.dt, "dt (the first sample after the crossing)"};
  const Tolerance none{0, d.band, "none: the bound is the sampled one"};
  Worst reaching, sliding, converged;
  double reached = -1;
  const double t_converge = t_r + 2 * d.dt + d.settle_s;
  auto observe = [&](long k, double, const Eigen::VectorXd& xs, const Sample<double, Eigen::VectorXd>& held) {
    const double t = static_cast<double>(k) * s.dt;
    if (reached < 0 && std::abs(sigma) <= d.band) {
      reached = t;
      reaching.update(t_r, t, t, reach_tol);                                          // (2.84)
    }
    if (reached >= 0 && t > reached) sliding.update(d.band, std::abs(sigma), t, none);   // (2.80), sampled, after the entry sample
    if (t >= t_converge) converged.update(2 * d.band / d.lambda, std::abs(f.y - sc.w), t, none);   // (2.77)
    if (trace) {
      trace->t.push_back(t), trace->y.push_back(f.y), trace->ydot.push_back(f.ydot), trace->u.push_back(held.input);
      trace->sigma_r.push_back(sigma), trace->l.push_back(d.band);
    }
    a.observe(xs, held.input, t, k != s.steps);   // the last instant is observed, not integrated
  };
  double t = 0;
  run_sampled(x, t, {s.dt, Integration::kRk4, static_cast<long>(s.steps)}, control, field, observe,
              [](long, double, const Eigen::VectorXd&) { return false; });
  const double horizon = static_cast<double>(s.steps) * s.dt;
  if (reached < 0 && horizon > t_r + d.dt) reaching.update(t_r, horizon, horizon, reach_tol);   // never reached: exceeded
  SisoRun r;
  a.finish(r, {verdict("sigma reaches the band by (2.84)", "s", reaching, a.hold(), a.detail()),
               verdict("|sigma| <= 2 dt S after reaching (2.80)", "y/s", sliding, a.hold(), a.detail()),
               verdict("|e| <= 4 dt S / lambda after settling (2.77)", "y", converged, a.hold(), a.detail())});
  return r;
}

}  // namespace smcv::analysis
