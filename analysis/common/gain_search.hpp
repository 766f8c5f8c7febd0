#pragma once
// The search behind `smcverify design`: a global search (NLopt's ESCH) over a controller's
// parameters, mapped to the unit box [0, 1]^n by the study, for the smallest certified bound. The
// study's `objective` decides every candidate with its calculators (+inf: a hypothesis, a tolerance or
// a limit fails), never by assumption; the best candidates, in order, are then run by the study's
// `confirm` (a seeded campaign), and the first whose campaign passes is the design.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

struct GainSearchOptions {
  int budget = 300;              // candidates evaluated, the scenario's own point (the box's centre) first
  unsigned long long seed = 0;
  int confirm_candidates = 5;    // candidates confirmed at most, best first
};

// A confirming campaign's verdict: its summary (summarize_campaign's keys `passed`, `runs_passed`,
// `assumption_violations`).
using GainConfirm = std::function<nlohmann::json(const std::vector<double>& z)>;
using GainObjective = std::function<double(const std::vector<double>& z)>;

struct GainSearch {
  double start_objective = 0;    // at the box's centre (the scenario's parameters); +inf if infeasible
  std::vector<double> best;      // the confirmed point (the centre when none was)
  double best_objective = 0;
  bool found = false;
  int evaluations = 0, feasible = 0;
  nlohmann::json confirmation;   // the confirming campaign's summary (or the last one tried)
  std::vector<std::string> rejected;   // candidates whose campaign failed, and why
};

// Throws core::InvalidParameter for `dims` outside [1, 16] or a budget outside [1, 100000].
// `what` names the objective in the rejection lines ("tf").
GainSearch search_gains(int dims, const GainSearchOptions& o, const std::string& what, const GainObjective& objective,
                        const GainConfirm& confirm);

}  // namespace smcv::analysis
