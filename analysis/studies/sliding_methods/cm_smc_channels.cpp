// Algorithm 1 with m inputs (Section 4.2, (4.59)-(4.64)) and Theorem 6 per channel, on seeded random systems.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "analysis/studies/sliding_methods/method_checks.hpp"
#include "controllers/adaptive_smc/cm_smc.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "proofs_check/model_free/cm_smc_bounds.hpp"

namespace smcv::analysis {

std::vector<MethodCheck> check_multi_input_cm_smc(unsigned long long seed, int runs, bool permuted_signs,
                                                  const MultiInputCmSmcFamily& f) {
  core::Rng rng = core::make_rng(seed, 14);
  const int m = f.channels;
  MethodCheck ret{fmt::format("Algorithm 1 with m = {} inputs (4.59)-(4.64)", m), "return to the layer (Theorem 6) per channel",
                  "Theorem 6, (4.73)", 0, 0, 0, ""};
  MethodCheck gain{fmt::format("Algorithm 1 with m = {} inputs (4.59)-(4.64)", m), "gain peak over each excursion",
                   "(4.66), Theorem 6", 0, 0, 0, ""};
  int excursions = 0, open_at_end = 0;
  const controllers::CmSmcParams law{f.psi, f.p, f.xi, f.kappa, f.xi * f.psi, f.u_max};
  for (int run = 0; run < runs; ++run) {
    // sigma_i' = v_i + m_i u_i (4.59)-(4.60), v_i = a_i sin(w_i t + phi_i) + c_i tanh(sigma_{i+1}) + b_i square(t / P_i),
    // |v_i| <= a_i + c_i + b_i = v_M,i; m_i = s_i m0_i (1 + 0.3 cos(w'_i t)), |m_i| >= 0.7 m0_i = m_m,i (4.61).
    std::vector<double> a(m), c(m), b(m), w(m), phi(m), P(m), m0(m), wm(m), v_M(m), m_m(m);
    Eigen::VectorXd sign(m), told(m), sigma(m), u_star = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      a[i] = core::uniform(rng, 0.1, 0.4), c[i] = core::uniform(rng, 0.1, 0.3), b[i] = core::uniform(rng, 0.3, 0.8);
      w[i] = core::uniform(rng, 0.5, 3), phi[i] = core::uniform(rng, 0, 6.3), P[i] = core::uniform(rng, 2, 5);
      m0[i] = core::uniform(rng, 0.5, 2), wm[i] = core::uniform(rng, 0.5, 3);
      sign(i) = core::uniform(rng, -1, 1) < 0 ? -1 : 1;
      sigma(i) = core::uniform(rng, -3, 3) * f.psi;
      v_M[i] = a[i] + c[i] + b[i], m_m[i] = 0.7 * m0[i];
    }
    for (int i = 0; i < m; ++i) told(i) = permuted_signs ? sign((i + 1) % m) : sign(i);   // the broken variant's index slip
    controllers::MultiInputCmSmc ctrl(std::vector<controllers::CmSmcParams>(static_cast<std::size_t>(m), law));
    struct Open {
      bool active = false;
      double t1 = 0, bound = 0, gain_bound = 0, max_gain = 0;
    };
    std::vector<Open> ex(static_cast<std::size_t>(m));
    const long steps = std::lround(f.t_end / f.dt), per_sample = std::max(1L, std::lround(f.Ts / f.dt));
    for (long k = 0; k <= steps; ++k) {
      const double t = k * f.dt;
      if (k % per_sample == 0)   // u* held over Ts (4.62)-(4.63): a stand-in for the predictive input (Theorem 6 holds for any)
        for (int i = 0; i < m; ++i) u_star(i) = std::clamp(-2 * sigma(i) / (sign(i) * m0[i]), -f.u_max, f.u_max);
      for (int i = 0; i < m; ++i) {   // Theorem 6's monitor, on sigma and the gain before this step's update
        auto& e = ex[static_cast<std::size_t>(i)];
        const bool outside = std::abs(sigma(i)) > f.psi;
        if (e.active && !outside) {
          ++excursions;
          count(ret, t - e.t1, e.bound, 0.0);
          count(gain, e.max_gain, e.gain_bound, 0.0);
          e.active = false;
        }
        if (!e.active && outside && k > 0) {
          const auto bound = proofs_check::return_time_bound({std::abs(sigma(i)), f.psi, ctrl.channel(i).gain(), f.kappa, v_M[i],
                                                              m_m[i], f.u_max, 0, f.dt});
          e = {true, t, bound.exists ? bound.T : 1e300, bound.exists ? bound.gain_peak : 1e300, ctrl.channel(i).gain()};
        }
      }
      if (k == steps) break;
      const Eigen::VectorXd& u = ctrl.step(sigma, u_star, told, f.dt);
      Eigen::VectorXd next = sigma;
      for (int i = 0; i < m; ++i) {
        auto& e = ex[static_cast<std::size_t>(i)];
        if (e.active) e.max_gain = std::max(e.max_gain, ctrl.channel(i).gain());
        const double square = std::sin(2 * std::numbers::pi * t / P[i] + phi[i]) >= 0 ? 1.0 : -1.0;
        const double v = a[i] * std::sin(w[i] * t + phi[i]) + c[i] * std::tanh(sigma((i + 1) % m)) + b[i] * square;
        const double mi = sign(i) * m0[i] * (1 + 0.3 * std::cos(wm[i] * t));
        next(i) += f.dt * (v + mi * u(i));   // v and m held over the step: exact for the held input
      }
      sigma = next;
    }
    for (int i = 0; i < m; ++i) {   // an excursion still open at the end counts once it has outlived its bound
      const auto& e = ex[static_cast<std::size_t>(i)];
      if (!e.active) continue;
      ++open_at_end;
      if (f.t_end - e.t1 > e.bound) count(ret, f.t_end - e.t1, e.bound, 0.0);
    }
  }
  ret.note = fmt::format("{} excursions over {} runs of {} s ({} still open at the end); u* held over Ts = {} s, a stand-in "
                         "for the predictive input; psi = {}, kappa = {}, u_max = {}{}", excursions, runs, f.t_end, open_at_end,
                         f.Ts, f.psi, f.kappa, f.u_max, permuted_signs ? "; sgn(m_i) taken from channel i + 1 (broken)" : "");
  gain.note = "k <= k1 + kappa S_max T over each excursion (proofs_check/model_free/cm_smc_bounds.hpp)";
  return {ret, gain};
}

}  // namespace smcv::analysis
