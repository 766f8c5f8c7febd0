#include "analysis/studies/siso_csmc/falsify.hpp"

#include <cmath>

#include <fmt/format.h>

namespace smcv::analysis {

int siso_dimensions(const SisoScenario& s) { return 2 + 2 * s.segments; }

SisoSetup siso_setup_at(const SisoScenario& s, const std::vector<double>& u) {
  auto in = [](double lo, double hi, double x) { return lo + x * (hi - lo); };
  SisoSetup r;
  r.start = {in(s.initial.er_lo, s.initial.er_hi, u[0]), in(s.initial.ydot_lo, s.initial.ydot_hi, u[1])};
  r.disturbance.hold_steps = static_cast<int>((s.steps + s.segments - 1) / s.segments);
  for (int k = 0; k < s.segments; ++k) {
    r.disturbance.psi.push_back(in(-s.plant.Psi_M, s.plant.Psi_M, u[2 + 2 * k]));
    r.disturbance.gamma.push_back(in(s.plant.Gamma_m, s.plant.Gamma_M, u[3 + 2 * k]));
  }
  return r;
}

SisoSetup draw_siso_run(const SisoScenario& s, unsigned long long seed, int index) {
  core::Rng rng = core::make_rng(seed, static_cast<std::uint64_t>(index));
  SisoSetup r;
  r.start.er = core::uniform(rng, s.initial.er_lo, std::nextafter(s.initial.er_hi, 1e300));
  r.start.ydot = core::uniform(rng, s.initial.ydot_lo, std::nextafter(s.initial.ydot_hi, 1e300));
  r.disturbance = draw_disturbance(s, rng);
  return r;
}

Robustness siso_robustness(const SisoRun& r) { return robustness_of(r.verdicts, r.assumptions_hold); }

SisoFalsification falsify_siso(const SisoChecks& checks, const SisoScenario& sim, const SearchOptions& o) {
  SisoFalsification f;
  f.algorithm = o.algorithm;
  f.search = minimize_robustness(siso_dimensions(sim), [&](const std::vector<double>& u) {
    const SisoSetup x = siso_setup_at(sim, u);
    return siso_robustness(simulate_siso(sim, checks, x.start, x.disturbance));
  }, o);
  f.monte_carlo = sample_robustness([&](int k) {
    const SisoSetup x = draw_siso_run(sim, o.seed, k);
    return siso_robustness(simulate_siso(sim, checks, x.start, x.disturbance));
  }, o);
  return f;
}

nlohmann::json siso_falsification_json(const SisoScenario& s, const SisoFalsification& f) {
  nlohmann::json j = search_json(f.search);
  const SisoSetup at = siso_setup_at(s, f.search.at);
  j["parameters"] = {{"er0", at.start.er}, {"ydot0", at.start.ydot}, {"hold_steps", at.disturbance.hold_steps},
                     {"psi", at.disturbance.psi}, {"gamma", at.disturbance.gamma}};
  j["algorithm"] = f.algorithm;
  j["scenario"] = s.name;
  j["monte_carlo"] = search_json(f.monte_carlo);
  j["monte_carlo_worst_robustness"] = j["monte_carlo"]["worst_robustness"];
  j["robustness"] = "min over the run's verdicts of margin / the smallest value of the bound it checks (< 0: exceeded)";
  j["parameterization"] = fmt::format("start in the initial box; {} piecewise-constant levels of Psi in [-{:g}, {:g}] and "
                                      "Gamma in [{:g}, {:g}] (5.34)", s.segments, s.plant.Psi_M, s.plant.Psi_M,
                                      s.plant.Gamma_m, s.plant.Gamma_M);
  return j;
}

}  // namespace smcv::analysis
