#include "controllers/adaptive_smc/plestan_asmc.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const PlestanAsmcParams& p) {
  auto positive = [](const char* id, double v, const char* what) {
    return core::Hypothesis{id, "Algorithm 5", std::isfinite(v) && v > 0, fmt::format("{} = {}, must be finite and > 0", what, v)};
  };
  return {positive("eps1 > 0", p.eps1, "eps1"),   positive("k1bar > 0", p.k1bar, "k1bar"),
          positive("k3bar > 0", p.k3bar, "k3bar"), positive("tau1 > 0", p.tau1, "tau1"),
          positive("k(t0) > 0", p.k0, "k0"),       positive("u_max > 0", p.u_max, "u_max"),
          {"gamma1(t0) finite", "Algorithm 5", std::isfinite(p.gamma0), fmt::format("gamma0 = {}", p.gamma0)}};
}

PlestanAsmc::PlestanAsmc(const PlestanAsmcParams& params)
    : p_(params), k_(params.k0), gamma1_(params.gamma0), k2bar_(params.k0) {
  core::require_all(check(params));
}

double PlestanAsmc::step(double sigma, double dt) {
  const bool inside = std::abs(sigma) <= p_.eps1;
  if (inside) {
    if (!inside_) k2bar_ = k_;   // t*: the first instant inside the layer
    k_ = k2bar_ * std::abs(gamma1_) + p_.k3bar;
  }
  inside_ = inside;
  const double u = std::clamp(-k_ * core::sgn(sigma), -p_.u_max, p_.u_max);
  if (inside) gamma1_ += dt / p_.tau1 * (core::sgn(sigma) - gamma1_);
  else k_ += dt * p_.k1bar * std::abs(sigma);
  return u;
}

}  // namespace smcv::controllers
