#include "analysis/studies/sliding_methods/discretization_comparison.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "controllers/linear_smc/linear_smc.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"

namespace smcv::analysis {

using numerics::Discretization;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kEnd = 6, kTail = 2;
constexpr int kSubsteps = 20;

// Tail statistics of the sampled sigma.
struct Tail {
  double jump = 0, sup = 0, last = NAN, prev_sign = 0;
  long sign_changes = 0;
  void add(const VectorXd& sigma) {
    if (!std::isnan(last)) jump = std::max(jump, std::abs(sigma(0) - last));
    last = sigma(0), sup = std::max(sup, sigma.norm());
    sign_changes += sigma(0) * prev_sign < 0;
    if (sigma(0) != 0) prev_sign = sigma(0);
  }
};

DiscretizationRow row(const char* law, Discretization d, double dt, const Tail& t) {
  return {law, d, dt, 0.5 * t.jump, static_cast<double>(t.sign_changes) / kTail, t.sup};
}

// sigma' = A0 sigma + d(t) + (I + Delta) B~ u, |d_i| <= a_M,i = 1, |Delta_ij| < D_ij = 0.2.
DiscretizationRow relay(Discretization d, double dt) {
  MatrixXd Bn(2, 2), A0(2, 2), Delta(2, 2);
  Bn << 2, 0.3, 0.1, 1.5;
  A0 << -1, 0.5, 0.3, -2;
  Delta << -0.1, 0.1, 0.1, -0.1;
  const MatrixXd B = (MatrixXd::Identity(2, 2) + Delta) * Bn;
  controllers::MimoRelaySmc c({Bn, MatrixXd::Constant(2, 2, 0.2), VectorXd::Ones(2), VectorXd::Ones(2), d, dt});
  VectorXd s(2), rho = VectorXd::Zero(2), dist(2);
  s << 1, -1;
  Tail tail;
  const double h = dt / kSubsteps;
  for (long k = 0; k * dt < kEnd; ++k) {
    const VectorXd u = c.step(s, A0 * s, rho);
    for (int j = 0; j < kSubsteps; ++j) {
      const double t = k * dt + j * h;
      dist << 0.5 * (std::sin(t) + 0.8), 0.5 * (std::cos(1.3 * t) + 0.8);
      s += h * (A0 * s + dist + B * u);
    }
    if ((k + 1) * dt > kEnd - kTail) tail.add(s);
  }
  return row("MIMO relay (2.89)", d, dt, tail);
}

// x' = A x + B (u + xi), ||xi|| <= xi_M = 0.5, the surface by poles {-1, -2}.
DiscretizationRow unit_vector(Discretization d, double dt) {
  MatrixXd A(4, 4), B(4, 2);
  A << 0.2, 1, 0, 0, -0.5, 0.1, 1, 0, 0, 0, 0.3, 1, 0.4, 0, -1, -0.2;
  B << 0, 0, 1, 0, 0, 0, 0.5, 1;
  const auto rf = controllers::regular_form(A, B);
  const MatrixXd S = controllers::sliding_surface_by_poles(rf, (Eigen::VectorXcd(2) << -1.0, -2.0).finished());
  controllers::UnitVectorSmc c({A, B, S, -MatrixXd::Identity(2, 2), 0.5, 0.2, 0, d, dt});
  VectorXd x = VectorXd::Constant(4, 0.5), xi(2);
  Tail tail;
  const double h = dt / kSubsteps;
  for (long k = 0; k * dt < kEnd; ++k) {
    const VectorXd u = c.step(x);
    for (int j = 0; j < kSubsteps; ++j) {
      const double t = k * dt + j * h;
      xi << 0.2 * (std::sin(t) + 0.5), 0.2 * (std::cos(t) + 0.5);
      x += h * (A * x + B * (u + xi));
    }
    if ((k + 1) * dt > kEnd - kTail) tail.add(S * x);
  }
  return row("unit vector (2.23)", d, dt, tail);
}

// sigma' = Psi(t) + u, Psi = 0.5 (1 + sin t): |Psi'| <= 0.5, Gamma = 1.
DiscretizationRow super_twisting(const SuperTwistingFamily& f, Discretization d, double dt) {
  controllers::SuperTwisting c({f.params.lambda, f.params.alpha, d});
  VectorXd s = VectorXd::Constant(1, 1.0);
  Tail tail;
  const double h = dt / kSubsteps;
  for (long k = 0; k * dt < kEnd; ++k) {
    const double u = c.step(s(0), dt);
    for (int j = 0; j < kSubsteps; ++j) s(0) += h * (0.5 * (1 + std::sin(k * dt + j * h)) + u);
    if ((k + 1) * dt > kEnd - kTail) tail.add(s);
  }
  return row("super-twisting (2.133)", d, dt, tail);
}

}  // namespace

std::vector<DiscretizationRow> compare_discretizations(const SuperTwistingFamily& sta) {
  std::vector<DiscretizationRow> rows;
  for (auto d : {numerics::Discretization::explicit_euler, numerics::Discretization::implicit})
    for (double dt : {1e-4, 1e-3, 1e-2}) {
      rows.push_back(relay(d, dt));
      rows.push_back(unit_vector(d, dt));
      rows.push_back(super_twisting(sta, d, dt));
    }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.law < b.law; });
  return rows;
}

nlohmann::json to_json(const DiscretizationRow& r) {
  return {{"law", r.law}, {"discretization", numerics::to_string(r.discretization)}, {"dt", r.dt},
          {"amplitude", r.amplitude}, {"sign_changes_per_s", r.sign_changes_per_s}, {"sup_sigma", r.sup_sigma}};
}

}  // namespace smcv::analysis
