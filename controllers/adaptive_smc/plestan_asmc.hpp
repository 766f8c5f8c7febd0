#pragma once
// The adaptive SMC of Plestan et al. (2010) as the thesis states it, Appendix C, Algorithm 5 (the
// A-SMC baseline of Table 4.3):
//
//   |sigma| <= eps1:  k = k2bar |gamma1| + k3bar, k2bar = k at the instant sigma entered the layer,
//                     tau1 gamma1' + gamma1 = sgn(sigma)        (low-pass of the switching term)
//   |sigma| >  eps1:  k' = k1bar |sigma|
//   u = -k sgn(sigma), limited to |u| <= u_max
//
// gamma1 is held outside the layer (Algorithm 5 updates it only inside). Integrated with explicit
// Euler on the caller's step, in the plant's time unit.
#include <vector>

#include "core/records.hpp"

namespace smcv::controllers {

struct PlestanAsmcParams {
  double eps1 = 0;     // layer width, > 0
  double k1bar = 0;    // gain rate outside, > 0
  double k3bar = 0;    // gain floor inside, > 0
  double tau1 = 0;     // filter time constant, > 0
  double k0 = 0;       // k(t0) > 0
  double gamma0 = 0;   // gamma1(t0), finite
  double u_max = 0;    // |u| <= u_max, > 0
};

std::vector<core::Hypothesis> check(const PlestanAsmcParams& p);

class PlestanAsmc {
 public:
  explicit PlestanAsmc(const PlestanAsmcParams& params);   // throws core::InvalidParameter
  double step(double sigma, double dt);                    // no allocation, no exceptions
  double gain() const { return k_; }

 private:
  PlestanAsmcParams p_;
  double k_, gamma1_, k2bar_;
  bool inside_ = false;
};

}  // namespace smcv::controllers
