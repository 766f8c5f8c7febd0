#include "analysis/studies/sliding_methods/method_checks.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "controllers/adaptive_smc/edwards_shtessel.hpp"
#include "numerics/slicot.hpp"
#include "controllers/linear_smc/integral_tracking.hpp"
#include "controllers/linear_smc/linear_smc.hpp"
#include "controllers/linear_smc/output_feedback.hpp"
#include "core/errors.hpp"
#include "controllers/linear_smc/unmatched.hpp"
#include "controllers/higher_order_smc/arbitrary_order.hpp"
#include "controllers/relay_smc/mimo_relay.hpp"
#include "controllers/terminal_smc/fast_terminal.hpp"
#include "controllers/terminal_smc/terminal_chain.hpp"
#include "controllers/constrained_smc/computed_torque.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "core/math.hpp"
#include "core/random.hpp"
#include "plants/two_link_robot.hpp"
#include "proofs_check/constrained_smc/psi_bound.hpp"

namespace smcv::analysis {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {

MatrixXd random(core::Rng& rng, int r, int c, double lo = -1, double hi = 1) {
  MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = core::uniform(rng, lo, hi);
  return M;
}

VectorXcd real_poles(core::Rng& rng, int k) {
  VectorXcd p(k);
  for (int i = 0; i < k; ++i) p(i) = -core::uniform(rng, 0.5, 3);
  return p;
}

// The synthetic plants' x' = A x + B v, v the held input plus the matched disturbance (sampled_loop.hpp).
VectorXd linear_field(const MatrixXd& A, const MatrixXd& B, const VectorXd& x, const VectorXd& v) {
  return A * x + B * v;
}
auto field_of(const MatrixXd& A, const MatrixXd& B) {
  return [&A, &B](const VectorXd& x, const VectorXd& v) -> VectorXd { return linear_field(A, B, x, v); };
}
// Convergence is the start of the final stay inside a band: a crossing during the reaching phase does
// not count. `since` is the time of the last entry, -1 while outside.
struct FinalStay {
  double since = -1;
  void at(double time, bool inside) {
    if (!inside) since = -1;
    else if (since < 0) since = time;
  }
};


// A unit vector turning slowly with t, for the unmatched broken variant.
VectorXd random_direction(int n, int run, double t) {
  VectorXd d(n);
  for (int i = 0; i < n; ++i) d(i) = std::sin((i + 1) * 0.7 * t + run + i);
  return d / d.norm();
}

}  // namespace

MethodCheck check_unit_vector(unsigned long long seed, int runs, double scale, const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 1);
  MethodCheck out{"unit vector (2.17)-(2.27)", "reaching time", "(2.39)", 0, 0, 0, ""};
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    controllers::UnitVectorParams p{A, B, controllers::sliding_surface_by_poles(rf, real_poles(rng, n - m)),
                                    -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2), f.xi_M, f.gamma, 0,
                                    numerics::Discretization::explicit_euler, 0};
    controllers::UnitVectorSmc c(p);
    VectorXd x = 2 * random(rng, n, 1);
    const double bound = c.reaching_time_bound(x), dt = f.dt;
    const MatrixXd SB = p.S * p.B;
    // Reached: sqrt(V) within ten times the band one Euler step of the discontinuous law can open (a
    // priori, from dt and the gains); the time to that band is below the time to sigma = 0.
    const double band = 20 * dt * (SB.norm() * scale * p.xi_M + c.ks()) * std::sqrt(c.P2().norm());
    double t = 0, reached = -1;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<VectorXd, VectorXd> {
      const VectorXd& u = c.step(y);
      VectorXd xi(m);
      if (run % 2 == 0) {   // adversarial: along (SB)^T P2 sigma, pushing V up
        const VectorXd dir = SB.transpose() * c.P2() * c.sigma();
        xi = dir.norm() > 0 ? VectorXd(scale * p.xi_M * dir / dir.norm()) : VectorXd::Zero(m);
      } else {
        xi << std::sin(3 * time + run), std::cos(3 * time + run);
        xi *= scale * p.xi_M;
      }
      const VectorXd v = u + xi;
      return {v, linear_field(A, B, y, v)};
    };
    run_sampled(x, t, {dt}, control, field_of(A, B), no_monitor, [&](long, double time, const VectorXd& y) {
      if (std::sqrt(c.lyapunov(p.S * y)) <= band) reached = time;
      return reached >= 0 || time >= 3 * bound + 1;
    });
    count(out, reached < 0 ? 1e9 : reached, bound, 2 * dt);
  }
  return out;
}

