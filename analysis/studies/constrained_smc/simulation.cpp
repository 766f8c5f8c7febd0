#include "analysis/studies/constrained_smc/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"

#include "controllers/constrained_smc/csmc_laws.hpp"
#include "analysis/common/monitor.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "controllers/constrained_smc/robot_csmc.hpp"

namespace smcv::analysis {

using core::Outcome;
using core::Vec2;
using core::Verdict;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


}  // namespace

RunSetup nominal_setup(const Scenario& s) {
  return {s.robot, s.payload_kg, s.waypoints[0].q, Vec2::Zero(), {}, 0};
}

bool RunResult::passed() const {
  if (!assumptions_hold) return false;
  return std::all_of(verdicts.begin(), verdicts.end(),
                     [](const Verdict& v) { return v.outcome != Outcome::kViolated; });
}

std::string initial_box_violation(const Scenario& s, const SegmentBounds& sb, const Vec2& w, const plants::RobotState& x) {
  std::string detail;
  for (int j = 0; j < 2; ++j) {
    const auto& init = sb.joints[j];
    const double e = w(j) - x.q(j);
    const double l = s.bound.value(e);
    if (std::abs(x.qd(j)) > l || std::abs(init.sigma_r_M.hi) <
            std::abs(controllers::sigma_r(e, x.qd(j), controllers::alpha(s.joints[j]),
                                          s.joints[j].beta, s.joints[j].gamma)))
      detail += fmt::format("{}->{} joint {}: initial state outside the box of (5.115)-(5.116); ", sb.from,
                            sb.to, j + 1);
  }
  return detail;
}

std::string torque_limit_violation(const Scenario& s, const Vec2& max_abs_tau) {
  std::string detail;
  for (int j = 0; j < 2; ++j)
    if (max_abs_tau(j) > s.tau_max(j))
      detail += fmt::format("|tau_{}| reached {:.6g} N m > robot.tau_max_Nm[{}] = {} N m (5.152); ", j + 1, max_abs_tau(j), j + 1,
                            s.tau_max(j));
  return detail;
}

void finish_run(const Scenario& s, const RunMonitors& m, bool initial_ok, std::string assumption_detail,
                RunResult& out) {
  if (std::string over = torque_limit_violation(s, out.max_abs_tau); !over.empty()) {
    out.assumptions_hold = false;
    assumption_detail += over;
  }
  for (int j = 0; j < 2; ++j)
    if (out.max_abs_psi(j) > s.joints[j].Psi_M) {
      out.assumptions_hold = false;
      assumption_detail += fmt::format("|Psi_{}| reached {:.4g} > Psi_M = {} (5.156); ", j + 1,
                                       out.max_abs_psi(j), s.joints[j].Psi_M);
    }
  out.assumptions_hold &= initial_ok;
  out.worst_constraint_margin = m.constraint.margin;

  auto verdict = [&](const char* name, const char* unit, const Worst& w) {
    return analysis::verdict(name, unit, w, out.assumptions_hold, assumption_detail);
  };
  out.verdicts = {verdict("constraints -l_c2 <= q' <= l_c1 (5.62)", "rad/s", m.constraint),
                  verdict("|sigma_r| <= eps_r + eps_c,M after t0 + tau1 (5.95)", "rad/s", m.sigma_domain),
                  verdict("|sigma_r| decrease rate outside the domain (5.94)", "rad/s", m.sigma_rate),
                  verdict("|er| <= er_M after tf (5.118)", "rad", m.er_domain),
                  verdict("|q'| bound after tf (5.127)", "rad/s", m.ydot_bound),
                  verdict("er_M reached before tf (5.121)", "s", m.reached)};
}

