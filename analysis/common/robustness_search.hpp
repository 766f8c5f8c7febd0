#pragma once
// Falsification's search, shared by the studies: a packaged global optimizer
// (NLopt) minimizes a run's robustness over a unit cube of parameters, stopping at the first
// violation, and a Monte-Carlo comparison samples as many runs.
//
// A run's robustness is the smallest, over its verdicts, of margin / the smallest value of the bound
// it checks (json_helpers' robustness(): < 0 the bound was exceeded at that sample, 1 the value
// stayed at zero). A run whose assumptions fail verifies nothing and is never a counterexample: its
// robustness is +infinity for the search.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

struct Robustness {
  double value = 0;        // +inf: assumptions failed (or no verdict applied)
  std::string property;    // the verdict that set it
  bool violated = false;   // a verdict's outcome is "violated"
};
Robustness robustness_of(const std::vector<core::Verdict>& verdicts, bool assumptions_hold);

// The NLopt algorithms offered: isres, crs2, direct_l, esch.
std::vector<std::string> falsify_algorithms();

struct SearchResult {
  Robustness worst;                 // the least robust run found
  std::vector<double> at;           // where (unit cube); empty for Monte Carlo
  int simulations = 0;              // run (a search stops at its first violation)
  int first_violation = -1;         // 1-based simulation that first violated a bound; -1: none
};

struct SearchOptions {
  int budget = 100;                 // simulations, >= 1
  unsigned long long seed = 0;
  std::string algorithm = "esch";
  bool progress = false;
};

// Minimizes eval over [0, 1]^dimensions from the cube's centre. Throws core::InvalidParameter on a
// budget < 1 or an unknown algorithm.
SearchResult minimize_robustness(int dimensions, const std::function<Robustness(const std::vector<double>&)>& eval,
                                 const SearchOptions& o);

// Runs run(0), run(1), ... up to o.budget, stopping at the first violation.
SearchResult sample_robustness(const std::function<Robustness(int)>& run, const SearchOptions& o);

// worst_robustness (null if +inf), property, violated, simulations, first_violation (null if none).
nlohmann::json search_json(const SearchResult& s);

// What `smcverify falsify` prints (one line each for the search, titled `search_title`, and the random
// runs) and its exit code: 1 if either found a violation, else 0.
std::string search_lines(const std::string& search_title, const SearchResult& search, const SearchResult& random);
int falsify_exit_code(const SearchResult& search, const SearchResult& random);

// The claim a falsification states, "falsification (`algorithm`): no run of `box` exceeds a bound":
// exceeded when the search or the random runs found a violation; assumption violated when no
// simulation of either had its assumptions hold (they verify nothing); else holds (a search that found
// nothing is evidence, not a proof).
SectionClaim falsification_claim(const std::string& algorithm, const std::string& box, const SearchResult& search,
                                 const SearchResult& random, unsigned long long seed);

}  // namespace smcv::analysis