std::vector<MethodCheck> check_integral_tracking(unsigned long long seed, int runs, double scale, bool unmatched,
                                                 const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 9);
  MethodCheck reach{"integral tracking (2.44)-(2.59)", "reaching time", "(2.39) for (2.59)", 0, 0, 0, ""};
  MethodCheck inv{"integral tracking (2.44)-(2.59)", "invariance: zeta1 follows (2.55)", "(2.55), (2.10)", 0, 0, 0, ""};
  double worst_track = 0;
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m), Cr = random(rng, m, n);
    controllers::IntegralTrackingParams p{A, B, Cr, real_poles(rng, n), -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2),
                                          f.xi_M, f.gamma};
    if (!core::all_hold(controllers::check(p))) continue;   // an invariant zero at the origin: no design
    controllers::IntegralTrackingSmc c(p);
    VectorXd x = random(rng, n, 1), w = VectorXd::Zero(m);
    const VectorXd wc = random(rng, m, 1);
    const double bound = c.reaching_time_bound(x), dt = f.dt, t_end = bound + 8;
    // The band one Euler step of (2.56) opens (as for the unit vector), and the invariance bound: with
    // A_s = V diag V^-1, zeta1 - zeta1_nominal stays below kappa(V) ||A*12|| sup|sigma| / |slowest pole|,
    // doubled for Euler, all computed before the run.
    const double band = 20 * dt * (B.norm() * scale * p.xi_M + c.ks()) * std::sqrt(c.P2().norm());
    const double lmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(c.P2()).eigenvalues().minCoeff();
    const Eigen::EigenSolver<MatrixXd> es(c.sliding_matrix());
    const Eigen::JacobiSVD<Eigen::MatrixXcd> sv(es.eigenvectors());
    const double kappa = sv.singularValues()(0) / sv.singularValues()(n - 1);
    const double slowest = -es.eigenvalues().real().maxCoeff();
    const double inv_bound = 2 * kappa * c.A12_star().norm() * (band / std::sqrt(lmin)) / slowest;
    double t = 0, reached = -1, dev = 0;
    VectorXd nominal(n), nominal_rate(n);
    // The broken variant's disturbance lies in the complement of B's range: its orthogonal projector.
    const MatrixXd off_range = MatrixXd::Identity(n, n) - B * (B.transpose() * B).inverse() * B.transpose();
    struct Held {
      VectorXd v, unmatched;   // the input plus the matched disturbance; the unmatched disturbance
    };
    auto field = [&](const VectorXd& y, const Held& h) -> VectorXd {
      return unmatched ? VectorXd(A * y + B * h.v + h.unmatched) : linear_field(A, B, y, h.v);
    };
    auto control = [&](long, double time, const VectorXd& y) -> Sample<Held, VectorXd> {
      const VectorXd& u = c.step(y, w, dt);
      VectorXd xi(m);
      if (run % 2 == 0) {   // adversarial along (S2 B~2)^T P2 sigma, as for the unit vector
        const VectorXd dir = c.P2() * c.sigma();
        xi = dir.norm() > 0 ? VectorXd(scale * p.xi_M * dir / dir.norm()) : VectorXd::Zero(m);
      } else {
        xi << std::sin(3 * time + run), std::cos(2 * time + run);
        xi *= scale * p.xi_M / std::sqrt(2.0);
      }
      // The broken variant: the same disturbance outside the range of B, which (2.10) does not cover.
      const Held h = unmatched ? Held{u, off_range * random_direction(n, run, time) * xi.norm()} : Held{u + xi, VectorXd()};
      return {h, field(y, h)};
    };
    auto observe = [&](long, double time, const VectorXd&, const Sample<Held, VectorXd>&) {
      if (reached < 0 && std::sqrt(c.lyapunov(c.sigma())) <= band) {
        reached = time;
        nominal = c.zeta().head(n);
      }
      if (reached >= 0) {
        dev = std::max(dev, (c.zeta().head(n) - nominal).norm());
        nominal_rate.noalias() = c.sliding_matrix() * nominal;   // (2.55)
        nominal_rate.noalias() += c.N1() * w;
        nominal += dt * nominal_rate;
      }
    };
    auto event = [&](long, double time, const VectorXd&) {
      w += dt * (-2.0 * (w - wc));   // the reference filter (2.44), Phi = -2 I
      return time >= t_end;
    };
    if (t < t_end) run_sampled(x, t, {dt}, control, field, observe, event);
    count(reach, reached < 0 ? 1e9 : reached, bound, 2 * dt);
    if (reached >= 0) count(inv, dev, inv_bound, 0);
    else count(inv, 1e9, inv_bound, 0);
    worst_track = std::max(worst_track, (Cr * x - wc).norm() / (1 + wc.norm()));
  }
  inv.note = fmt::format("|y_r(T) - w_c| / (1 + |w_c|) <= {:.3g} in every run", worst_track);
  return {reach, inv};
}

MethodCheck check_boundary_layer(unsigned long long seed, int runs, double scale, const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 4);
  MethodCheck out{"boundary layer (2.119)-(2.120)", "ultimate bound on ||sigma||", "(2.119)", 0, 0, 0, ""};
  long with_layer = 0, without = 0;
  int left_b = 0;          // runs whose tail leaves the thesis's domain B (2.118)
  double worst_b = 0;      // sup over the tails of sigma^T P2 sigma / (delta^2 / 2)
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    const MatrixXd S = controllers::sliding_surface_by_poles(rf, real_poles(rng, n - m));
    double sup_b = 0;
    const MatrixXd U = -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2);
    const VectorXd x0 = 2 * random(rng, n, 1);
    double sup_tail = 0, bound = 0;
    for (double delta : {f.delta, 0.0}) {
      controllers::UnitVectorSmc c({A, B, S, U, f.xi_M, f.gamma, delta, numerics::Discretization::explicit_euler, 0});
      const double t_end = c.reaching_time_bound(x0) + 3, dt = f.dt;
      VectorXd x = x0;
      double t = 0, prev = 0, sampled_at = 0;
      long switches = 0;
      auto control = [&](long, double time, const VectorXd& y) -> Sample<VectorXd, VectorXd> {
        const VectorXd& u = c.step(y);
        switches += u(0) * prev < 0;
        prev = u(0);
        VectorXd xi(m);
        xi << std::sin(7 * time + run), std::cos(7 * time + run);
        const VectorXd v = u + scale * f.xi_M * xi;
        sampled_at = time;
        return {v, linear_field(A, B, y, v)};
      };
      // The tail: the last second of samples, each read at the end of its interval.
      auto event = [&](long, double time, const VectorXd& y) {
        if (delta > 0 && sampled_at > t_end - 1) {
          sup_tail = std::max(sup_tail, (S * y).norm());
          sup_b = std::max(sup_b, c.lyapunov(S * y) / (delta * delta / 2));   // (2.118): B is V < delta^2 / 2
        }
        return time >= t_end;
      };
      if (t < t_end) run_sampled(x, t, {dt}, control, field_of(A, B), no_monitor, event);
      (delta > 0 ? with_layer : without) += switches;
      if (delta > 0) bound = c.ultimate_sigma_bound();
    }
    count(out, sup_tail, bound, 1e-6);
    left_b += sup_b >= 1;
    worst_b = std::max(worst_b, sup_b);
  }
  out.note = fmt::format("sign changes of u1: {} with the layer, {} without; the thesis's domain B (2.118), "
                         "sigma^T P2 sigma < delta^2 / 2, is left in the tail of {} of {} runs (worst {:.3g} x its level): "
                         "(2.119)'s switch at ||P2 sigma|| = delta is not B's boundary, and B is not kept under these admissible "
                         "disturbances; the bound checked is the one derived from the switch",
                         with_layer, without, left_b, runs, worst_b);
  return out;
}

