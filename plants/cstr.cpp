#include "plants/cstr.hpp"

#include <cmath>

namespace smcv::plants {

CstrParams cstr_nominal() { return CstrParams{}; }

CstrParams cstr_real() {
  CstrParams p;
  p.V = 92, p.q = 94, p.CAf = 0.98, p.Tf = 354, p.rho = 953, p.minus_dH = 4.91e4, p.E_R = 8893;
  p.k0 = 7.68e10, p.UA = 4.68e4, p.Cp = 0.299, p.Teq_c = 300;
  return p;
}

CstrParams cstr_training_model(const CstrParams& nominal, double percent, core::Rng& rng) {
  CstrParams p = nominal;
  for (const auto& [name, member] : kCstrVaried) {
    const double v = nominal.*member;
    p.*member = core::uniform(rng, (1 - percent / 100) * v, (1 + percent / 100) * v);
  }
  return p;
}

core::Vec2 cstr_rates(const CstrParams& p, const core::Vec2& x, double u) {
  const double k = p.k0 * std::exp(-p.E_R / x(1));
  const double a = p.q / p.V * (p.Tf - x(1)) + p.minus_dH * k * x(0) / (p.rho * p.Cp);   // a(x) of (4.76)
  return {p.q / p.V * (p.CAf - x(0)) - k * x(0), a + p.UA / (p.V * p.rho * p.Cp) * (u + p.Teq_c - x(1))};
}

core::Vec2 cstr_drift(const CstrParams& p, const core::Vec2& x) { return cstr_rates(p, x, 0.0); }

core::Vec2 cstr_input_gain(const CstrParams& p) { return {0.0, p.UA / (p.V * p.rho * p.Cp)}; }

core::Mat2 cstr_jacobian(const CstrParams& p, const core::Vec2& x) {
  const double k = p.k0 * std::exp(-p.E_R / x(1));
  const double dk_dT = k * p.E_R / (x(1) * x(1));
  const double rc = p.rho * p.Cp;
  core::Mat2 J;
  J << -p.q / p.V - k, -x(0) * dk_dT,
       p.minus_dH * k / rc, -p.q / p.V + p.minus_dH * x(0) * dk_dT / rc - p.UA / (p.V * rc);
  return J;
}

}  // namespace smcv::plants
