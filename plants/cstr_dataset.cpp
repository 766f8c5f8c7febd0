#include "plants/cstr_dataset.hpp"

#include <cmath>
#include <random>

namespace smcv::plants {

CstrDataset simulate_cstr(const CstrParams& plant, const std::vector<double>& u, const core::Mat2& R,
                          core::Rng& rng) {
  CstrDataset d;
  d.u = u;
  d.x.resize(u.size());
  d.y.resize(u.size());
  std::normal_distribution<double> n01(0.0, 1.0);
  const core::Vec2 sd(std::sqrt(R(0, 0)), std::sqrt(R(1, 1)));   // R is diagonal (3.104)
  core::Vec2 x = cstr_x0();
  for (std::size_t k = 0; k < u.size(); ++k) {
    d.x[k] = x;
    d.y[k] = x + core::Vec2(sd(0) * n01(rng), sd(1) * n01(rng));
    x = cstr_step(plant, x, u[k]);
  }
  return d;
}

}  // namespace smcv::plants