MethodCheck check_unmatched(unsigned long long seed, int runs, bool ignore_unmatched, const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 11);
  MethodCheck out{"unmatched uncertainty (2.63)-(2.67)", "||z1|| within the envelope of (2.66)", "(2.66)", 0, 0, 0, ""};
  int left_band = 0;   // runs whose sigma left the band after reaching: the envelope's premise failed
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2, k = n - m;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto rf = controllers::regular_form(A, B);
    const MatrixXd S = controllers::sliding_surface_by_poles(rf, real_poles(rng, k));
    const MatrixXd M = (S * rf.T.transpose()).leftCols(k), A12 = rf.A_bar.topRightCorner(k, m);
    const auto env = controllers::reduced_order_envelope(rf.A_bar.topLeftCorner(k, k) - A12 * M);   // (2.66)
    // The gain covers the matched xi and what the unmatched f reaches sigma with, S f = M f~_u (S2 = I):
    // ||M f~_u|| <= ||M|| f_M = ||SB||_F (||M|| f_M / ||SB||_F).
    const MatrixXd SB = S * B;
    const double xi_design = f.xi_M + M.operatorNorm() * f.f_M / SB.norm();
    controllers::UnitVectorSmc c({A, B, S, -MatrixXd::Identity(m, m) * core::uniform(rng, 0.5, 2), xi_design, f.gamma, 0,
                                  numerics::Discretization::explicit_euler, 0});
    VectorXd x = 2 * random(rng, n, 1);
    const double reach_bound = c.reaching_time_bound(x), dt = f.dt;
    const double t_end = reach_bound + 12 * env.lambda_max + 1;
    // The band after reaching (as for the unit vector) and, off the surface, ||A12 sigma|| within twice it
    // (sigma moves by far less than the band over one interval): F, all before the run.
    const double band = 20 * dt * (SB.norm() * xi_design + c.ks()) * std::sqrt(c.P2().norm());
    const double p2_min = Eigen::SelfAdjointEigenSolver<MatrixXd>(c.P2()).eigenvalues().minCoeff();
    const double F = A12.operatorNorm() * 2 * band / std::sqrt(p2_min) + (ignore_unmatched ? 0.0 : f.f_M);
    struct Held {
      VectorXd v, f;   // the input plus the matched xi; the unmatched disturbance, in x's coordinates
    };
    auto field = [&](const VectorXd& y, const Held& h) -> VectorXd { return A * y + B * h.v + h.f; };
    double t = 0, reached = -1, W0 = 0, worst = 0;
    bool premise = true;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<Held, VectorXd> {
      const VectorXd& u = c.step(y);
      VectorXd xi(m);
      xi << std::sin(3 * time + run), std::cos(2 * time + run);
      const VectorXd z1 = (rf.T * y).head(k);
      VectorXd fu(k);
      if (run % 2 == 0 && (env.P * z1).norm() > 0) fu = env.P * z1 / (env.P * z1).norm();   // pushing W up
      else fu = random_direction(k, run, time);
      VectorXd fz = VectorXd::Zero(n);
      fz.head(k) = f.f_M * fu;   // f~ = [f~_u; 0]: unmatched only (the matched part is xi's)
      const Held h{u + xi * (f.xi_M / std::sqrt(2.0)), rf.T.transpose() * fz};
      return {h, field(y, h)};
    };
    auto observe = [&](long, double time, const VectorXd& y, const Sample<Held, VectorXd>&) {
      const VectorXd z1 = (rf.T * y).head(k);
      if (reached < 0) {
        if (std::sqrt(c.lyapunov(c.sigma())) <= band) reached = time, W0 = controllers::envelope_measure(env, z1);
        return;
      }
      if (std::sqrt(c.lyapunov(c.sigma())) > band) premise = false;
      worst = std::max(worst, z1.norm() / controllers::reduced_order_bound(env, W0, F, time - reached));
    };
    run_sampled(x, t, {dt, Integration::kRk4}, control, field, observe, [&](long, double time, const VectorXd&) {
      return time >= t_end;
    });
    if (reached < 0 || !premise) {
      ++left_band;
      continue;
    }
    count(out, worst, 1.0, 0.0);
  }
  out.note = fmt::format("f_M = {} unmatched (f~_u of (2.64)), xi_M = {} matched; sampled by RK4 under the held input; "
                         "{} runs not reaching or leaving the band (not counted){}",
                         f.f_M, f.xi_M, left_band, ignore_unmatched ? "; the envelope without f~_u (the matched-only claim)" : "");
  return out;
}

std::vector<MethodCheck> check_output_feedback(unsigned long long seed, int runs, bool undesigned, const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 13);
  MethodCheck reach{"output feedback (2.60)-(2.62), sigma = F y, n = 4, m = 2, p = 3", "reaching time", "(2.39)", 0, 0, 0, ""};
  MethodCheck slide{"output feedback (2.60)-(2.62), the sliding motion of S = F C", "||z1|| within the envelope of (2.10)",
                    "(2.10), (2.62)", 0, 0, 0, ""};
  int no_design = 0, left_box = 0, not_reached = 0;
  const double x_M = 8, margin = 0.3;   // ||x|| <= x_M sizes rho (monitored); the sliding motion's stability margin
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2, p = 3, k = n - m;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m), C = random(rng, p, n);
    const auto rf = controllers::regular_form(A, B);
    const double upsilon = core::uniform(rng, 0.5, 2);
    VectorXd x = random(rng, n, 1);
    controllers::OutputSurface design;
    try {
      design = controllers::design_output_surface(rf, C, margin);
    } catch (const core::InvalidParameter&) {
      ++no_design;   // no F with a stable sliding motion for this (A, B, C): nothing to verify
      continue;
    }
    // The broken variant runs the surface without its design step (K = 0) against the designed surface's claim.
    const auto used = undesigned ? controllers::output_surface(rf, C, MatrixXd::Zero(m, p - m)) : design;
    controllers::OutputFeedbackSmc c({A, B, C, used.F, -MatrixXd::Identity(m, m) * upsilon, x_M, f.xi_M, f.gamma});
    const auto env = controllers::reduced_order_envelope(design.A_s);
    const MatrixXd SB = used.S * B, A12 = rf.A_bar.topRightCorner(k, m);
    const double bound = c.reaching_time_bound(x), dt = f.dt;
    // As for the unit vector: the band one Euler step opens, times ten, from dt and the gains (a priori), and off
    // the surface ||A12 sigma|| within twice it: the envelope's F.
    const double band = 20 * dt * (SB.norm() * f.xi_M + c.rho()) * std::sqrt(c.P2().norm());
    const double p2_min = Eigen::SelfAdjointEigenSolver<MatrixXd>(c.P2()).eigenvalues().minCoeff();
    const double F = A12.operatorNorm() * 2 * band / std::sqrt(p2_min), t_end = bound + 12 * env.lambda_max + 1;
    double t = 0, reached = -1, W0 = 0, worst = 0;
    bool in_box = true;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<VectorXd, VectorXd> {
      const VectorXd& u = c.step(C * y);   // the outputs only (2.60)
      VectorXd xi(m);
      if (run % 2 == 0) {   // adversarial: along (S B)^T P2 sigma, pushing V up
        const VectorXd dir = SB.transpose() * c.P2() * c.sigma();
        xi = dir.norm() > 0 ? VectorXd(f.xi_M * dir / dir.norm()) : VectorXd::Zero(m);
      } else {
        xi << std::sin(3 * time + run), std::cos(2 * time + run);
        xi *= f.xi_M / std::sqrt(2.0);
      }
      const VectorXd v = u + xi;
      return {v, linear_field(A, B, y, v)};
    };
    double left_at = -1;
    auto observe = [&](long, double time, const VectorXd& y, const Sample<VectorXd, VectorXd>&) {
      if (y.norm() > x_M) in_box = false, left_at = time;
      if (!in_box) return;   // the claims are read while the assumption holds
      const VectorXd z1 = (rf.T * y).head(k);
      const double s = std::sqrt(c.lyapunov(used.S * y));
      if (reached < 0) {
        if (s <= band) reached = time, W0 = controllers::envelope_measure(env, z1);
        return;
      }
      worst = std::max(worst, z1.norm() / controllers::reduced_order_bound(env, W0, F, time - reached));
    };
    run_sampled(x, t, {dt, Integration::kRk4}, control, field_of(A, B), observe,
                [&](long, double time, const VectorXd&) { return !in_box || time >= t_end; });
    // rho is sized for ||x|| <= x_M only: after leaving, nothing is verified; a claim broken before, while the
    // assumption held, is a violation.
    if (reached >= 0) count(reach, reached, bound, 2 * dt);
    else if (in_box) count(reach, 1e9, bound, 2 * dt);                           // never reached
    else if (left_at > bound + 2 * dt) count(reach, left_at, bound, 2 * dt);     // not reached by the bound, in the box
    if (!in_box && worst <= 1) ++left_box;
    if (reached < 0) {
      ++not_reached;
      continue;
    }
    if (in_box || worst > 1) count(slide, worst, 1.0, 0.0);
  }
  reach.note = fmt::format("F from the reduced static output feedback problem (margin {}); {} systems without such an F, "
                           "{} runs leaving ||x|| <= {} (not counted){}", margin, no_design, left_box, x_M,
                           undesigned ? "; the surface without its design step (K = 0)" : "");
  slide.note = fmt::format("after reaching, z1' = A_s z1 + A12 sigma with ||A12 sigma|| within the band; {} runs did not reach",
                           not_reached);
  return {reach, slide};
}

