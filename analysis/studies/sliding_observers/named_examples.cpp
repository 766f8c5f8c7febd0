#include "analysis/studies/sliding_observers/named_examples.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "analysis/common/sampled_loop.hpp"
#include "estimators/sliding_observers/barbot_observer.hpp"
#include "estimators/sliding_observers/edwards_spurgeon.hpp"
#include "estimators/sliding_observers/levant_differentiator.hpp"
#include "estimators/sliding_observers/utkin_observer.hpp"
#include "estimators/sliding_observers/walcott_zak.hpp"

namespace smcv::analysis {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// x' = A x + B u + M xi with the observer stepped first; records ||x^ - x||.
template <class Observer>
ErrorTrace run_linear(const std::string& name, const ObservedSystem& m, const MatrixXd& M, Observer& obs, double xi_amplitude,
                      double t_end, int every) {
  const double dt = 1e-4;
  ErrorTrace tr{name, dt, {}, {}};
  const long n = m.A.rows();
  VectorXd x = VectorXd::Zero(n), u(m.B.cols()), xi(M.cols());
  x(0) = 0.5;
  obs.reset(x + VectorXd::Constant(n, 0.5));
  // u and xi held over the interval; the observer samples y = C x.
  struct Held {
    VectorXd u, xi;
  };
  auto field = [&](const VectorXd& y, const Held& h) -> VectorXd { return m.A * y + m.B * h.u + M * h.xi; };
  double sampled_at = 0;
  auto control = [&](long k, double, const VectorXd& y) -> Sample<Held, VectorXd> {
    const double t = k * dt;   // the instants counted, t_k = k dt
    for (long j = 0; j < u.size(); ++j) u(j) = 2 * std::sin(1.3 * t + j);
    for (long j = 0; j < xi.size(); ++j) xi(j) = xi_amplitude * std::sin(3 * t + j);
    obs.step(u, m.C * y, dt);
    sampled_at = t;
    return {{u, xi}, field(y, {u, xi})};
  };
  auto event = [&](long k, double, const VectorXd& y) {   // the error at the end of every `every`-th interval
    if ((k - 1) % every == 0) {
      tr.t.push_back(sampled_at + dt);
      tr.error.push_back((obs.x_hat() - y).norm());
    }
    return k * dt >= t_end;
  };
  double t = 0;
  if (t_end > 0) run_sampled(x, t, {dt}, control, field, no_monitor, event);
  return tr;
}

bool listed(const std::vector<std::string>& observers, const char* name) {
  return std::find(observers.begin(), observers.end(), name) != observers.end();
}

}  // namespace

std::vector<ErrorTrace> named_example_traces(const ObservedSystem& m, const std::vector<std::string>& observers,
                                             const ObserverDesigns& d, double t_end, int every) {
  std::vector<ErrorTrace> out;
  const long n = m.A.rows(), p = m.C.rows();
  const double e0 = 0.5 * std::sqrt(static_cast<double>(n));   // ||x~(t0)||
  if (listed(observers, "utkin")) {
    const Eigen::VectorXcd poles = Eigen::VectorXcd::Constant(n - p, d.utkin_pole);
    const estimators::UtkinObserver probe({m.A, m.B, m.C, poles, 1});
    // y~(t0) = 0.5 per output here, so not the sliding-from-t0 setting: rho a factor over the e1 gain.
    estimators::UtkinObserver obs({m.A, m.B, m.C, poles, d.utkin_rho_factor * probe.required_rho(e0 * (probe.T().norm()))});
    out.push_back(run_linear("Utkin (" + m.name + ")", m, m.B, obs, 0, t_end, every));
  }
  if (listed(observers, "walcott_zak")) {
    estimators::WalcottZakObserver obs({m.A, m.B, m.C, d.xi_M, d.walcott_zak_eta});
    out.push_back(run_linear("Walcott-Zak (" + m.name + ")", m, m.B, obs, d.xi_M, t_end, every));
  }
  if (listed(observers, "edwards_spurgeon")) {
    estimators::EdwardsSpurgeonParams ep{m.A, m.B, m.M, m.C, edwards_spurgeon_poles(d, p), VectorXd(), 1, 0};
    const estimators::EdwardsSpurgeonObserver probe(ep);
    ep.rho = probe.required_rho(e0 * probe.T().norm(), d.xi_M, d.edwards_spurgeon_eta);
    estimators::EdwardsSpurgeonObserver obs(ep);
    out.push_back(run_linear("Edwards-Spurgeon (" + m.name + ")", m, m.M, obs, d.xi_M, t_end, every));
  }
  {
    const double dt = 1e-4;
    ErrorTrace tr{"Barbot (Van der Pol)", dt, {}, {}};
    const estimators::TriangularRow row = [](int i, const estimators::TriangularState& z, double u) {
      return i == 0 ? 0.0 : (1 - z[0] * z[0]) * z[1] - z[0] + u;
    };
    estimators::BarbotObserver obs({2, {40, 20}, 0.01}, row);
    const estimators::TriangularState zh{2, 0};   // an initial error of 1 in zeta_2
    obs.reset(zh);
    // The oscillator (zeta1, zeta2) under u held over the interval; the observer samples zeta1.
    auto field = [&](const Eigen::Vector2d& z, double u) -> Eigen::Vector2d { return {z(1), row(1, {z(0), z(1)}, u)}; };
    auto control = [&](long k, double, const Eigen::Vector2d& z) -> Sample<double, Eigen::Vector2d> {
      const double u = 0.5 * std::sin(k * dt);
      obs.step(z(0), u, dt);
      return {u, field(z, u)};
    };
    auto event = [&](long k, double, const Eigen::Vector2d& z) {
      if ((k - 1) % every == 0) {
        tr.t.push_back(k * dt);
        tr.error.push_back(std::hypot(obs.zeta_hat()[0] - z(0), obs.zeta_hat()[1] - z(1)));
      }
      return k * dt >= t_end;
    };
    Eigen::Vector2d z{2, 1};
    double t = 0;
    if (t_end > 0)
      run_sampled(z, t, {dt}, control, field, no_monitor, event);
    out.push_back(tr);
  }
  {
    const double tau = 1e-4;
    ErrorTrace tr{"Levant n = 3 (sin 0.5t + cos 0.5t)", tau, {}, {}};
    estimators::LevantDifferentiator d({3, 1.0, estimators::levant_2003_lambdas(), estimators::DifferentiatorForm::recursive,
                                        numerics::Discretization::explicit_euler});
    auto f = [](int j, double t) {
      const double w = std::pow(0.5, j);
      return w * (std::sin(0.5 * t + j * M_PI / 2) + std::cos(0.5 * t + j * M_PI / 2));
    };
    d.reset(f(0, 0));
    for (long k = 0; k * tau < t_end; ++k) {
      const auto& z = d.step(f(0, k * tau), tau);
      const double t = k * tau + d.estimate_lead(tau);
      if (k % every == 0) {
        double e = 0;
        for (int i = 0; i <= 3; ++i) e = std::max(e, std::abs(z[static_cast<std::size_t>(i)] - f(i, t)));
        tr.t.push_back(t);
        tr.error.push_back(e);
      }
    }
    out.push_back(tr);
  }
  return out;
}

}  // namespace smcv::analysis
