#pragma once
// The sigma-based adaptive SMC of Huang et al. (2008) as Section 2.1.7 and Section 4.2.2 state it:
// u = -k sgn(sigma) (2.147) with k' = kappa |sigma| (4.66) at all times, never reset. (2.148) prints
// k' = -k_a |sigma| with k_a > 0, a gain that could only fall; the text around it ("can easily lead
// to too large gains") and (4.66) say the gain grows: the minus sign is read as a typo.
// This is Algorithm 1 without its boundary layer and reset, so Table 4.3 can show what the reset buys.
#include <vector>

#include "core/records.hpp"

namespace smcv::controllers {

struct HuangAsmcParams {
  double kappa = 0;    // gain rate (4.66), > 0
  double k0 = 0;       // k(t0) > 0
  double u_max = 0;    // |u| <= u_max, > 0
};

std::vector<core::Hypothesis> check(const HuangAsmcParams& p);

class HuangAsmc {
 public:
  explicit HuangAsmc(const HuangAsmcParams& params);   // throws core::InvalidParameter
  // u = -k sgn(sigma) / sgn(m), then k advanced by dt; no allocation, no exceptions.
  double step(double sigma, double sign_m, double dt);
  double gain() const { return k_; }

 private:
  HuangAsmcParams p_;
  double k_;
};

}  // namespace smcv::controllers