MethodCheck check_arbitrary_order(unsigned long long seed, int runs, int r, int l, bool weak_gain,
                                  const ArbitraryOrderFamily& f) {
  core::Rng rng = core::make_rng(seed, 12 + 10 * r + l);
  const int rp = r - l;   // the plant's relative degree
  MethodCheck out{fmt::format("{}-sliding controller (2.128){}", r, l ? ", on u' (2.131)" : ""),
                  fmt::format("order of accuracy |sigma| = O(tau^{})", r), l ? "(2.129)-(2.131)" : "(2.126)-(2.128)", 0, 0, 0, ""};
  const double alpha = weak_gain ? 0.8 * f.psi_M / f.gamma_m : f.alpha[static_cast<std::size_t>(r - 1)];
  std::vector<double> worst_fits;
  for (int run = 0; run < runs; ++run) {
    VectorXd x0(rp + 1);
    for (int j = 0; j < rp; ++j) x0(j) = core::uniform(rng, -1, 1);
    x0(rp) = 0;   // the time, integrated with the state so that Psi(t) and Gamma(t) vary inside an interval
    const double w1 = core::uniform(rng, 0.5, 2), w2 = core::uniform(rng, 0.5, 2), p1 = core::uniform(rng, 0, 6.3),
                 p2 = core::uniform(rng, 0, 6.3);
    auto psi = [&](double t, double u) { return weak_gain ? -f.psi_M * core::sgn(u) : f.psi_M * std::sin(w1 * t + p1); };
    auto gain = [&](double t) {
      return weak_gain ? f.gamma_m : 0.5 * (f.gamma_m + f.gamma_M) + 0.5 * (f.gamma_M - f.gamma_m) * std::cos(w2 * t + p2);
    };
    // sigma^(rp) = Psi + Gamma u (2.126), u held over the interval; the last entry is t.
    auto field = [&](const VectorXd& y, const double& u) -> VectorXd {
      VectorXd dy(rp + 1);
      for (int j = 0; j + 1 < rp; ++j) dy(j) = y(j + 1);
      dy(rp - 1) = psi(y(rp), u) + gain(y(rp)) * u;
      dy(rp) = 1;
      return dy;
    };
    std::vector<double> sups;
    for (double tau : f.taus) {
      controllers::ArbitraryOrderSmc c(controllers::levant_2003_design(r, alpha), l);   // r <= 4: refused beyond
      VectorXd x = x0;
      double t = 0, sup = 0;
      std::array<double, controllers::kMaxSlidingOrder> d{};
      auto control = [&](long, double, const VectorXd& y) -> Sample<double, VectorXd> {
        for (int j = 0; j < rp; ++j) d[static_cast<std::size_t>(j)] = y(j);
        if (l == 1) d[static_cast<std::size_t>(rp)] = psi(y(rp), c.held_input()) + gain(y(rp)) * c.held_input();   // sigma^(rp)
        const double u = c.step(d.data(), tau);
        return {u, field(y, u)};
      };
      auto observe = [&](long, double time, const VectorXd& y, const Sample<double, VectorXd>&) {
        if (time >= 0.5 * f.t_end) sup = std::max(sup, std::abs(y(0)));
      };
      run_sampled(x, t, {tau, Integration::kRk4}, control, field, observe,
                  [&](long, double time, const VectorXd&) { return time >= f.t_end; });
      sups.push_back(std::isfinite(sup) ? sup : 1e300);
    }
    const double fitted = log_slope(f.taus, sups);
    const bool converged = sups.back() < 1e-2;   // the tail at the finest step is small at all
    count(out, converged && std::isfinite(fitted) ? std::abs(fitted - r) : 1e9, f.tolerance * r, 0.0);
    worst_fits.push_back(fitted);
  }
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (double v : worst_fits) lo = std::min(lo, v), hi = std::max(hi, v);
  out.note = fmt::format("alpha = {:g}{}, fitted orders in [{:.3g}, {:.3g}] over {} steps tau = {:g} ... {:g} s (RK4 under the held input)",
                         alpha, weak_gain ? " against a plant opposing the input" : "", lo, hi, f.taus.size(), f.taus.front(), f.taus.back());
  return out;
}

