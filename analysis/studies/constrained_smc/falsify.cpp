#include "analysis/studies/constrained_smc/falsify.hpp"

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlopt.hpp>

#include "analysis/common/json_helpers.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

nlopt::algorithm algorithm_named(const std::string& name) {
  if (name == "isres") return nlopt::GN_ISRES;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  if (name == "direct_l") return nlopt::GN_DIRECT_L;
  if (name == "esch") return nlopt::GN_ESCH;
  throw core::InvalidParameter(fmt::format("--algorithm '{}': expected one of {}", name, fmt::join(falsify_algorithms(), ", ")));
}

// Keeps the least robust run and the first violation of a search.
struct Tracker {
  SearchResult result;
  void record(const Robustness& r, const BoxPoint& u) {
    ++result.simulations;
    if (result.simulations == 1 || r.value < result.worst.value) result.worst = r, result.at = u;
    if (r.violated && result.first_violation < 0) result.first_violation = result.simulations;
  }
};

struct SearchState {
  Tracker tracker;
  std::function<Robustness(const BoxPoint&)> eval;
  int budget = 0;
  bool progress = false;
};

double objective(unsigned n, const double* x, double*, void* data) {
  auto& s = *static_cast<SearchState*>(data);
  if (s.tracker.result.simulations >= s.budget) throw nlopt::forced_stop();
  BoxPoint u{};
  for (unsigned i = 0; i < n; ++i) u[i] = x[i];
  const Robustness r = s.eval(u);
  s.tracker.record(r, u);
  if (s.progress)
    std::cerr << fmt::format("\rfalsify: {}/{} runs, least robust {:.4g}   ", s.tracker.result.simulations, s.budget,
                             s.tracker.result.worst.value);
  if (r.violated) throw nlopt::forced_stop();
  return std::isfinite(r.value) ? r.value : 1e6;   // a run that verifies nothing: far from a counterexample
}

}  // namespace

RunSetup setup_at(const Scenario& c, const BoxPoint& u) {
  auto in = [](const Range& r, double x) { return r[0] + x * (r[1] - r[0]); };
  RunSetup r;
  r.truth = c.robot;
  r.payload_kg = in(c.payload_range, u[0]);
  r.truth.fv = in(c.fv_range, u[1]);
  r.truth.fs = in(c.fs_range, u[2]);
  for (int j = 0; j < 2; ++j) {
    r.q0(j) = c.waypoints[0].q(j) + (2 * u[3 + j] - 1) * c.q_halfwidth(j);
    r.qd0(j) = (2 * u[5 + j] - 1) * c.qdot_halfwidth(j);
  }
  return r;
}

Robustness run_robustness(const RunResult& r) {
  const nlohmann::json worst = worst_robustness(verdicts_json(r.verdicts), r.assumptions_hold);
  if (worst.is_null()) return {kInf, r.assumptions_hold ? "" : "assumptions failed", false};
  bool violated = false;
  for (const auto& v : r.verdicts) violated |= v.outcome == core::Outcome::kViolated;
  return {worst["value"].get<double>(), worst["property"].get<std::string>(), violated};
}

std::vector<std::string> falsify_algorithms() { return {"isres", "crs2", "direct_l", "esch"}; }

Falsification falsify(const ScenarioBounds& bounds, const Scenario& simulated, const FalsifyOptions& o) {
  if (o.budget < 1) throw core::InvalidParameter("--budget", o.budget, "must be >= 1", "simulations per search");
  const nlopt::algorithm algorithm = algorithm_named(o.algorithm);
  const Scenario sim = campaign_view(simulated);
  core::require_all(bounds.hypotheses);
  auto robustness_at = [&](const BoxPoint& u) { return run_robustness(simulate(sim, bounds, setup_at(sim, u))); };

  Falsification f;
  f.algorithm = o.algorithm;
  // The search: minimize the robustness over the unit cube, stop at the first violation.
  SearchState state{{}, robustness_at, o.budget, o.progress};
  nlopt::srand(o.seed);
  nlopt::opt opt(algorithm, kBoxDimensions);
  opt.set_lower_bounds(std::vector<double>(kBoxDimensions, 0.0));
  opt.set_upper_bounds(std::vector<double>(kBoxDimensions, 1.0));
  opt.set_maxeval(o.budget);
  opt.set_min_objective(objective, &state);
  std::vector<double> x(kBoxDimensions, 0.5);
  double fx = 0;
  try {
    opt.optimize(x, fx);
  } catch (const nlopt::forced_stop&) {   // the first violation, or the budget
  } catch (const nlopt::roundoff_limited&) {
  }
  if (o.progress) std::cerr << "\n";
  f.search = state.tracker.result;
  // Monte Carlo: the campaign's own draws, as many runs.
  Tracker mc;
  for (int k = 0; k < o.budget; ++k) {
    const RunSetup setup = draw_run(sim, o.seed, k);
    mc.record(run_robustness(simulate(sim, bounds, setup)), BoxPoint{});
    if (mc.result.first_violation > 0) break;
  }
  f.monte_carlo = mc.result;
  return f;
}

nlohmann::json falsification_json(const Scenario& c, const Falsification& f) {
  auto search_json = [&](const SearchResult& s, bool with_point) {
    nlohmann::json j = {{"worst_robustness", std::isfinite(s.worst.value) ? nlohmann::json(s.worst.value) : nlohmann::json(nullptr)},
                        {"property", s.worst.property},
                        {"violated", s.worst.violated},
                        {"simulations", s.simulations},
                        {"first_violation", s.first_violation < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.first_violation)}};
    if (with_point) {
      const RunSetup r = setup_at(campaign_view(c), s.at);
      j["parameters"] = {{"payload_kg", r.payload_kg}, {"fv", r.truth.fv}, {"fs", r.truth.fs},
                         {"q0_rad", {r.q0(0), r.q0(1)}}, {"qd0_rad_s", {r.qd0(0), r.qd0(1)}}};
    }
    return j;
  };
  nlohmann::json j = search_json(f.search, true);
  j["algorithm"] = f.algorithm;
  j["scenario"] = c.name;
  j["monte_carlo"] = search_json(f.monte_carlo, false);
  j["monte_carlo_worst_robustness"] = j["monte_carlo"]["worst_robustness"];
  j["robustness"] = "min over the run's verdicts of margin / the smallest value of the bound it checks (< 0: exceeded)";
  return j;
}

}  // namespace smcv::analysis
