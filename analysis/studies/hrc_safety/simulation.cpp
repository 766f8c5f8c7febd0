#include "analysis/studies/hrc_safety/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"

#include "analysis/common/monitor.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "controllers/safety/safe_robot_csmc.hpp"
#include "proofs_check/constrained_smc/sampling_tolerance.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::Vec2;

namespace {

SafetyTolerances safety_tolerances(const SafetyScenario& s, const proofs_check::SafetyBounds& th) {
  using namespace proofs_check;
  const SafetySpec& f = s.safety;
  const double dt = s.task.dt, eta_dot = th.eta_dot_bound, reach = th.point_speed.claimed;   // m v_oc,M; d1 + 2 d2
  SafetyTolerances t;
  double qdot_tol = 0;
  for (int j = 0; j < 2; ++j) {
    const controllers::CsmcParams& p = s.task.joints[j];
    // Moving: the sigma_r band (5.233) under l <= l_high, as for the robot study. Stopped: |y'| <= q'_M
    // from entry + tau with any error. The contour graph's range [l_low, l_high] as a constant bound.
    const controllers::QuadraticBound below_l_high{0, f.contour.l_high, f.contour.l_high};
    const controllers::QuadraticBound graph_range{0, f.contour.l_low, f.contour.l_high};
    const LawRates moving = law_rates(p, domain_regime(p, below_l_high, eta_dot, th.joints[j].sigma_r_domain));
    const double q_M = th.qdot_M.hi;
    const LawRates stopped = law_rates(p, bounded_speed_regime(p, graph_range, eta_dot, q_M));
    t.constraint[j] = {dt * (eta_dot + moving.ydd_M), f.contour.l_low, "dt (m v_oc,M + y''_M)"};
    t.qdot[j] = {dt * stopped.ydd_M, q_M, "dt y''_M on |y'| <= q'_M"};
    qdot_tol = std::max(qdot_tol, t.qdot[j].value);
  }
  t.speed = {reach * qdot_tol, th.v_collision.hi, "(d1 + 2 d2) dt y''_M on |y'| <= q'_M"};
  t.exact_speed = {8 * std::numeric_limits<double>::epsilon() * reach * f.contour.l_high, th.v_collision.hi,
                   "8 eps (d1 + 2 d2) l_high: rounding only"};
  return t;
}

// What would satisfy a Theorem 19-20 hypothesis, in the scenario's keys.
std::string safety_remedy(const core::Hypothesis& h, const SafetyScenario& s, const proofs_check::SafetyBounds& t) {
  const SafetySpec& f = s.safety;
  const double deg = 180 / std::numbers::pi;
  auto has = [&](const char* text) { return h.id.find(text) != std::string::npos; };
  const auto& p = s.task.joints[h.id.rfind("joint 2", 0) == 0 ? 1 : 0];   // per-joint ids start "joint N:"
  if (h.equation == std::string("(5.228)"))
    return fmt::format("safety.b_m >= {:.6g} m, or a slower obstacle (safety.obstacle.v_max_m_s <= {:.6g} for this b) "
                       "or a smaller safety.contour_graph.l_low_deg_s", t.b_required.hi, t.v_max_admissible);
  if (has("m v_oc,M < eta_dot_M"))
    return fmt::format("controller.eta_dot_M > m v_oc,M = {:.6g} rad/s^2, or a smaller safety.contour_graph.m or "
                       "safety.obstacle.v_max_m_s", t.eta_dot_bound);
  if (has("eta_m < l_low - eps_c"))
    return fmt::format("controller.eta_m < l_low - eps_c = {:.6g} rad/s, or safety.contour_graph.l_low_deg_s > {:.6g}",
                       f.contour.l_low - controllers::eps_c_max(p), (p.eta_m + controllers::eps_c_max(p)) * deg);
  if (has("|q'(t0)| <= l_low"))
    return fmt::format("initial.qdot_halfwidth_deg_s <= safety.contour_graph.l_low_deg_s = {:.6g}", f.contour.l_low * deg);
  if (has("mu_e")) return "controller.mu_e_fraction in (0, 1]";
  return "";
}

}  // namespace

