#pragma once
// Falsification of a safety scenario: the search of analysis/common/robustness_search
// over the robot's campaign box and an obstacle that pursues the robot, beside as many campaign runs.
//
// Parameterization (the unit cube of kBoxDimensions + 5 dimensions): the robot's campaign box as for
// the robot studies (setup_at); then the obstacle's start angle on the circle of radius D + 0.3 m
// around the base (outside the safety disk D), a dwell of 0-3 s, a pursuit of the robot point nearest
// to it for 2-6 s at 0.5-1 v_oc,M (5.196), and the direction it leaves in, at v_oc,M.
//
// With `negative_control` (a stop zone below (5.228), --allow-unsafe) the runs' assumptions fail by
// design; the search then measures the claims as if Theorem 20 applied (margin / bound over every
// verdict, a violation where margin + tolerance < 0), which is what an undersized zone breaks.
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/robustness_search.hpp"
#include "analysis/studies/hrc_safety/simulation.hpp"

namespace smcv::analysis {

int safety_dimensions();
SafetyRunSetup safety_setup_at(const SafetyScenario& campaign, const std::vector<double>& u);

// robustness_of over the verdicts but (5.264), which every run meets with equality at rest.
Robustness safety_robustness(const SafetyRunResult& r, bool negative_control);

struct SafetyFalsification {
  SearchResult search, monte_carlo;
  std::string algorithm;
  bool negative_control = false;
};

// Searches the campaign view of `s` against `bounds` (compute_safety_bounds of that view).
SafetyFalsification falsify_safety(const SafetyScenarioBounds& bounds, const SafetyScenario& campaign, const SearchOptions& o,
                                   bool negative_control);

nlohmann::json safety_falsification_json(const SafetyScenario& campaign, const SafetyFalsification& f);

}  // namespace smcv::analysis