MethodCheck check_non_affine(unsigned long long seed, int runs, double gain_scale) {
  core::Rng rng = core::make_rng(seed, 13);
  MethodCheck out{"non-input-affine (2.98)-(2.104)", "reaching time |sigma(t0)| / eta on the augmented state", "(2.101)-(2.104)",
                  0, 0, 0, ""};
  const double X = 3, U = 4, dt = 1e-4, eta = 0.5;
  int left_box = 0;
  for (int run = 0; run < runs; ++run) {
    const double a = core::uniform(rng, 0.5, 2), b = core::uniform(rng, 0.5, 2), c = core::uniform(rng, 0.2, 0.6);
    const double D = core::uniform(rng, 0, 0.3), wd = core::uniform(rng, 0.5, 3), lambda = core::uniform(rng, 0.5, 2);
    const double w = core::uniform(rng, -1.5, 1.5), phase = core::uniform(rng, 0, 6.3);
    // On the box: |x'| <= a X + b (U + c) + D = V; Psi = (lambda - a) x' + d' with |d'| <= D wd, so
    // |Psi| <= |lambda - a| V + D wd = Psi_M; Gamma = b (1 + c cos u) in [b (1 - c), b (1 + c)].
    const double V = a * X + b * (U + c) + D, Psi_M = std::abs(lambda - a) * V + D * wd;
    const double G_m = b * (1 - c), G_M = b * (1 + c);
    const double k = gain_scale * (Psi_M + eta) / G_m;   // (2.104)'s gain
    auto d = [&](double t) { return D * std::sin(wd * t + phase); };
    // The augmented state (x, u, t): x' = f(x, u) + d, u' = v held over the interval (2.101), (2.103).
    auto field = [&](const VectorXd& y, const double& v) -> VectorXd {
      VectorXd dy(3);
      dy << -a * y(0) + b * (y(1) + c * std::sin(y(1))) + d(y(2)), v, 1;
      return dy;
    };
    VectorXd x(3);
    x << core::uniform(rng, -2, 2), 0, 0;
    auto sigma_of = [&](const VectorXd& y) { return field(y, 0.0)(0) + lambda * (y(0) - w); };   // e' + lambda e
    const double s0 = sigma_of(x), bound = controllers::relay_reaching_time(s0, eta);
    double t = 0, reached = -1;
    bool in_box = true;
    auto control = [&](long, double, const VectorXd& y) -> Sample<double, VectorXd> {
      const double v = -k * core::sgn(sigma_of(y));   // (2.104) on the augmented system
      return {v, field(y, v)};
    };
    // Reached: |sigma| within the band one step of the relay opens, 2 dt (Gamma_M k + Psi_M), a priori.
    const double band = 2 * dt * (G_M * k + Psi_M);
    auto observe = [&](long, double time, const VectorXd& y, const Sample<double, VectorXd>&) {
      in_box = in_box && std::abs(y(0)) <= X && std::abs(y(1)) <= U;
      if (reached < 0 && std::abs(sigma_of(y)) <= band) reached = time;
    };
    run_sampled(x, t, {dt, Integration::kRk4}, control, field, observe,
                [&](long, double time, const VectorXd&) { return reached >= 0 || time >= 3 * bound + 1; });
    if (!in_box) {
      ++left_box;
      continue;
    }
    count(out, reached < 0 ? 1e9 : reached, bound, 2 * dt);
  }
  out.note = fmt::format("x' = -a x + b (u + c sin u) + d(t), eta = {:g}, k = {:g} (Psi_M + eta) / Gamma_m; {} runs left the box "
                         "|x| <= {:g}, |u| <= {:g} (not counted)", eta, gain_scale, left_box, X, U);
  return out;
}

MethodCheck check_integral_smc(unsigned long long seed, int runs, double scale, const LinearFamily& f) {
  core::Rng rng = core::make_rng(seed, 5);
  MethodCheck out{"integral SMC (2.108)-(2.114)", "sigma at zero from t0", "(2.115)", 0, 0, 0, ""};
  for (int run = 0; run < runs; ++run) {
    const int n = 4, m = 2;
    const MatrixXd A = random(rng, n, n), B = random(rng, n, m);
    const auto lqr = numerics::solve_care(A, B, MatrixXd::Identity(n, n), MatrixXd::Identity(m, m));
    if (!lqr.status.ok) continue;   // the nominal law needs a stabilizable pair
    const MatrixXd G = B.transpose();
    const VectorXd x0 = 2 * random(rng, n, 1);
    controllers::IntegralSmc c({A, B, G, -MatrixXd::Identity(m, m), f.xi_M, f.gamma}, x0);
    const double dt = f.dt, band = 2 * dt * (c.ks() + (G * B).norm() * scale * f.xi_M);
    VectorXd x = x0;
    double t = 0, sup = 0;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<VectorXd, VectorXd> {
      const VectorXd u0 = -lqr.K * y;
      const VectorXd& u = c.step(y, u0, dt);
      sup = std::max(sup, c.sigma().norm());
      VectorXd xi(m);
      xi << std::sin(2 * time + run), std::cos(3 * time);
      xi *= scale * f.xi_M / std::sqrt(2.0);
      const VectorXd v = u + xi;
      return {v, linear_field(A, B, y, v)};
    };
    run_sampled(x, t, {dt}, control, field_of(A, B), no_monitor,
                [](long, double time, const VectorXd&) { return time >= 5; });
    count(out, sup, band, 0);
  }
  return out;
}

MethodCheck check_mimo_relay(unsigned long long seed, int runs, bool ignore_coupling, double dt) {
  core::Rng rng = core::make_rng(seed, 1);
  MethodCheck out{"MIMO relay (2.89)-(2.97)", "reaching time per channel", "(2.84)", 0, 0, 0, ""};
  bool nonnegative = true;
  for (int run = 0; run < runs; ++run) {
    const int m = 2 + run % 2;
    MatrixXd D = random(rng, m, m, 0, 1);
    D *= 0.6 / Eigen::EigenSolver<MatrixXd>(D).eigenvalues().cwiseAbs().maxCoeff();   // spectral radius 0.6
    MatrixXd Delta = D.array() * random(rng, m, m, -0.99, 0.99).array();
    for (int i = 0; i < m; ++i) Delta(i, i) = -0.99 * D(i, i);   // the diagonal weakening the gain
    const MatrixXd Bn = random(rng, m, m) + 2 * MatrixXd::Identity(m, m);
    const MatrixXd B = (MatrixXd::Identity(m, m) + Delta) * Bn;
    const MatrixXd A0 = random(rng, m, m, -3, 3);
    const VectorXd a_M = random(rng, m, 1, 0.2, 1), mu = random(rng, m, 1, 0.5, 2);
    controllers::MimoRelayParams p{Bn, D, a_M, mu, numerics::Discretization::explicit_euler, 0};
    if (ignore_coupling) p.D = D.diagonal().asDiagonal();
    controllers::MimoRelaySmc ctrl(p);
    VectorXd s = random(rng, m, 1, -2, 2);
    const VectorXd s0 = s, rho = VectorXd::Zero(m);
    VectorXd reached = VectorXd::Constant(m, -1), bound(m);
    for (int i = 0; i < m; ++i) bound(i) = controllers::relay_reaching_time_bound(s0(i), mu(i));
    const double t_end = 1.5 * bound.maxCoeff() + 0.1;
    // sigma' = a + B u (2.68) with a = A0 sigma + d, |d_i| <= a_M,i, the disturbance held over the interval.
    struct Held {
      VectorXd d, u;
    };
    auto field = [&](const VectorXd& y, const Held& h) -> VectorXd { return A0 * y + h.d + B * h.u; };
    double t = 0, sampled_at = 0;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<Held, VectorXd> {
      const VectorXd a_nom = A0 * y;
      const VectorXd& u = ctrl.step(y, a_nom, rho);
      nonnegative &= (ctrl.gains().array() >= 0).all();
      VectorXd d(m);
      for (int i = 0; i < m; ++i) d(i) = a_M(i) * (run % 2 ? core::sgn(y(i)) : std::sin(9 * time + i));
      sampled_at = time;
      return {{d, u}, a_nom + d + B * u};
    };
    // Reached: the band 1e-3, a priori >> dt k, at the end of the interval sampled at `sampled_at`.
    auto event = [&](long, double time, const VectorXd& y) {
      for (int i = 0; i < m; ++i)
        if (reached(i) < 0 && std::abs(y(i)) <= 1e-3) reached(i) = sampled_at;
      return time >= t_end;
    };
    if (t < t_end) run_sampled(s, t, {dt}, control, field, no_monitor, event);
    for (int i = 0; i < m; ++i) count(out, reached(i) < 0 ? 1e9 : reached(i), bound(i), 2 * dt);
  }
  out.note = nonnegative ? "gains non-negative in every step (Frobenius-Perron)" : "a negative gain occurred";
  return out;
}

