#include "analysis/studies/model_free/three_tank_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/model_free/min_ls.hpp"

namespace smcv::analysis {

double training_inflow(double t, TrainingReading reading) {
  const long whole = std::lround(std::floor(t));
  const bool on = reading == TrainingReading::kEverySecond ? (whole % 333) % 2 == 0 : (whole / 333) % 2 == 0;
  return on ? 2e-5 * std::cos(2 * std::numbers::pi * t / 1000) + 8e-5 : 0.0;   // (4.51)
}

Eigen::Vector2d three_tank_reference(double t) {
  const double h1 = t <= 400 ? 0.15 : t <= 700 ? 0.3 : 0.15;                      // (4.52)
  const double h2 = t <= 400 ? 0.2 : t <= 700 ? 0.4 : t <= 1000 ? 0.2 : 0.05;     // (4.53)
  return {h1, h2};
}

namespace {

// Fig. 4.4a: from step k0 of the run, the frozen model fed its own outputs and the loop's inputs.
FreeRun free_run(const ThreeTankExperiment& x, const Eigen::MatrixXd& Z, plants::NarxRegressor history,
                 const ExperimentResult& r, long k0) {
  FreeRun f;
  const long n = std::min<long>(std::lround(x.free_run_span_s / x.Ts), static_cast<long>(r.t.size()) - k0);
  Eigen::VectorXd p(x.shape.n()), u(2), y(3);
  double sum = 0;
  for (long k = k0; k < k0 + n; ++k) {
    u << r.q1[k], r.q2[k];
    history.regressor(u, p);
    y.noalias() = Z * p;
    history.advance(y, u);
    const core::Vec3 pred(y(0), y(1), y(2)), plant(r.h1[k], r.h2[k], r.h3[k]);
    f.t.push_back(r.t[k]);
    f.predicted.push_back(pred);
    f.plant.push_back(plant);
    sum += (pred - plant).squaredNorm();
    f.max_error = std::max(f.max_error, (pred - plant).cwiseAbs().maxCoeff());
  }
  f.rms_error = n > 0 ? std::sqrt(sum / n) : 0;
  return f;
}

// Training, then the closed loop with `control(Z, history, z_ref)` returning u_k for the reference
// `reference_at(k)` gives at step k; `failed()` tells whether this step's input is a fallback.
template <class Reference, class Control, class Failed>
ExperimentResult run_loop(const ThreeTankExperiment& x, Reference&& reference_at, Control&& control, Failed&& failed) {
  estimators::NarxIdentifier id(x.shape, x.kalman);
  plants::NarxRegressor history(x.shape);
  Eigen::VectorXd p(x.shape.n()), y(3), u(2);
  auto start = [&] {
    y.setZero();                                   // empty tanks
    history.reset(y, Eigen::VectorXd::Zero(2));
  };
  auto advance = [&] {                             // apply u, identify with {y_{k+1}, p_k} (4.16)
    const core::Vec2 Q = plants::limit_inflows(x.plant, core::Vec2(u(0), u(1)));
    u << Q(0), Q(1);
    history.regressor(u, p);
    const core::Vec3 h = plants::three_tank_step(x.plant, core::Vec3(y(0), y(1), y(2)), Q, x.Ts);
    y << h(0), h(1), h(2);
    id.update(p, y);
    history.advance(y, u);
  };
  start();
  const long n_train = std::lround(x.training_s / x.Ts);
  for (long k = 0; k < n_train; ++k) {
    const double q = training_inflow(k * x.Ts, x.reading);
    u << q, q;
    advance();
  }
  ExperimentResult r;
  start();
  const long n_steps = std::lround(x.run_s / x.Ts);
  // t = 0 ... run_s: the sample at run_s is the last one counted (its input is computed, applied to
  // nothing counted after it); after each step: e_k+1 for k = 0 .. n_steps - 1.
  const bool from_zero = x.samples == RunSamples::kZeroToEnd;
  const long n_run = from_zero ? n_steps + 1 : n_steps;
  const long k_free = x.free_run_span_s > 0 ? std::lround(x.free_run_start_s / x.Ts) : -1;
  Eigen::MatrixXd Z_frozen;
  plants::NarxRegressor free_history(x.shape);
  double su = 0, se = 0;
  Eigen::Vector2d u_prev = Eigen::Vector2d::Zero();
  for (long k = 0; k < n_run; ++k) {
    if (k == k_free) {
      Z_frozen = id.Z();
      free_history = history;
    }
    const double t_next = (k + 1) * x.Ts;
    const Eigen::Vector2d e_k = three_tank_reference(k * x.Ts) - x.L * y;   // at the sample, before the step
    u = control(id.Z(), history, reference_at(k));
    r.failed_solves += failed();
    advance();
    const Eigen::Vector2d e = from_zero ? e_k : Eigen::Vector2d(three_tank_reference(t_next) - x.L * y);
    su += u.squaredNorm();
    se += e.squaredNorm();
    for (int i = 0; i < 2; ++i) r.switchings += u(i) * u_prev(i) < 0;
    u_prev << u(0), u(1);
    r.t.push_back(t_next);
    r.h1.push_back(y(0));
    r.h2.push_back(y(1));
    r.h3.push_back(y(2));
    r.q1.push_back(u(0));
    r.q2.push_back(u(1));
    r.weight_change.push_back(id.weight_change());
    r.max_h3 = std::max(r.max_h3, y(2));
  }
  if (k_free >= 0) r.free_run = free_run(x, Z_frozen, free_history, r, k_free);
  r.mean_u2 = su / n_run;
  r.mean_e2 = se / n_run;
  r.final_weight_change = id.weight_change();
  r.identifier_healthy = id.health().ok;
  return r;
}

}  // namespace

ExperimentResult run_min_ls(const ThreeTankExperiment& x) {
  controllers::MinLsController ctrl(x.shape, {x.L, x.rank_tolerance});
  // (4.28): u_k steers y_k+1 to z_ref,k+1.
  return run_loop(
      x, [&](long k) { return three_tank_reference((k + 1) * x.Ts); },
      [&](const auto& Z, const auto& h, const auto& z_ref) { return ctrl.step(Z, h, z_ref); }, [] { return false; });
}

ExperimentResult run_predictive(const ThreeTankExperiment& x, const controllers::PredictiveParams& pc) {
  controllers::PredictiveController ctrl(x.shape, pc);
  const long ahead = x.pc_reference == PredictiveReference::kCurrent ? 0 : 1;   // (4.36): z_ref,k as printed
  return run_loop(
      x, [&](long k) { return three_tank_reference((k + ahead) * x.Ts); },
      [&](const auto& Z, const auto& h, const auto& z_ref) { return ctrl.step(Z, h, z_ref); },
      [&] { return !ctrl.status().ok; });
}

}  // namespace smcv::analysis