RunResult simulate(const Scenario& s, const ScenarioBounds& bounds, const RunSetup& setup,
                   int trace_every) {
  RunResult out;
  plants::TwoLinkParams nominal = s.robot;   // computed torque uses B, C, g only (5.152)
  controllers::RobotCsmc ctrl(s.joints, s.bound, nominal);
  plants::RobotState x{setup.q0, setup.qd0};
  double t = 0;
  double force_y = 0;
  const double dt = s.dt;

  Worst constraint, sigma_domain, sigma_rate, er_domain, ydot_bound, reached;   // RunMonitors' order
  bool initial_ok = true;
  std::string assumption_detail;
  long step = 0;

  Vec2 d = Vec2::Zero();   // the disturbance of the current sampling interval
  auto disturbance_at = [&](double time) -> Vec2 {
    if (setup.disturbance.empty()) return Vec2::Zero();
    const auto k = static_cast<std::size_t>(std::max(0.0, time / setup.disturbance_hold_s));
    return setup.disturbance[std::min(k, setup.disturbance.size() - 1)];
  };
  // The true robot (5.147) under the held torque, with the interval's disturbance.
  auto field = [&](const plants::RobotState& y, const Vec2& tau) -> plants::RobotState {
    return {y.qd, plants::acceleration(setup.truth, y.q, y.qd, tau, force_y) + d};
  };
  const SampledLoop loop{dt, s.integration};

  const std::size_t n_seg = std::min(bounds.segments.size(), s.waypoints.size() - 1);
  for (std::size_t k = 0; k < n_seg; ++k) {
    const SegmentBounds& sb = bounds.segments[k];
    SegmentResult seg{sb.from, sb.to, t, -1, t};
    const Vec2 w = s.waypoints[k + 1].q;
    if (!s.pick_at.empty() && s.waypoints[k].name == s.pick_at)
      force_y = setup.payload_kg * plants::kGravity;
    const std::string outside = initial_box_violation(s, sb, w, x);
    initial_ok &= outside.empty();
    assumption_detail += outside;
    const double tf_max = sb.tf_max();
    // The controller samples (q, q'); its torque is held over the interval.
    auto control = [&](long, double time, const plants::RobotState& y) -> Sample<Vec2, plants::RobotState> {
      const plants::JointTrig trig = plants::joint_trig(y.q);   // shared by (5.152) and (5.147)
      const Vec2 tau = ctrl.step(y.q, y.qd, w, trig);
      d = disturbance_at(time);
      return {tau, {y.qd, plants::acceleration(setup.truth, trig, y.qd, tau, force_y) + d}};
    };
    auto observe = [&](long, double time, const plants::RobotState& y, const Sample<Vec2, plants::RobotState>& u) {
      const Vec2 psi = u.rate.qd - ctrl.nu();   // Gamma_j = 1 (5.154)-(5.155)
      const double ts = time - seg.start_s;
      for (int j = 0; j < 2; ++j) {
        const auto& jb = sb.joints[j];
        const auto& tol = sb.tolerances[j];
        const auto& cs = ctrl.joint(j).state();
        const double e = w(j) - y.q(j);
        const double l = s.bound.value(e);
        constraint.update(l, std::abs(y.qd(j)), time, tol.constraint);
        out.max_abs_psi(j) = std::max(out.max_abs_psi(j), std::abs(psi(j)));
        out.max_abs_tau(j) = std::max(out.max_abs_tau(j), std::abs(u.input(j)));
        const double abs_sigma = std::abs(cs.sigma_r);
        if (ts >= jb.tau1.hi) sigma_domain.update(jb.sigma_r_domain, abs_sigma, time, tol.sigma_domain);
        if (abs_sigma > jb.sigma_r_domain)   // (5.94) with t1 = t0 of this move
          sigma_rate.update(jb.sigma_r_M.hi - jb.rho.lo * ts, abs_sigma, time, tol.sigma_rate);
        if (ts >= jb.tf.hi) {
          er_domain.update(jb.er_M.hi, std::abs(e), time, tol.er);
          ydot_bound.update(jb.ydot_bound.hi, std::abs(y.qd(j)), time, tol.ydot);
        }
      }
      if (trace_every > 0 && step % trace_every == 0) {
        out.trace.push_back({time, y.q, y.qd, w, u.input,
                             Vec2(ctrl.joint(0).state().sigma_r, ctrl.joint(1).state().sigma_r),
                             Vec2(s.bound.value(w(0) - y.q(0)), s.bound.value(w(1) - y.q(1))), psi});
      }
      ++step;
    };
    // The move ends once both joints have stayed within er_M for hold_s (and, with run_to_tf, tf has
    // passed), or at max_segment_s.
    auto event = [&](long, double time, const plants::RobotState& y) {
      const double ts_after = time - seg.start_s;
      const bool inside = std::abs(w(0) - y.q(0)) <= sb.joints[0].er_M.value &&
                          std::abs(w(1) - y.q(1)) <= sb.joints[1].er_M.value;
      if (inside && seg.reached_at_s < 0) seg.reached_at_s = time;
      const bool held = seg.reached_at_s >= 0 && time >= seg.reached_at_s + s.hold_s;
      return (held && (!s.run_to_tf || ts_after >= tf_max + s.hold_s)) || ts_after >= s.max_segment_s;
    };
    run_sampled(x, t, loop, control, field, observe, event);
    seg.end_s = t;
    // The reach time is known to one sampling interval.
    reached.update(tf_max, seg.reached_at_s < 0 ? kInf : seg.reached_at_s - seg.start_s, t,
                   {dt, tf_max, "dt"});
    out.segments.push_back(seg);
  }

  finish_run(s, {constraint, sigma_domain, sigma_rate, er_domain, ydot_bound, reached}, initial_ok,
             std::move(assumption_detail), out);
  return out;
}

void write_trace_csv(const RunResult& r, const std::string& path) {
  std::ostringstream f;
  f << "t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,w1_rad,w2_rad,tau1_Nm,tau2_Nm,sigma_r1,sigma_r2,"
       "l1_rad_s,l2_rad_s,psi1,psi2\n";
  for (const auto& s : r.trace)
    f << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.q(0), s.q(1), s.qd(0),
                     s.qd(1), s.w(0), s.w(1), s.tau(0), s.tau(1), s.sigma_r(0), s.sigma_r(1),
                     s.l(0), s.l(1), s.psi(0), s.psi(1));
  write_text(path, f.str(), "--csv");
}

}  // namespace smcv::analysis