MethodCheck check_fast_terminal(unsigned long long seed, int runs, bool flip_terminal_term, const TerminalFamilies& f) {
  core::Rng rng = core::make_rng(seed, 1);
  MethodCheck out{"fast terminal SM (2.138)", "reaching + convergence time", "(2.142)", 0, 0, 0, ""};
  const double dt = f.dt;
  for (int run = 0; run < runs; ++run) {
    controllers::FtsmParams p{core::uniform(rng, 0.5, 3), core::uniform(rng, 0.5, 3), core::uniform(rng, f.ftsm_gamma[0], f.ftsm_gamma[1]),
                              0, 1e-9};
    const double psi_M = core::uniform(rng, 0.5, 2);
    p.k = psi_M + f.eta;
    const double eta = p.k - psi_M;
    controllers::FtsmParams law = p;
    if (flip_terminal_term) law.beta = -p.beta;
    const double e = core::uniform(rng, -2, 2), v = core::uniform(rng, -1, 1);
    const double sigma0 = controllers::ftsm_sigma(p, e, v);
    // While reaching, |sigma| <= |sigma0| and e' = sigma - alpha e - beta |e|^gamma sgn(e), so
    // |e| <= max(|e0|, |sigma0| / alpha): the start of (2.142), a priori.
    const double tr = controllers::relay_reaching_time(sigma0, eta);
    const double bound = tr + controllers::ftsm_convergence_time(p, std::max(std::abs(e), std::abs(sigma0) / p.alpha));
    double t = 0;
    FinalStay reached;
    // (e, e'): e'' = u + d, u cancels the known part of (2.140); d held over the interval.
    auto field = [](const core::Vec2& y, double u_plus_d) -> core::Vec2 { return {y(1), u_plus_d}; };
    auto control = [&](long, double time, const core::Vec2& y) -> Sample<double, core::Vec2> {
      const double e_k = y(0), v_k = y(1);
      const double d = run % 2 ? psi_M * std::sin(5 * time + run) : psi_M * core::sgn(controllers::ftsm_sigma(law, e_k, v_k));
      const double u = -controllers::ftsm_sigma_rate_known(law, e_k, v_k) - law.k * core::sgn(controllers::ftsm_sigma(law, e_k, v_k));
      return {u + d, field(y, u + d)};
    };
    core::Vec2 x{e, v};
    run_sampled(x, t, {dt}, control, field, no_monitor, [&](long, double time, const core::Vec2& y) {
      reached.at(time, std::abs(y(0)) <= 1e-3);   // the band 1e-3, a priori
      return time >= 3 * bound + 1;
    });
    count(out, reached.since < 0 ? 1e9 : reached.since, bound, 10 * dt);
  }
  return out;
}

MethodCheck check_robot_fast_terminal(unsigned long long seed, int runs, bool flip_terminal_term, const RobotFastTerminal& f) {
  core::Rng rng = core::make_rng(seed, 10);
  MethodCheck out{"fast terminal SM on the two-link robot", "reaching + convergence time per joint", "(2.142)", 0, 0, 0, ""};
  // The operating box of Chapter 5's certified sup |Psi_j| (computed torque on the nominal model makes
  // q_j'' = nu_j + Psi_j, Gamma_j = 1): any configuration, |q_j'| <= 1.2 rad/s (monitored: a run that
  // leaves it verifies nothing), payload 0-50 kg, the friction ranges.
  proofs_check::OperatingBox box;
  box.qdot_max = 1.2;
  box.mass_kg = {0, 50};
  box.fv = {0, 0.4};
  box.fs = {0, 0.8};
  const plants::TwoLinkParams nominal;
  const auto bracket = proofs_check::psi_bracket(nominal, box);
  const double eta = f.eta, dt = f.dt;
  int left_box = 0;
  for (int run = 0; run < runs; ++run) {
    plants::TwoLinkParams truth = nominal;
    truth.fv = core::uniform(rng, box.fv[0], box.fv[1]);
    truth.fs = core::uniform(rng, box.fs[0], box.fs[1]);
    const double force_y = core::uniform(rng, box.mass_kg[0], box.mass_kg[1]) * plants::kGravity;
    core::Vec2 q(core::uniform(rng, -3, 3), core::uniform(rng, -3, 3)), qd = core::Vec2::Zero();
    const core::Vec2 w = q + core::Vec2(core::uniform(rng, -0.3, 0.3), core::uniform(rng, -0.3, 0.3));
    std::array<controllers::FtsmParams, 2> p, law;
    std::array<double, 2> bound{};
    std::array<FinalStay, 2> reached;
    for (int j = 0; j < 2; ++j) {
      p[j] = {f.alpha, f.beta, f.gamma, bracket.upper[j] + eta, 1e-9};   // k >= Psi_M,j + eta (2.141), Gamma = 1
      law[j] = p[j];
      if (flip_terminal_term) law[j].beta = -p[j].beta;
      const double e0 = q(j) - w(j), s0 = controllers::ftsm_sigma(p[j], e0, 0);
      bound[j] = controllers::relay_reaching_time(s0, eta) +
                 controllers::ftsm_convergence_time(p[j], std::max(std::abs(e0), std::abs(s0) / p[j].alpha));
    }
    const double t_end = 3 * std::max(bound[0], bound[1]) + 1;
    bool in_box = true;
    // The true robot (5.147) under the held torque of the computed torque (5.152) with nu_j the FTSM law.
    auto field = [&](const plants::RobotState& y, const core::Vec2& tau) -> plants::RobotState {
      return {y.qd, plants::acceleration(truth, y.q, y.qd, tau, force_y)};
    };
    auto control = [&](long, double, const plants::RobotState& y) -> Sample<core::Vec2, plants::RobotState> {
      core::Vec2 nu;
      for (int j = 0; j < 2; ++j) {
        const double e = y.q(j) - w(j);
        nu(j) = -controllers::ftsm_sigma_rate_known(law[j], e, y.qd(j)) - law[j].k * core::sgn(controllers::ftsm_sigma(law[j], e, y.qd(j)));
      }
      const core::Vec2 tau = controllers::computed_torque(nominal, y.q, y.qd, nu);
      return {tau, field(y, tau)};
    };
    auto event = [&](long, double time, const plants::RobotState& y) {
      in_box &= std::abs(y.qd(0)) <= box.qdot_max && std::abs(y.qd(1)) <= box.qdot_max;
      for (int j = 0; j < 2; ++j) reached[j].at(time, std::abs(y.q(j) - w(j)) <= 1e-3);   // the band 1e-3 rad, a priori
      return time >= t_end;
    };
    plants::RobotState x{q, qd};
    double t = 0;
    if (t < t_end) run_sampled(x, t, {dt}, control, field, no_monitor, event);
    if (!in_box) {
      ++left_box;   // sup |Psi_j| does not hold outside the box: this run verifies nothing
      continue;
    }
    for (int j = 0; j < 2; ++j) count(out, reached[j].since < 0 ? 1e9 : reached[j].since, bound[j], 10 * dt);
  }
  out.note = fmt::format("sup |Psi_j| certified <= {:.4g} / {:.4g} (Chapter 5's bracket); {} runs left |q'| <= {} rad/s "
                         "(not counted)", bracket.upper[0], bracket.upper[1], left_box, box.qdot_max);
  return out;
}

