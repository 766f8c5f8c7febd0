#pragma once
// `smcverify compare` for the CSTR study: every listed controller on the same plant, training and
// references (Section 4.2.3), Table 4.3's figures of merit beside the thesis's, and Theorem 6's
// excursion checks of the CM-SMC run.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/section_claims.hpp"
#include "analysis/studies/cm_smc/scenario.hpp"

namespace smcv::analysis {

struct CstrControllerRun {
  CstrController controller;
  CstrRun run;
};

// One run per controller, `threads` at a time (deterministic).
std::vector<CstrControllerRun> run_cstr_controllers(const CstrExperiment& x, const std::vector<CstrController>& list,
                                                    int threads);

// The excursion counts of a CM-SMC run: {total, checked, held, violated, left_box, not_certified,
// ended_by_step, box_proven_invariant (bounded excursions whose box needs no monitoring),
// worst_duration_over_bound, worst {t1_min, duration, bound, sigma1, k1}}. A check is an
// excursion with a bound (certified), not restarted by a reference step, whose state stayed in its box.
nlohmann::json theorem6_json(const CstrRun& r);

// Theorem 6's two claims for controller `name` from its theorem6_json: the return time to the layer
// (4.71)-(4.75) and the gain peak; exceeded when an excursion broke either, not checked when none was
// checked.
std::vector<SectionClaim> theorem6_claims(const std::string& name, const nlohmann::json& theorem6);

// {kind, scenario, file, parameters, thesis_reference, units, controllers: [{name, mean_e2, mean_u2,
// switchings, switchings_fine, failed_solves, identifier_healthy, final_weight_change, thesis}],
// identification, theorem6: {operating box checks, excursions}}.
nlohmann::json cm_smc_json(const CmSmcScenario& s, const std::string& path, const std::vector<CstrControllerRun>& runs);

// 1 when a Theorem 6 check failed or an identifier lost definiteness, else 0; says why on stderr.
int cm_smc_exit_code(const nlohmann::json& j);

}  // namespace smcv::analysis
