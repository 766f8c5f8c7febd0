#include "analysis/studies/sliding_methods/discretization_comparison.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "analysis/common/sampled_loop.hpp"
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

// The controller samples every dt and its output is held over kSubsteps Euler steps of the plant
// (h = dt / kSubsteps), whose disturbance varies within the interval (held over each sub-step): the
// sampled-data loop at h with the law evaluated at every kSubsteps-th instant. `law(x)` gives u,
// `rate(t, x, u)` the plant's x' with the disturbance at t; the tail sees x after each sampling interval
// of the controller.
template <class State, class Input, class Law, class Rate>
Tail run_sampled_by(State& x, double dt, Law&& law, Rate&& rate, auto&& observed) {
  const double h = dt / kSubsteps;
  Tail tail;
  Input u{};
  double held_t = 0;   // the sub-step's time, its disturbance held over it
  auto field = [&](const State& y, const Input& v) -> State { return rate(held_t, y, v); };
  auto control = [&](long k, double, const State& y) -> Sample<Input, State> {
    const long outer = k / kSubsteps;
    const int j = static_cast<int>(k % kSubsteps);
    if (j == 0) u = law(y);
    held_t = outer * dt + j * h;
    return {u, field(y, u)};
  };
  auto event = [&](long k, double, const State& y) {
    if (k % kSubsteps != 0) return false;
    const long done = k / kSubsteps;   // sampling intervals of the controller completed
    if (done * dt > kEnd - kTail) tail.add(observed(y));
    return done * dt >= kEnd;
  };
  double t = 0;
  run_sampled(x, t, {h}, control, field, no_monitor, event);
  return tail;
}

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
  const Tail tail = run_sampled_by<VectorXd, VectorXd>(
      s, dt, [&](const VectorXd& y) -> VectorXd { return c.step(y, A0 * y, rho); },
      [&](double t, const VectorXd& y, const VectorXd& u) -> VectorXd {
        dist << 0.5 * (std::sin(t) + 0.8), 0.5 * (std::cos(1.3 * t) + 0.8);
        return A0 * y + dist + B * u;
      },
      [](const VectorXd& y) { return y; });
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
  const Tail tail = run_sampled_by<VectorXd, VectorXd>(
      x, dt, [&](const VectorXd& y) -> VectorXd { return c.step(y); },
      [&](double t, const VectorXd& y, const VectorXd& u) -> VectorXd {
        xi << 0.2 * (std::sin(t) + 0.5), 0.2 * (std::cos(t) + 0.5);
        return A * y + B * (u + xi);
      },
      [&](const VectorXd& y) -> VectorXd { return S * y; });
  return row("unit vector (2.23)", d, dt, tail);
}

// sigma' = Psi(t) + u, Psi = 0.5 (1 + sin t): |Psi'| <= 0.5, Gamma = 1.
DiscretizationRow super_twisting(const SuperTwistingFamily& f, Discretization d, double dt) {
  controllers::SuperTwisting c({f.params.lambda, f.params.alpha, d});
  VectorXd s = VectorXd::Constant(1, 1.0);
  const Tail tail = run_sampled_by<VectorXd, double>(
      s, dt, [&](const VectorXd& y) { return c.step(y(0), dt); },
      [](double t, const VectorXd&, double u) -> VectorXd { return VectorXd::Constant(1, 0.5 * (1 + std::sin(t)) + u); },
      [](const VectorXd& y) { return y; });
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
