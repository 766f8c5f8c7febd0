#pragma once
// Beyond the thesis: explicit against implicit discretization of the MIMO relay
// (2.89)-(2.97), the unit-vector law (2.17)-(2.24) and super-twisting (2.133)-(2.134), each on one
// fixed plant with a smooth matched disturbance inside the law's assumptions, sampled with a
// zero-order hold at dt while the plant is integrated with 20 sub-steps per sample. Over the last
// 2 s of 6 s: the chattering amplitude (half the largest jump of the sampled sigma_1 from one sample
// to the next, so that a slow drift with the disturbance does not count), the sign changes of sigma_1
// per second, and the accuracy sup ||sigma||.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/studies/sliding_methods/method_checks.hpp"

namespace smcv::analysis {

struct DiscretizationRow {
  std::string law;                 // "MIMO relay (2.89)"
  numerics::Discretization discretization;
  double dt = 0;
  double amplitude = 0;            // max |sigma_1(k+1) - sigma_1(k)| / 2 over the tail
  double sign_changes_per_s = 0;   // of sigma_1 at the samples
  double sup_sigma = 0;            // sup ||sigma|| over the tail
};

// Every law x {explicit, implicit} x dt in {1e-4, 1e-3, 1e-2}; the super-twisting gains from `sta`.
std::vector<DiscretizationRow> compare_discretizations(const SuperTwistingFamily& sta);

nlohmann::json to_json(const DiscretizationRow& r);

}  // namespace smcv::analysis
