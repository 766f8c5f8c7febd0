#pragma once
// Generic relative-degree-two SISO plant y'' = Psi(t, x) + Gamma(t, x) u, x = (y, y'), the class
// (5.28)-(5.34) of Section 5.1.2. Psi and Gamma are user callables; the property tests draw them
// at random (including adversarial ones that switch at the bounds |Psi| <= Psi_M,
// Gamma in [Gamma_m, Gamma_M]).
#include <functional>

namespace smcv::plants {

// (5.33): y'' = Psi + Gamma u, for any scalar type (double in runs, intervals in the reachability).
template <class T>
T siso_acceleration(const T& psi, const T& gamma, const T& u) {
  return psi + gamma * u;
}

struct SisoRd2 {
  std::function<double(double t, double y, double yd)> psi;
  std::function<double(double t, double y, double yd)> gamma;

  double acceleration(double t, double y, double yd, double u) const {
    return siso_acceleration(psi(t, y, yd), gamma(t, y, yd), u);
  }
};

}  // namespace smcv::plants