MethodCheck check_terminal_chain(unsigned long long seed, int runs, double gain_scale, const TerminalFamilies& f, int r) {
  core::Rng rng = core::make_rng(seed, r == 3 ? 7 : 70 + r);
  MethodCheck out{fmt::format("terminal chain (2.143)-(2.144), r = {}", r), "reaching + convergence time",
                  fmt::format("(2.142) x{}", r - 1), 0, 0, 0, ""};
  const double dt = f.dt;
  double sup_u = 0;
  int crossed = 0;
  using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, controllers::kMaxChainOrder, 1>;
  for (int run = 0; run < runs; ++run) {
    controllers::TerminalChainParams p;
    for (int j = 0; j <= r - 2; ++j) {
      p.alpha.push_back(core::uniform(rng, 0.5, 3));
      p.beta.push_back(core::uniform(rng, 0.5, 3));
    }
    for (int j = 0; j <= r - 2; ++j) {   // r = 3: the scenario's ranges; else a fraction of (2.144)'s interval
      const double lo = static_cast<double>(r - j - 1) / (r - j);
      const auto& g = j == 0 ? f.chain_gamma0 : f.chain_gamma1;
      p.gamma.push_back(r == 3 ? core::uniform(rng, g[0], g[1])
                               : lo + core::uniform(rng, f.chain_gamma_fraction[0], f.chain_gamma_fraction[1]) * (1 - lo));
    }
    const double psi_M = core::uniform(rng, 0.5, 2), eta = f.eta;
    p.k = psi_M + eta;
    p.floor = 1e-9;
    controllers::TerminalChainParams law = p;
    law.k = gain_scale * p.k;
    State x(r);
    for (int k = 0; k < r; ++k) x(k) = core::uniform(rng, -1, 1);
    const double bound = controllers::terminal_chain_time_bound(p, {x.data(), static_cast<std::size_t>(r)}, eta);
    double t = 0;
    FinalStay reached;
    // The chain's singularity (the thesis after (2.144)): sigma_{r-2}' is undefined where e or a sigma_j, j <= r - 3,
    // is zero with a nonzero rate. A sign change of one of them at |rate| > 1e-2 (the band's rate, a priori) means the
    // run left the theorem's assumptions: it verifies nothing.
    std::array<double, controllers::kMaxChainOrder> last_sign{};
    bool singular = false;
    double run_sup_u = 0;
    // (e, e', ..., e^(r-1)): e^(r) = u + d, u cancels the known part of sigma_{r-2}'; d held over the interval.
    auto field = [r](const State& y, double u_plus_d) -> State {
      State dy(r);
      dy.head(r - 1) = y.tail(r - 1);
      dy(r - 1) = u_plus_d;
      return dy;
    };
    auto control = [&](long, double time, const State& y) -> Sample<double, State> {
      const auto s = controllers::terminal_chain(law, {y.data(), static_cast<std::size_t>(r)});
      for (int l = 0; l <= r - 2; ++l) {   // l = 0: e; l >= 1: sigma_{l-1}
        const double v = l == 0 ? y(0) : s.sigma[l - 1], rate = l == 0 ? y(1) : s.rate[l - 1];
        if (last_sign[l] != 0 && core::sgn(v) != last_sign[l] && std::abs(rate) > 1e-2) singular = true;
        last_sign[l] = core::sgn(v);
      }
      const double u = -s.top_rate_known - law.k * core::sgn(s.top);
      const double d = run % 2 ? psi_M * std::sin(4 * time + run) : psi_M * core::sgn(s.top);
      run_sup_u = std::max(run_sup_u, std::abs(u));
      return {u + d, field(y, u + d)};
    };
    run_sampled(x, t, {dt}, control, field, no_monitor, [&](long, double time, const State& y) {
      reached.at(time, std::abs(y(0)) <= 1e-3 && std::abs(y(1)) <= 1e-2);   // the band, a priori
      return singular || time >= 3 * bound + 1;
    });
    if (singular) {
      ++crossed;
      continue;
    }
    sup_u = std::max(sup_u, run_sup_u);
    count(out, reached.since < 0 ? 1e9 : reached.since, bound, 10 * dt);
  }
  out.note = fmt::format("{} runs crossed e = 0 or sigma_j = 0 (j <= {}) at a nonzero rate, where sigma_{}' is undefined "
                         "(not counted); sup |u| = {:.3g} over the counted runs' samples (singular factors floored at 1e-9)",
                         crossed, r - 3, r - 2, sup_u);
  return out;
}

