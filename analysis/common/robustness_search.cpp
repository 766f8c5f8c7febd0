#include "analysis/common/robustness_search.hpp"

#include <cmath>
#include <iostream>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlopt.hpp>

#include "analysis/common/json_helpers.hpp"
#include "core/errors.hpp"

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

void require_budget(int budget) {
  if (budget < 1) throw core::InvalidParameter("--budget", budget, "must be >= 1", "simulations per search");
}

// Keeps the least robust run and the first violation of a search.
void record(SearchResult& s, const Robustness& r, const std::vector<double>& u) {
  ++s.simulations;
  if (s.simulations == 1 || r.value < s.worst.value) s.worst = r, s.at = u;
  if (r.violated && s.first_violation < 0) s.first_violation = s.simulations;
}

struct SearchState {
  SearchResult result;
  const std::function<Robustness(const std::vector<double>&)>* eval = nullptr;
  int budget = 0;
  bool progress = false;
};

double objective(unsigned n, const double* x, double*, void* data) {
  auto& s = *static_cast<SearchState*>(data);
  if (s.result.simulations >= s.budget) throw nlopt::forced_stop();
  const std::vector<double> u(x, x + n);
  const Robustness r = (*s.eval)(u);
  record(s.result, r, u);
  if (s.progress)
    std::cerr << fmt::format("\rfalsify: {}/{} runs, least robust {:.4g}   ", s.result.simulations, s.budget, s.result.worst.value);
  if (r.violated) throw nlopt::forced_stop();
  return std::isfinite(r.value) ? r.value : 1e6;   // a run that verifies nothing: far from a counterexample
}

}  // namespace

Robustness robustness_of(const std::vector<core::Verdict>& verdicts, bool assumptions_hold) {
  const nlohmann::json worst = worst_robustness(verdicts_json(verdicts), assumptions_hold);
  if (worst.is_null()) return {kInf, assumptions_hold ? "" : "assumptions failed", false};
  bool violated = false;
  for (const auto& v : verdicts) violated |= v.outcome == core::Outcome::kViolated;
  return {worst["value"].get<double>(), worst["property"].get<std::string>(), violated};
}

std::vector<std::string> falsify_algorithms() { return {"isres", "crs2", "direct_l", "esch"}; }

SearchResult minimize_robustness(int dimensions, const std::function<Robustness(const std::vector<double>&)>& eval,
                                 const SearchOptions& o) {
  require_budget(o.budget);
  const nlopt::algorithm algorithm = algorithm_named(o.algorithm);
  SearchState state{{}, &eval, o.budget, o.progress};
  nlopt::srand(o.seed);
  nlopt::opt opt(algorithm, static_cast<unsigned>(dimensions));
  opt.set_lower_bounds(std::vector<double>(dimensions, 0.0));
  opt.set_upper_bounds(std::vector<double>(dimensions, 1.0));
  opt.set_maxeval(o.budget);
  opt.set_min_objective(objective, &state);
  std::vector<double> x(dimensions, 0.5);
  double fx = 0;
  try {
    opt.optimize(x, fx);
  } catch (const nlopt::forced_stop&) {   // the first violation, or the budget
  } catch (const nlopt::roundoff_limited&) {
  }
  if (o.progress) std::cerr << "\n";
  return state.result;
}

SearchResult sample_robustness(const std::function<Robustness(int)>& run, const SearchOptions& o) {
  require_budget(o.budget);
  SearchResult s;
  for (int k = 0; k < o.budget && s.first_violation < 0; ++k) record(s, run(k), {});
  return s;
}

nlohmann::json search_json(const SearchResult& s) {
  return {{"worst_robustness", std::isfinite(s.worst.value) ? nlohmann::json(s.worst.value) : nlohmann::json(nullptr)},
          {"property", s.worst.property},
          {"violated", s.worst.violated},
          {"simulations", s.simulations},
          {"first_violation", s.first_violation < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.first_violation)}};
}

std::string search_lines(const std::string& search_title, const SearchResult& search, const SearchResult& random) {
  auto line = [](const std::string& what, const SearchResult& r) {
    return fmt::format("{}: {} simulations, least robust {:.4g} ({}), {}\n", what, r.simulations, r.worst.value, r.worst.property,
                       r.first_violation < 0 ? std::string("no violation") : fmt::format("first violation at simulation {}", r.first_violation));
  };
  return line(search_title, search) + line("random runs", random);
}

int falsify_exit_code(const SearchResult& search, const SearchResult& random) {
  return search.first_violation > 0 || random.first_violation > 0 ? 1 : 0;
}

SectionClaim falsification_claim(const std::string& algorithm, const std::string& box, const SearchResult& search,
                                 const SearchResult& random, unsigned long long seed) {
  const bool violated = search.first_violation > 0 || random.first_violation > 0;
  const bool vacuous = !std::isfinite(search.worst.value) && !std::isfinite(random.worst.value);
  auto first = [](const SearchResult& r) { return r.first_violation < 0 ? std::string("none") : std::to_string(r.first_violation); };
  return decided_claim(fmt::format("falsification ({}): no run of {} exceeds a bound", algorithm, box), "",
                       violated ? core::ClaimOutcome::kExceeded
                       : vacuous ? core::ClaimOutcome::kAssumptionViolated
                                 : core::ClaimOutcome::kHolds,
                       fmt::format("least robust {:.4g} ({}), random runs {:.4g}; first violation: search {}, random {}",
                                   search.worst.value, search.worst.property, random.worst.value, first(search), first(random)),
                       fmt::format("{} + {} simulations, seed {}", search.simulations, random.simulations, seed),
                       vacuous ? "every simulation had its assumptions violated: the search verified nothing" : "");
}

}  // namespace smcv::analysis
