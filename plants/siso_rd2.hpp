#pragma once
// Generic relative-degree-two SISO plant y'' = Psi(t, x) + Gamma(t, x) u, x = (y, y'), the class
// (5.28)-(5.34) of Section 5.1.2. Psi and Gamma are user callables; the property tests draw them
// at random (including adversarial ones that switch at the bounds |Psi| <= Psi_M,
// Gamma in [Gamma_m, Gamma_M]).
#include <functional>

namespace smcv::plants {

struct SisoRd2 {
  std::function<double(double t, double y, double yd)> psi;
  std::function<double(double t, double y, double yd)> gamma;

  double acceleration(double t, double y, double yd, double u) const {
    return psi(t, y, yd) + gamma(t, y, yd) * u;
  }
};

}  // namespace smcv::plants
