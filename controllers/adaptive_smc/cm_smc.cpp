#include "controllers/adaptive_smc/cm_smc.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const CmSmcParams& p) {
  using core::positive;
  return {positive("psi > 0", "Algorithm 1", p.psi, "psi"),
          positive("p > 0", "(4.67), (4.69)", p.p, "p"),
          positive("xi > 0", "(4.68), (4.70)", p.xi, "xi"),
          positive("kappa > 0", "(4.66)", p.kappa, "kappa"),
          positive("k(t0) > 0", "Algorithm 1", p.k0, "k0"),
          positive("u_max > 0", "(4.76): |Delta Tc| <= u_max", p.u_max, "u_max")};
}

double cm_smc_eta(const CmSmcParams& p, double sigma) {
  return std::pow(std::max(0.0, p.psi - std::abs(sigma)) / p.psi, p.p);   // (4.69)
}

double cm_smc_mu(const CmSmcParams& p, double sigma) { return p.xi * std::abs(sigma); }   // (4.70)

CmSmc::CmSmc(const CmSmcParams& params) : p_(params), k_(params.k0) { core::require_all(check(params)); }

double CmSmc::step(double sigma, double u_star, double sign_m, double dt) {
  outside_ = std::abs(sigma) > p_.psi;
  if (!outside_) {
    k_ = cm_smc_mu(p_, p_.psi);   // reset
    eta_ = cm_smc_eta(p_, sigma);
    mu_ = cm_smc_mu(p_, sigma);
  } else {
    eta_ = 0;
    mu_ = k_;
  }
  const double u = eta_ * u_star - mu_ / sign_m * core::sgn(sigma);   // (4.64)
  if (outside_) k_ += dt * p_.kappa * std::abs(sigma);                 // (4.66)
  return std::clamp(u, -p_.u_max, p_.u_max);
}

MultiInputCmSmc::MultiInputCmSmc(const std::vector<CmSmcParams>& channels) {
  if (channels.empty()) throw core::InvalidParameter("(4.60): Algorithm 1 needs at least one channel (m >= 1)");
  for (const auto& p : channels) c_.emplace_back(p);
  u_ = Eigen::VectorXd::Zero(static_cast<long>(channels.size()));
}

const Eigen::VectorXd& MultiInputCmSmc::step(const Eigen::VectorXd& sigma, const Eigen::VectorXd& u_star,
                                             const Eigen::VectorXd& sign_m, double dt) {
  for (std::size_t i = 0; i < c_.size(); ++i) {
    const long j = static_cast<long>(i);
    u_(j) = c_[i].step(sigma(j), u_star(j), sign_m(j), dt);   // (4.64), 1 <= i <= m
  }
  return u_;
}

}  // namespace smcv::controllers