SafetyScenarioBounds compute_safety_bounds(const SafetyScenario& s) {
  const SafetySpec& f = s.safety;
  proofs_check::SafetyProblem pr;
  pr.joints = s.task.joints;
  for (int j = 0; j < 2; ++j) pr.mu_e[j] = s.task.mu_e_fraction[j] * s.task.joints[j].eta_m * std::numbers::sqrt2;
  pr.contour = f.contour;
  pr.d1 = s.task.robot.d1;
  pr.d2 = s.task.robot.d2;
  pr.b = f.b;
  pr.ro = f.ro;
  pr.v_max = f.v_max;
  pr.qdot0_max = s.task.qdot_halfwidth.maxCoeff();
  SafetyScenarioBounds out;
  out.theorem = proofs_check::theorem20(pr);
  out.hypotheses = out.theorem.hypotheses;
  for (auto& h : out.hypotheses) h.remedy = safety_remedy(h, s, out.theorem);
  // Theorem 8 keeps |q_j'| <= l_high, the largest value of the contour graph.
  PsiCheck psi = psi_check(s.task, f.contour.l_high);
  out.hypotheses.insert(out.hypotheses.end(), psi.hypotheses.begin(), psi.hypotheses.end());
  out.psi = psi.bracket;
  out.psi_box = psi.box;
  out.psi_certified = psi.certified;
  out.tolerances = safety_tolerances(s, out.theorem);
  return out;
}

std::vector<std::string> coarse_safety_tolerances(const SafetyScenarioBounds& b) {
  std::vector<std::string> out;
  const SafetyTolerances& t = b.tolerances;
  auto add = [&](const std::string& name, const char* unit, const Tolerance& tol) {
    if (!tol.meaningful()) out.push_back(coarse_line(name, unit, tol));
  };
  for (int j = 0; j < 2; ++j) {
    add(fmt::format("joint {}: constraints (5.223)", j + 1), "rad/s", t.constraint[j]);
    add(fmt::format("joint {}: |q_j'| <= q'_M (5.238)", j + 1), "rad/s", t.qdot[j]);
  }
  add("robot point speed (5.229), (5.237)", "m/s", t.speed);
  return out;
}

SafetyRunSetup nominal_safety_setup(const SafetyScenario& s) {
  return {s.task.robot, s.task.payload_kg, s.task.waypoints[0].q, Vec2::Zero(), scripted_plan(s.safety)};
}

bool SafetyRunResult::passed() const {
  if (!assumptions_hold) return false;
  return std::all_of(verdicts.begin(), verdicts.end(),
                     [](const core::Verdict& v) { return v.outcome != core::Outcome::kViolated; });
}

std::string safety_initial_violation(const SafetyScenario& s, const SafetyScenarioBounds& bounds, const Vec2& q0,
                                     const Vec2& qd0, const Vec2& p_oc0) {
  const SafetySpec& f = s.safety;
  std::string detail;
  if (controllers::in_stop_zone(controllers::robot_links(s.task.robot.d1, s.task.robot.d2, q0), p_oc0, f.b))
    detail += "p_oc(t0) lies in S (Algorithm 4); ";
  if (qd0.cwiseAbs().maxCoeff() > f.contour.l_low) detail += "|q'(t0)| > l_low, (5.222) not shown; ";
  if (!bounds.theorem.b_sufficient)
    detail += fmt::format("b = {} m < {:.6g} m required by (5.228); ", f.b, bounds.theorem.b_required.hi);
  return detail;
}

void finish_safety_run(const SafetyScenario& s, const SafetyScenarioBounds& bounds, SafetyMonitors m, double max_v_oc,
                       bool obstacle_finished, const Vec2& q, double t, std::string detail, SafetyRunResult& out) {
  const auto& th = bounds.theorem;
  const Vec2 er_M(th.joints[0].er_M.value, th.joints[1].er_M.value);
  out.end_s = t;
  if (obstacle_finished) {
    const Vec2 e = (s.task.waypoints.back().q - q).cwiseAbs();
    // Exact: the run ends once the error has stayed inside for hold_s.
    const int j = er_M(0) - e(0) <= er_M(1) - e(1) ? 0 : 1;   // the joint nearer its bound
    m.final_reach.update(er_M(j), e(j), t, {0, er_M.minCoeff(), "0: exact"});
  }
  for (int j = 0; j < 2; ++j)
    if (out.max_abs_psi(j) > s.task.joints[j].Psi_M) {
      out.assumptions_hold = false;
      detail += fmt::format("|Psi_{}| reached {:.4g} > Psi_M = {} (5.156); ", j + 1, out.max_abs_psi(j),
                            s.task.joints[j].Psi_M);
    }
  if (std::string over = torque_limit_violation(s.task, out.max_abs_tau); !over.empty()) {
    out.assumptions_hold = false;
    detail += over;
  }
  if (max_v_oc > s.safety.v_max * (1 + 1e-12)) {
    out.assumptions_hold = false;
    detail += fmt::format("obstacle speed {:.6g} m/s > v_oc,M = {} (5.196); ", max_v_oc, s.safety.v_max);
  }
  out.worst_constraint_margin = m.constraint.margin;

  auto v = [&](const char* name, const char* unit, const Worst& w) {
    return verdict(name, unit, w, out.assumptions_hold, detail);
  };
  out.verdicts = {
      v("constraints -l_c2 <= q' <= l_c1 under the contour graph (5.223), Theorem 19", "rad/s", m.constraint),
      v("fastest robot point during contact <= q'_M (d1 + 2 d2) (5.229)", "m/s", m.contact),
      v("|q_j'| <= q'_M during contact (Proposition 21)", "rad/s", m.contact_qdot),
      v("|q_j'| <= q'_M from entry + tau while p_oc in S (5.238)", "rad/s", m.dwell_qdot),
      v("v_r <= q'_M (d1 + 2 d2) from entry + tau while p_oc in S (5.237)", "m/s", m.dwell_speed),
      v("exact fastest point speed <= max_j |q_j'| (d1 + 2 d2) (5.264)", "m/s", m.exact_speed),
      v("|w_j - q_j| <= er_M reached once the obstacle has left (5.239)", "rad", m.final_reach)};
}

