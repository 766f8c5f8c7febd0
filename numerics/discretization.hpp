#pragma once
// Explicit or implicit time discretization of a discontinuous sliding-mode law (beyond the
// thesis). Explicit Euler evaluates sgn at the sampled sigma (the thesis's form, the default). The
// implicit form (Acary and Brogliato 2010, "Implicit Euler numerical scheme and chattering-free
// implementation of sliding mode systems", Systems & Control Letters 59) solves the one-step inclusion
// of the nominal sliding dynamics instead: for sigma' = -theta, theta in k Sgn(sigma),
//   sigma+ = sigma - dt theta,  theta in k Sgn(sigma+)   =>   theta = clamp(sigma / dt, -k, k),
// a projection: inside |sigma| <= k dt the law lands on sigma+ = 0 instead of overshooting it.
#include <algorithm>

namespace smcv::numerics {

enum class Discretization { explicit_euler, implicit };

inline const char* to_string(Discretization d) { return d == Discretization::implicit ? "implicit" : "explicit"; }

// theta of the implicit relay for the predicted sigma (the one-step inclusion above).
inline double implicit_relay(double sigma, double k, double dt) { return std::clamp(sigma / dt, -k, k); }

}  // namespace smcv::numerics
