#pragma once
// Data of a CSTR run for the filters of Chapter 3: the input u_k, the true states x_k of (3.102)
// from x0 (3.105), and the measurements y_k = x_k + v_k with v_k ~ N(0, R) (3.104).
#include <vector>

#include "core/random.hpp"
#include "core/types.hpp"
#include "plants/cstr.hpp"

namespace smcv::plants {

// Inputs u_k, true states x_k and measurements y_k, k = 0..n (u_n unused).
struct CstrDataset {
  std::vector<double> u;
  std::vector<core::Vec2> x, y;
};

// States of `plant` from x0 (3.105) under u, measured with N(0, R) noise drawn from rng; R diagonal.
CstrDataset simulate_cstr(const CstrParams& plant, const std::vector<double>& u, const core::Mat2& R,
                          core::Rng& rng);

}  // namespace smcv::plants