MethodCheck check_edwards_shtessel(unsigned long long seed, int runs, double rho_scale, const EdwardsShtesselFamily& f) {
  core::Rng rng = core::make_rng(seed, 8);
  MethodCheck out{"Edwards-Shtessel (2.149)-(2.158)", "|delta| <= eps/2 from t_end/2, k > ||Psi||", "(2.157)-(2.158)", 0, 0, 0, ""};
  const double dt = f.dt, t_end = f.t_end;
  int assumption_failed = 0, literal_held = 0;
  double settle = 0;
  for (int run = 0; run < runs; ++run) {
    const int m = 2;
    // Psi = c + a (sin(w1 t + p), cos(w2 t + p)): ||Psi|| >= ||c|| - ||a||, ||Psi'|| <= ||a|| max(w1, w2).
    const VectorXd c = random(rng, m, 1, 0.6, 1.2), a = random(rng, m, 1, 0.1, 0.3);
    const double w1 = core::uniform(rng, 0.5, 2), w2 = core::uniform(rng, 0.5, 2), phase = core::uniform(rng, 0, 6.3);
    const double psi_M = c.norm() + a.norm(), psi_dot_M = a.norm() * std::max(w1, w2);
    controllers::EdwardsShtesselParams p{f.eta, f.tau, f.alpha, f.eps, 0, 2 * psi_M, m};
    p.rho = rho_scale * f.rho_factor * psi_dot_M / p.alpha;   // above the rate of ||u_eq|| / alpha, the filter's lag included
    controllers::EdwardsShtesselSmc ctrl(p);
    VectorXd sigma = random(rng, m, 1, -1, 1), psi(m);
    // The sliding band one Euler step of (2.152) opens, a priori: 2 dt (k + eta + Psi_M), k <= k0 + rho t_end.
    const double band = 2 * dt * (p.k0 + p.rho * t_end + p.eta + psi_M);
    // Finite-time stability of the domain, with no time bound to check against (the paper's rho(t) and
    // its bound are not in the thesis): the last exit from |delta| <= eps / 2 must come before t_end / 2,
    // and over the second half the gain stays inside, above ||Psi|| (2.158), with the sliding mode kept.
    double last_out = 0, worst = 0;
    bool lost = false, assumption = true, literal = true;
    // sigma' = Psi + u, Psi(t) held over the interval.
    auto field = [](const VectorXd&, const VectorXd& psi_plus_u) -> VectorXd { return psi_plus_u; };
    double t = 0, sampled_at = 0;
    auto control = [&](long, double time, const VectorXd& y) -> Sample<VectorXd, VectorXd> {
      psi << c(0) + a(0) * std::sin(w1 * time + phase), c(1) + a(1) * std::cos(w2 * time + phase);
      const VectorXd& u = ctrl.step(y, dt);
      sampled_at = time;
      const VectorXd v = psi + u;
      return {v, v};
    };
    // Read at the end of each interval, with the time it was sampled at.
    auto event = [&](long, double time, const VectorXd& y) {
      const double delta = ctrl.delta(), khat = ctrl.u_eq_estimate().norm() / p.alpha;
      if (std::abs(delta) > p.eps / 2 || y.norm() > band) last_out = sampled_at;
      if (sampled_at >= t_end / 2) {
        worst = std::max(worst, std::abs(delta) / (p.eps / 2));
        lost |= ctrl.gain() <= psi.norm() || y.norm() > band;   // (2.158) and the sliding mode
        assumption &= khat - p.eps / 2 > psi.norm();           // (2.154)
        literal &= std::abs(ctrl.gain() - khat) <= p.eps / 2;   // (2.157) as printed
      }
      return time >= t_end;
    };
    run_sampled(sigma, t, {dt}, control, field, no_monitor, event);
    settle = std::max(settle, last_out);
    if (!assumption) {
      ++assumption_failed;   // verifies nothing: not counted as a pass
      continue;
    }
    literal_held += literal;
    ++out.runs;
    out.violations += last_out >= t_end / 2 || lost;
    out.worst_ratio = std::max(out.worst_ratio, worst);
  }
  out.note = fmt::format("last exit from the domain at {:.3g} s of {:g}; rho constant (the paper's adaptive rho(t) is not "
                         "in the thesis); (2.154) failed in {} runs (not counted); (2.157) as printed held in {} of {} runs",
                         settle, t_end, assumption_failed, literal_held, out.runs);
  return out;
}

MethodCheck check_super_twisting(unsigned long long seed, int runs, const SuperTwistingFamily& f, double scale) {
  core::Rng rng = core::make_rng(seed, 6);
  MethodCheck out{"super-twisting (2.132)-(2.134)", "convergence time", "Moreno-Osorio", 0, 0, 0, ""};
  const auto cert = controllers::certify_super_twisting(f.params, f.bounds);
  core::require_all({cert.hypothesis});
  const double dt = f.dt, L = f.bounds.psi_dot_M;
  for (int run = 0; run < runs; ++run) {
    const double gamma = core::uniform(rng, f.bounds.gamma_m, f.bounds.gamma_M), phase = core::uniform(rng, 0, 6.3);
    const double sigma = core::uniform(rng, -2, 2), psi = core::uniform(rng, -1, 1);
    controllers::SuperTwisting c(f.params);
    const double bound = controllers::super_twisting_convergence_time(cert, sigma, psi + gamma * c.u1());
    // Reached: sigma and z = Psi + Gamma u1 within what a few Euler steps of (2.133)-(2.134) open around
    // the origin (a priori, from dt and the gains): |sigma| <= 50 K dt^2, |z| <= 50 K dt.
    const double K = gamma * gamma * f.params.lambda * f.params.lambda + gamma * f.params.alpha + scale * L;
    double t = 0;
    FinalStay reached;
    // (sigma, Psi): sigma' = Psi + Gamma u (2.132), Psi' = psi_dot with |psi_dot| <= L; u and psi_dot held.
    struct Held {
      double u, psi_dot;
    };
    auto field = [gamma](const core::Vec2& y, const Held& h) -> core::Vec2 { return {y(1) + gamma * h.u, h.psi_dot}; };
    auto control = [&](long, double time, const core::Vec2& y) -> Sample<Held, core::Vec2> {
      const double u = c.step(y(0), dt);
      const double psi_dot = run % 2 == 0 ? scale * L * core::sgn(y(0)) : scale * L * std::cos(3 * time + phase);
      return {{u, psi_dot}, field(y, {u, psi_dot})};
    };
    core::Vec2 x{sigma, psi};
    run_sampled(x, t, {dt}, control, field, no_monitor, [&](long, double time, const core::Vec2& y) {
      reached.at(time, std::abs(y(0)) <= 50 * K * dt * dt && std::abs(y(1) + gamma * c.u1()) <= 50 * K * dt);
      return time >= 3 * bound + 1;
    });
    count(out, reached.since < 0 ? 1e9 : reached.since, bound, 2 * dt);
  }
  out.note = fmt::format("certificate eps = {:.3g}, tau = {:.3g}", cert.eps, cert.tau);
  return out;
}

}  // namespace smcv::analysis
