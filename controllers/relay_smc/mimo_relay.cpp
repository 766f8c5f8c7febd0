#include "controllers/relay_smc/mimo_relay.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const MimoRelayParams& p) {
  const long m = p.B_nom.rows();
  const bool shapes = p.B_nom.cols() == m && p.D.rows() == m && p.D.cols() == m && p.a_M.size() == m &&
                      p.mu.size() == m && p.B_nom.allFinite() && p.D.allFinite() && p.a_M.allFinite() && p.mu.allFinite();
  const bool invertible = shapes && m > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(p.B_nom).isInvertible();
  const bool nonneg = shapes && (p.D.array() >= 0).all() && (p.D.diagonal().array() < 1).all();
  const double rho = shapes && m > 0 ? Eigen::EigenSolver<Eigen::MatrixXd>(p.D).eigenvalues().cwiseAbs().maxCoeff() : 2.0;
  bool m_matrix = false;
  if (nonneg && rho < 1) {
    const Eigen::MatrixXd inv = (Eigen::MatrixXd::Identity(m, m) - p.D).inverse();
    m_matrix = (inv.array() >= -1e-12).all();
  }
  return {{"B~ m x m invertible, D m x m, a_M and mu m entries", "(2.85)-(2.87)", invertible,
           fmt::format("B~ {}x{}, D {}x{}, a_M {}, mu {}", m, p.B_nom.cols(), p.D.rows(), p.D.cols(), p.a_M.size(),
                       p.mu.size())},
          {"D_ij >= 0, D_ii < 1", "(2.87)", nonneg, "every D_ij must be >= 0 and every D_ii < 1"},
          {"lambda_max(D) < 1", "(2.88)", rho < 1, fmt::format("the spectral radius of D is {:.6g}", rho)},
          {"(I - D)^-1 >= 0 (I - D an M-matrix)", "(2.96), Frobenius-Perron", m_matrix,
           "(I - D) k = z must have a non-negative solution for every non-negative z"},
          {"a_M >= 0", "(2.85)", shapes && (p.a_M.array() >= 0).all(), "every a_M,i must be >= 0"},
          {"mu > 0", "(2.82)", shapes && (p.mu.array() > 0).all(), "every mu_i must be > 0"},
          {"dt > 0 for the implicit form", "(2.91)", p.discretization == numerics::Discretization::explicit_euler || (std::isfinite(p.dt) && p.dt > 0),
           fmt::format("dt = {}: the implicit relay needs the sample time", p.dt)}};
}

MimoRelaySmc::MimoRelaySmc(const MimoRelayParams& p) : p_(p) {
  core::require_all(check(p));
  const long m = p.B_nom.rows();
  B_inv_ = p.B_nom.inverse();
  IminusD_inv_ = (Eigen::MatrixXd::Identity(m, m) - p.D).inverse();
  z_ = k_ = v_ = u_ = Eigen::VectorXd::Zero(m);
}

const Eigen::VectorXd& MimoRelaySmc::step(const Eigen::VectorXd& sigma, const Eigen::VectorXd& a_nom,
                                          const Eigen::VectorXd& rho) {
  v_ = a_nom + rho;
  z_.noalias() = p_.D * v_.cwiseAbs();
  z_ += p_.a_M + p_.mu / std::numbers::sqrt2;   // (2.97)
  k_.noalias() = IminusD_inv_ * z_;             // (2.96)
  if (p_.discretization == numerics::Discretization::implicit)
    for (long i = 0; i < v_.size(); ++i) v_(i) += numerics::implicit_relay(sigma(i) - p_.dt * rho(i), k_(i), p_.dt);
  else
    for (long i = 0; i < v_.size(); ++i) v_(i) += k_(i) * core::sgn(sigma(i));   // (2.91)
  u_.noalias() = -B_inv_ * v_;                  // (2.89)
  return u_;
}

double relay_reaching_time_bound(double sigma0, double mu) { return std::abs(sigma0) * std::numbers::sqrt2 / mu; }

}  // namespace smcv::controllers