// Flattened: the loop's phases inlined into one body (out of line they cost 9 % of the step).
[[gnu::flatten]] SafetyRunResult simulate_safety(const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                                const SafetyRunSetup& setup, int trace_every) {
  const SafetySpec& f = s.safety;
  const auto& th = bounds.theorem;
  const SafetyTolerances& tol = bounds.tolerances;
  const double d1 = s.task.robot.d1, d2 = s.task.robot.d2, dt = s.task.dt;
  SafetyRunResult out;
  controllers::SafeRobotCsmc ctrl(s.task.joints, f.contour, f.b, s.task.robot);   // nominal model: B, C, g
  ObstacleMotion obstacle(setup.obstacle);
  plants::RobotState x{setup.q0, setup.qd0};
  double force_y = 0;
  // The true robot (5.147) under the held torque.
  auto field = [&](const plants::RobotState& y, const Vec2& tau) -> plants::RobotState {
    return {y.qd, plants::acceleration(setup.truth, y.q, y.qd, tau, force_y)};
  };

  Worst constraint, contact, contact_qdot, dwell_qdot, dwell_speed, exact_speed;   // SafetyMonitors' order
  double max_v_oc = 0;
  std::string detail;
  bool was_in = false;
  double entry_t = 0;
  std::size_t target = 1;
  double inside_since = -1;
  const Vec2 er_M(th.joints[0].er_M.value, th.joints[1].er_M.value);

  detail = safety_initial_violation(s, bounds, x.q, x.qd, obstacle.position());
  out.assumptions_hold = detail.empty();

  Vec2 w = s.task.waypoints[target].q, p, pv;   // the task's waypoint; the obstacle's position and velocity
  controllers::RobotLinks links;
  // The obstacle chooses its velocity for the interval, then the controller samples (q, q', p_oc, v_oc).
  auto control = [&](long, double, const plants::RobotState& y) -> Sample<Vec2, plants::RobotState> {
    w = s.task.waypoints[target].q;
    if (!s.task.pick_at.empty() && s.task.waypoints[target - 1].name == s.task.pick_at)
      force_y = setup.payload_kg * plants::kGravity;
    links = controllers::robot_links(d1, d2, y.q);
    obstacle.choose_velocity(dt, links);
    p = obstacle.position(), pv = obstacle.velocity();
    const plants::JointTrig trig = plants::joint_trig(y.q);   // shared by (5.152) and (5.147)
    const Vec2 tau = ctrl.step(y.q, y.qd, w, p, pv, trig);
    return {tau, {y.qd, plants::acceleration(setup.truth, trig, y.qd, tau, force_y)}};
  };
  auto observe = [&](long step, double t, const plants::RobotState& y, const Sample<Vec2, plants::RobotState>& u) {
    const Vec2 psi = u.rate.qd - ctrl.nu();   // Gamma_j = 1 (5.154)-(5.155)
    const bool in_s = ctrl.in_stop_zone();
    if (in_s != was_in) {
      out.events.push_back({t, in_s, y.q, p});
      if (in_s) entry_t = t;
      else out.longest_stay_s = std::max(out.longest_stay_s, t - entry_t);
      was_in = in_s;
    }
    const double qd_max = y.qd.cwiseAbs().maxCoeff();
    const int j_max = std::abs(y.qd(0)) >= std::abs(y.qd(1)) ? 0 : 1;
    const double l = ctrl.bound();
    for (int j = 0; j < 2; ++j) {
      constraint.update(l, std::abs(y.qd(j)), t, tol.constraint[j]);   // (5.223)
      out.max_abs_psi(j) = std::max(out.max_abs_psi(j), std::abs(psi(j)));
      out.max_abs_tau(j) = std::max(out.max_abs_tau(j), std::abs(u.input(j)));
    }
    max_v_oc = std::max(max_v_oc, pv.norm());
    const double v_fast = controllers::fastest_point_speed(d1, d2, y.q, y.qd);
    const double v_bound = controllers::point_speed_bound(d1, d2, y.qd);
    exact_speed.update(v_bound, v_fast, t, tol.exact_speed);   // (5.264)
    const bool touching = controllers::touches(links, p, f.ro);
    if (touching) {
      const double v = controllers::fastest_contact_speed(d1, d2, y.q, y.qd, p, f.ro);
      out.collided = true;
      out.worst_collision_speed = std::max(out.worst_collision_speed, v);
      // (5.229) for the colliding points, and Proposition 21's stronger reading: while any point
      // touches O, every robot point is below the bound and |q_j'| <= q'_M.
      contact.update(th.v_collision.hi, v_fast, t, tol.speed);
      contact_qdot.update(th.qdot_M.hi, qd_max, t, tol.qdot[j_max]);
      if (out.contact_points.size() < 4000 && step % 20 == 0)
        out.contact_points.push_back(controllers::nearest_robot_point(links, p));
    }
    if (in_s && t - entry_t >= th.tau.hi) {                           // (5.237)-(5.238)
      dwell_qdot.update(th.qdot_M.hi, qd_max, t, tol.qdot[j_max]);
      dwell_speed.update(th.v_collision.hi, v_fast, t, tol.speed);
    }
    if (trace_every > 0 && step % trace_every == 0)
      out.trace.push_back({t, y.q, y.qd, ctrl.setpoint(), u.input, psi, p, l, v_fast, v_bound, in_s, touching});
    if (step % std::max(1L, std::lround(0.05 / dt)) == 0) out.obstacle_path.push_back(p);
  };
  // The obstacle moves over the interval. The task: each waypoint within er_M (5.239) for hold_s, the
  // last one once the obstacle is gone; paused while the robot is stopped (Algorithm 4 holds q; the
  // waypoint is not being approached). The run ends there, or at max_time_s.
  auto event = [&](long, double t, const plants::RobotState& y) {
    obstacle.move(dt);
    const bool inside = !ctrl.in_stop_zone() && ((w - y.q).cwiseAbs().array() <= er_M.array()).all();
    if (!inside) inside_since = -1;
    else if (inside_since < 0) inside_since = t;
    const bool last = target + 1 == s.task.waypoints.size();
    if (inside_since >= 0 && t - inside_since >= s.task.hold_s) {
      if (!last) {
        ++target;
        inside_since = -1;
      } else if (obstacle.finished() && !ctrl.in_stop_zone()) {
        return true;
      }
    }
    return t >= f.max_time_s;
  };
  double t = 0;
  if (t < f.max_time_s)
    run_sampled(x, t, {dt, s.task.integration}, control, field, observe, event);
  if (was_in) out.longest_stay_s = std::max(out.longest_stay_s, t - entry_t);
  out.reached_at_s = inside_since;
  finish_safety_run(s, bounds, {constraint, contact, contact_qdot, dwell_qdot, dwell_speed, exact_speed, {}},
                    max_v_oc, obstacle.finished(), x.q, t, std::move(detail), out);
  return out;
}

void write_safety_trace_csv(const SafetyRunResult& r, const std::string& path) {
  std::ostringstream f;
  f << "t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,w1_rad,w2_rad,tau1_Nm,tau2_Nm,psi1,psi2,x_oc_m,y_oc_m,"
       "l_rad_s,v_fastest_m_s,v_bound_m_s,in_stop_zone,contact\n";
  for (const auto& s : r.trace)
    f << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.q(0), s.q(1), s.qd(0),
                     s.qd(1), s.w(0), s.w(1), s.tau(0), s.tau(1), s.psi(0), s.psi(1), s.p_oc(0),
                     s.p_oc(1), s.l, s.v_fastest, s.v_bound, int(s.in_stop_zone), int(s.contact));
  write_text(path, f.str(), "--csv");
}

}  // namespace smcv::analysis
