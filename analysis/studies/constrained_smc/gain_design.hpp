#pragma once
// What `smcverify design` shares between the robot's and a user plant's Algorithms 2-3: the
// parameters it searches (mu_r, mu_c, mu_alpha and beta, each a factor in [1/4, 4] of the
// scenario's value on a log scale, the same factor for every joint), the options, and the scenario
// written back with the designed parameters.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/gain_search.hpp"
#include "analysis/common/study.hpp"
#include "controllers/constrained_smc/csmc_params.hpp"

namespace smcv::analysis {

struct DesignOptions {
  std::string minimize = "tf";   // tf | er_M
  int budget = 300;
  unsigned long long seed = 0;
  int confirm_runs = 64;
  int confirm_candidates = 5;    // candidates confirmed at most, best first
};

// Throws core::InvalidParameter for a `minimize` other than tf (5.121) or er_M (5.118).
void check_minimize(const std::string& minimize);
// The command line's options (--minimize, --budget, --seed, else the scenario's, --confirm-runs), checked.
DesignOptions design_options(const DesignArgs& o, unsigned long long scenario_seed);

inline constexpr int kGainDims = 4;       // mu_r, mu_c (both sides), mu_alpha, beta
inline constexpr double kGainSpan = 4;    // each within [value / kGainSpan, value kGainSpan]

// `base` with mu_r, mu_c, mu_alpha, beta scaled by kGainSpan^(2 z_i - 1), z in [0, 1]^kGainDims (the
// centre z = 0.5 is `base`).
controllers::CsmcParams scaled_gains(const controllers::CsmcParams& base, const std::vector<double>& z);

// The scenario file at `path` with mu_r, mu_c, mu_alpha and beta of its `controller:` block (one block,
// or one per joint) replaced by those of `joints` (YAML, comments dropped): a single block takes
// joints[0]'s, which every joint's must equal.
std::string scenario_with(const std::string& path, const std::vector<controllers::CsmcParams>& joints);

// "mu_r 75, mu_c 75 / 75, mu_alpha 35, beta 5".
std::string gains_text(const controllers::CsmcParams& p);
// What every design prints and writes: the search's figures, the rejected candidates and the
// confirming campaign (design_json's keys scenario, minimize, seed, evaluations, feasible, found,
// rejected, confirmation, start_feasible: whether the scenario's own parameters pass every check and
// limit; design_lines' first lines, up to the study's line of the design).
nlohmann::json design_json(const std::string& scenario, const DesignOptions& d, const GainSearch& r);
std::string design_lines(const std::string& scenario, const DesignOptions& d, const GainSearch& r, double dt,
                         const std::string& start_gains, const std::string& unit);

}  // namespace smcv::analysis
