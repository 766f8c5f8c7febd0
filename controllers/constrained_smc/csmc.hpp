#pragma once
// Constrained sliding mode controller of Section 5.1.3: Algorithm 2 (ideal) and Algorithm 3
// (practical, smoothed). One instance controls one relative-degree-two channel.
#include <array>

#include "controllers/constrained_smc/csmc_params.hpp"

namespace smcv::controllers {

enum class CsmcVariant { kIdeal, kPractical };   // Algorithm 2, Algorithm 3
enum class CsmcBranch { kTracking, kConstraint1, kConstraint2 };

struct CsmcInput {
  double er = 0;                       // w - y_r (5.40)
  double ydot = 0;                     // y_r', the constrained variable
  std::array<double, 2> eta{};         // eta_c1, eta_c2 (5.36)
  std::array<double, 2> eta_dot{};     // their time derivatives (5.38)
};

struct CsmcState {
  double sigma_r = 0;                  // (5.39)
  std::array<double, 2> sigma_c{};     // (5.35)
  CsmcBranch branch = CsmcBranch::kTracking;
  double u = 0;
};

class Csmc {
 public:
  // Throws core::InvalidParameter naming the first violated hypothesis of check(params).
  explicit Csmc(const CsmcParams& params, CsmcVariant variant = CsmcVariant::kPractical);

  // One control step; no allocation, no exceptions, no I/O.
  double step(const CsmcInput& in);

  const CsmcState& state() const { return state_; }
  const CsmcParams& params() const { return params_; }

 private:
  CsmcParams params_;
  CsmcVariant variant_;
  double alpha_;
  CsmcState state_;
};

}  // namespace smcv::controllers
