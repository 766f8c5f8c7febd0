#include "analysis/studies/sliding_observers/named_examples.hpp"

#include <cmath>

#include <Eigen/Core>

#include "estimators/sliding_observers/barbot_observer.hpp"
#include "estimators/sliding_observers/edwards_spurgeon.hpp"
#include "estimators/sliding_observers/levant_differentiator.hpp"
#include "estimators/sliding_observers/utkin_observer.hpp"
#include "estimators/sliding_observers/walcott_zak.hpp"

namespace smcv::analysis {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

struct Motor {
  MatrixXd A = MatrixXd(3, 3), B = MatrixXd(3, 1), C = MatrixXd(2, 3);
  Motor() {
    A << 0, 1, 0, 0, -10, 1, 0, -0.02, -2;
    B << 0, 0, 2;
    C << 1, 0, 0, 0, 0, 1;
  }
};

// x' = A x + B (u + xi) with the observer stepped first; records ||x^ - x||.
template <class Observer>
ErrorTrace run_linear(const char* name, const Motor& m, Observer& obs, double xi_amplitude, double t_end, int every) {
  const double dt = 1e-4;
  ErrorTrace tr{name, dt, {}, {}};
  VectorXd x(3), u(1);
  x << 0.5, 0, 0;
  obs.reset(x + VectorXd::Constant(3, 0.5));
  for (long k = 0; k * dt < t_end; ++k) {
    const double t = k * dt;
    u(0) = 2 * std::sin(1.3 * t);
    const VectorXd y = m.C * x;
    obs.step(u, y, dt);
    x += dt * (m.A * x + m.B * (u(0) + xi_amplitude * std::sin(3 * t)));
    if (k % every == 0) {
      tr.t.push_back(t + dt);
      tr.error.push_back((obs.x_hat() - x).norm());
    }
  }
  return tr;
}

}  // namespace

std::vector<ErrorTrace> named_example_traces(double t_end, int every) {
  std::vector<ErrorTrace> out;
  const Motor m;
  {
    Eigen::VectorXcd poles(1);
    poles(0) = -3;
    estimators::UtkinObserver probe({m.A, m.B, m.C, poles, 1});
    estimators::UtkinObserver obs({m.A, m.B, m.C, poles, 1.5 * probe.required_rho(1.0)});
    out.push_back(run_linear("Utkin (DC motor)", m, obs, 0, t_end, every));
  }
  {
    estimators::WalcottZakObserver obs({m.A, m.B, m.C, 0.5, 0.2});
    out.push_back(run_linear("Walcott-Zak (DC motor)", m, obs, 0.5, t_end, every));
  }
  {
    VectorXd poles(2);
    poles << -2, -3;
    estimators::EdwardsSpurgeonParams p{m.A, m.B, m.B, m.C, poles, VectorXd(), 1, 0};
    const estimators::EdwardsSpurgeonObserver probe(p);
    p.rho = probe.required_rho(1.0, 0.5, 0.2);
    estimators::EdwardsSpurgeonObserver obs(p);
    out.push_back(run_linear("Edwards-Spurgeon (DC motor)", m, obs, 0.5, t_end, every));
  }
  {
    const double dt = 1e-4;
    ErrorTrace tr{"Barbot (Van der Pol)", dt, {}, {}};
    const estimators::TriangularRow row = [](int i, const estimators::TriangularState& z, double u) {
      return i == 0 ? 0.0 : (1 - z[0] * z[0]) * z[1] - z[0] + u;
    };
    estimators::BarbotObserver obs({2, {40, 20}, 0.01}, row);
    estimators::TriangularState z{2, 1}, zh{2, 0};   // an initial error of 1 in zeta_2
    obs.reset(zh);
    for (long k = 0; k * dt < t_end; ++k) {
      const double u = 0.5 * std::sin(k * dt);
      obs.step(z[0], u, dt);
      const double d0 = z[1], d1 = row(1, z, u);
      z[0] += dt * d0;
      z[1] += dt * d1;
      if (k % every == 0) {
        tr.t.push_back((k + 1) * dt);
        tr.error.push_back(std::hypot(obs.zeta_hat()[0] - z[0], obs.zeta_hat()[1] - z[1]));
      }
    }
    out.push_back(tr);
  }
  {
    const double tau = 1e-4;
    ErrorTrace tr{"Levant n = 3 (sin 0.5t + cos 0.5t)", tau, {}, {}};
    estimators::LevantDifferentiator d({3, 1.0, estimators::levant_2003_lambdas(), estimators::DifferentiatorForm::recursive,
                                        controllers::Discretization::explicit_euler});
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
