#pragma once
// Barbot's step-by-step sliding-mode observer, Section 2.2.2 (Barbot, Boukhobza and Djemai 1996;
// Barbot et al. 2002, Chap. 4), for a system in triangular input form (2.200)-(2.201):
//   zeta_i' = zeta_(i+1) + b_i(zeta_1..zeta_i, u),  zeta_n' = a(zeta) + b_n(zeta, u),  y = zeta_1,
//   zeta^_i' = zeta^_(i+1) + b_i(y, zeta~_2..zeta~_i, u) + lambda_i sgn(zeta~_i - zeta^_i),      (2.202)
//   zeta~_1 = y,  zeta~_(i+1) = zeta^_(i+1) + {lambda_i sgn(zeta~_i - zeta^_i)}_eq.              (2.203)-(2.205)
// {.}_eq is the equivalent value of the switching term (Barbot et al. 2002; Drakunov and Utkin 1995): on
// stage i's sliding mode it equals zeta_(i+1) - zeta^_(i+1), so zeta~_(i+1) = zeta_(i+1) and stage i+1
// can converge; the stages converge one after another in finite time when each lambda_i exceeds
// |zeta_(i+1) - zeta^_(i+1)| (Barbot et al. 2002, Theorem 50). Read literally, (2.203)-(2.205) omit
// {.}_eq, and then sgn(zeta~_(i+1) - zeta^_(i+1)) = sgn(zeta~_i - zeta^_i) for every i: every stage
// switches with the first and none beyond it converges. (2.205) also writes lambda_n where the pattern
// gives lambda_(n-1). The suite takes {.}_eq as the standard first-order filter of time constant
// filter_time (Utkin 1992), integrated implicitly (stable for any dt), so after stage i's sliding mode
// zeta~_(i+1) matches zeta_(i+1) up to the filter's lag (filter_time sup |d/dt (zeta_(i+1) - zeta^_(i+1))|) and
// ripple (lambda_i dt / filter_time).
#include <array>
#include <functional>
#include <vector>

#include "core/records.hpp"

namespace smcv::estimators {

constexpr int kMaxTriangularOrder = 6;
using TriangularState = std::array<double, kMaxTriangularOrder>;

// Row i (0-based) of (2.200) without zeta_(i+1): b_(i+1)(zeta_1..zeta_(i+1), u) for i < n - 1, a(zeta) +
// b_n(zeta, u) for the last. It must read only zeta[0..i] (the triangular structure).
using TriangularRow = std::function<double(int i, const TriangularState& zeta, double u)>;

struct BarbotParams {
  int n = 0;                         // 2..6
  TriangularState lambda{};          // lambda_1..lambda_n, > 0
  double filter_time = 0;            // the equivalent-value filter's time constant, > 0
};

std::vector<core::Hypothesis> check(const BarbotParams& p);

class BarbotObserver {
 public:
  BarbotObserver(const BarbotParams& p, TriangularRow row);   // throws core::InvalidParameter
  void reset(const TriangularState& zeta_hat0);
  // One explicit Euler step of (2.202) over dt for the sample y and the held input u. No allocation
  // (the row is called, never copied), no exceptions.
  const TriangularState& step(double y, double u, double dt);
  const TriangularState& zeta_hat() const { return zh_; }
  const TriangularState& zeta_tilde() const { return zt_; }

 private:
  BarbotParams p_;
  TriangularRow row_;
  TriangularState zh_{}, zt_{}, eq_{}, dz_{};
};

}  // namespace smcv::estimators
