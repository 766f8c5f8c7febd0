#pragma once
// The chattering-mitigated sliding mode controller of Section 4.2.2, Algorithm 1, for one sliding
// variable (the CSTR of Section 4.2.3 has one; a MIMO system of the form (4.59)-(4.60) uses one per
// input, each with its own parameters: MultiInputCmSmc below):
//
//   |sigma| <= psi:  k <- mu~(psi),  eta = eta~(sigma),  mu = mu~(sigma)          (boundary layer: reset)
//   |sigma| >  psi:  k' = kappa |sigma| (4.66),  eta = 0,  mu = k                  (outside: adapt)
//   u = eta u* - mu / sgn(m) sgn(sigma)                                             (4.64)
//
// with the utility family (4.69)-(4.70): eta~ = (psi - |sigma|)^p / psi^p, mu~ = xi |sigma|, which
// meets (4.67)-(4.68) for every p > 0, xi > 0. The gain is integrated with the step the caller passes
// (explicit Euler; the loop calls step() on its fine step, u* held over Ts (4.62)-(4.63)). The input
// is limited to |u| <= u_max after (4.64) (the actuator's limit, |Delta Tc| <= 50 K in Section 4.2.3).
// Time is in the plant's unit (minutes for the CSTR): kappa is per that unit.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::controllers {

struct CmSmcParams {
  double psi = 0;      // boundary layer width, > 0 (Algorithm 1)
  double p = 0;        // exponent of eta~ (4.69), > 0
  double xi = 0;       // slope of mu~ (4.70), > 0
  double kappa = 0;    // gain rate (4.66), > 0
  double k0 = 0;       // k(t0) > 0
  double u_max = 0;    // |u| <= u_max, > 0
};

// Every rule above, each naming its field and equation.
std::vector<core::Hypothesis> check(const CmSmcParams& p);

// eta~ (4.69) and mu~ (4.70) for |sigma| <= psi.
double cm_smc_eta(const CmSmcParams& p, double sigma);
double cm_smc_mu(const CmSmcParams& p, double sigma);

class CmSmc {
 public:
  explicit CmSmc(const CmSmcParams& params);   // throws core::InvalidParameter
  // u(t) for the sliding variable sigma, the held predictive input u_star and sgn(m) (+1 or -1),
  // then the gain advanced by dt (> 0). No allocation, no exceptions.
  double step(double sigma, double u_star, double sign_m, double dt);
  double gain() const { return k_; }
  double eta() const { return eta_; }
  double mu() const { return mu_; }
  bool outside_layer() const { return outside_; }

 private:
  CmSmcParams p_;
  double k_, eta_ = 0, mu_ = 0;
  bool outside_ = false;
};

// Algorithm 1 for m inputs (4.59)-(4.60): sigma' = v + M u with M diagonal, one CmSmc per sliding variable, each
// with its own parameters, u_i of (4.64) from sigma_i, u*_i and sgn(m_i) alone.
class MultiInputCmSmc {
 public:
  explicit MultiInputCmSmc(const std::vector<CmSmcParams>& channels);   // at least one; throws core::InvalidParameter
  // u of (4.64) for every i (sigma, u_star and sign_m hold one entry per channel), each gain advanced by dt. No
  // allocation, no exceptions.
  const Eigen::VectorXd& step(const Eigen::VectorXd& sigma, const Eigen::VectorXd& u_star, const Eigen::VectorXd& sign_m,
                              double dt);
  int channels() const { return static_cast<int>(c_.size()); }
  const CmSmc& channel(int i) const { return c_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<CmSmc> c_;
  Eigen::VectorXd u_;
};

}  // namespace smcv::controllers
