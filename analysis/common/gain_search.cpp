#include "analysis/common/gain_search.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "core/errors.hpp"

namespace smcv::analysis {

GainSearch search_gains(int dims, const GainSearchOptions& o, const std::string& what, const GainObjective& objective,
                        const GainConfirm& confirm) {
  if (dims < 1 || dims > 16) throw core::InvalidParameter("dimensions", dims, "must be in [1, 16]", "the design search");
  if (o.budget < 1 || o.budget > 100000)
    throw core::InvalidParameter("--budget", o.budget, "must be in [1, 100000]", "candidates of the search");
  GainSearch r;
  struct Seen {
    double value;
    std::vector<double> z;
  };
  std::vector<Seen> feasible;
  auto eval = [&](const std::vector<double>& z) {
    ++r.evaluations;
    const double v = objective(z);
    if (std::isfinite(v)) feasible.push_back({v, z});
    return v;
  };
  const std::vector<double> centre(static_cast<std::size_t>(dims), 0.5);   // the scenario's own point first
  r.start_objective = eval(centre);
  r.best = centre, r.best_objective = r.start_objective;
  nlopt::srand(o.seed);
  nlopt::opt opt(nlopt::GN_ESCH, static_cast<unsigned>(dims));
  opt.set_lower_bounds(std::vector<double>(centre.size(), 0.0));
  opt.set_upper_bounds(std::vector<double>(centre.size(), 1.0));
  opt.set_maxeval(static_cast<unsigned>(std::max(1, o.budget - 1)));
  opt.set_min_objective(
      [](unsigned n, const double* x, double*, void* data) {
        auto& f = *static_cast<decltype(eval)*>(data);
        const double v = f(std::vector<double>(x, x + n));
        return std::isfinite(v) ? v : 1e300;   // NLopt takes no infinity; an infeasible candidate is never chosen
      },
      &eval);
  if (o.budget > 1) {
    std::vector<double> z = centre;
    double best = 0;
    try {
      opt.optimize(z, best);
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {   // NLopt's failure: the candidates seen so far stand
    }
  }
  r.feasible = static_cast<int>(feasible.size());
  std::stable_sort(feasible.begin(), feasible.end(), [](const Seen& a, const Seen& b) { return a.value < b.value; });
  int tried = 0;
  const std::vector<double>* last = nullptr;
  for (const auto& f : feasible) {
    if (tried >= o.confirm_candidates) break;
    if (last && *last == f.z) continue;   // the same candidate evaluated twice
    last = &f.z;
    ++tried;
    nlohmann::json summary = confirm(f.z);
    r.confirmation = summary;
    if (summary.at("passed").get<bool>()) {
      r.best = f.z, r.best_objective = f.value, r.found = true;
      break;
    }
    r.rejected.push_back(fmt::format("{} = {:.6g}: its campaign failed ({} of {} runs passed, {} assumption violations)", what, f.value,
                                     summary.at("runs_passed").get<int>(), summary.at("runs").get<int>(),
                                     summary.at("assumption_violations").get<int>()));
  }
  return r;
}

}  // namespace smcv::analysis
