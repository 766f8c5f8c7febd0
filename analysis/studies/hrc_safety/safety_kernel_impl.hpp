#pragma once
// The safety kernel's definition, included by the per-ISA translation units only. Each step does for
// all lanes what simulate_safety() does for one run, in its order of operations, with the library's
// templates on lanes: the robot's closed loop (robot_lanes.hpp), Algorithm 4's switch, the geometry
// and point speeds (safety_geometry.hpp), the contour graph, the obstacle's approach rule
// (obstacle_motion.hpp). The rare events (entering or leaving S, a contact, a leg or waypoint done,
// a run's end) are handled lane by lane with the scalar code.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "analysis/studies/constrained_smc/robot_lanes.hpp"
#include "analysis/studies/hrc_safety/safety_kernel.hpp"
#include "controllers/safety/safe_robot_csmc.hpp"
#include "controllers/safety/safety_geometry.hpp"

namespace smcv::analysis::batched {

using controllers::Planar;

enum : int { kGoTo = 0, kPursue = 1, kAlongLink = 2, kDwell = 3 };   // LegKind as lane codes

// Per-lane bookkeeping of the events (scalar).
struct SafetyLaneRun {
  std::size_t target = 1;        // the task's waypoint
  std::size_t leg = 0;           // the obstacle's leg
  long steps = 0;                // steps taken
  SafetyRunResult result;
  std::string detail;
};

template <class Arch>
void run_safety(const SafetyScenario& s, const SafetyScenarioBounds& bounds, std::span<const SafetyRunSetup> setups,
                std::span<SafetyRunResult> results) {
  using B = typename Types<Arch>::B;
  using M = typename Types<Arch>::M;
  constexpr std::size_t N = Types<Arch>::N;
  const SafetySpec& f = s.safety;
  const auto& th = bounds.theorem;
  const SafetyTolerances& tol = bounds.tolerances;
  const plants::TwoLinkParams& p = s.task.robot;   // nominal model = the truth's links, inertias, gravity
  const controllers::ContourGraph graph = safety_graph(s);
  const double d1 = p.d1, d2 = p.d2, dt = s.task.dt;
  const long path_every = std::max(1L, std::lround(0.05 / dt));
  const double er_M0 = th.joints[0].er_M.value, er_M1 = th.joints[1].er_M.value;

  RobotLanes<B> x{B(0.0), B(0.0), B(0.0), B(0.0)};
  B t(0.0), fv(0.0), fs(0.0), force_y(0.0), live(0.0);
  B w0(0.0), w1(0.0), last(0.0);                     // the task's waypoint, whether it is the last one
  plants::Joints<B> act{B(0.0), B(0.0)}, star{B(0.0), B(0.0)};   // Algorithm 4: w_j, w*_j
  B outside(1.0);                                                  // IsOutside
  B was_in(0.0), entry_t(0.0), inside_since(-1.0), max_v_oc(0.0), psi0(0.0), psi1(0.0), tau0(0.0), tau1(0.0);
  B px(0.0), py(0.0), finished(1.0), last_leg(0.0), kind(0.0), to_x(0.0), to_y(0.0), link(2.0), speed(0.0);
  B duration(0.0), leg_time(0.0);
  WorstLanes<B, M> constraint, contact, contact_qdot, dwell_qdot, dwell_speed, exact_speed;
  lanes::LaneScheduler<N, SafetyLaneRun> scheduler(setups.size());

  auto set_leg = [&](std::size_t i) {   // the obstacle's current leg into lane i, or finished
    const SafetyLaneRun& r = scheduler.book(i);
    const auto& legs = setups[scheduler.run(i)].obstacle.legs;
    set_lane(leg_time, i, 0.0);
    if (r.leg >= legs.size()) return set_lane(finished, i, 1.0);
    const MotionLeg& g = legs[r.leg];
    set_lane(finished, i, 0.0), set_lane(kind, i, static_cast<double>(static_cast<int>(g.kind)));
    set_lane(to_x, i, g.to(0)), set_lane(to_y, i, g.to(1)), set_lane(link, i, g.link);
    set_lane(speed, i, g.speed), set_lane(duration, i, g.duration_s), set_lane(last_leg, i, r.leg + 1 == legs.size());
  };
  auto set_target = [&](std::size_t i) {   // the task writes w_j (Algorithm 4: kept while stopped)
    SafetyLaneRun& r = scheduler.book(i);
    const core::Vec2 w = s.task.waypoints[r.target].q;
    set_lane(w0, i, w(0)), set_lane(w1, i, w(1)), set_lane(last, i, r.target + 1 == s.task.waypoints.size());
    if (lane(outside, i) != 0.0) set_lane(act[0], i, w(0)), set_lane(act[1], i, w(1));
    if (!s.task.pick_at.empty() && s.task.waypoints[r.target - 1].name == s.task.pick_at)
      set_lane(force_y, i, setups[scheduler.run(i)].payload_kg * plants::kGravity);
  };
  auto finish = [&](std::size_t i) {
    SafetyLaneRun& r = scheduler.book(i);
    SafetyRunResult& out = r.result;
    const double now = lane(t, i);
    out.max_abs_psi = {lane(psi0, i), lane(psi1, i)};
    out.max_abs_tau = {lane(tau0, i), lane(tau1, i)};
    if (lane(was_in, i) != 0.0) out.longest_stay_s = std::max(out.longest_stay_s, now - lane(entry_t, i));
    out.reached_at_s = lane(inside_since, i);
    auto qdot = [&](int k) { return tol.qdot[static_cast<std::size_t>(k)]; };
    auto speed_tol = [&](int) { return tol.speed; };
    const SafetyMonitors m{constraint.worst(i, [&](int k) { return tol.constraint[static_cast<std::size_t>(k)]; }),
                           contact.worst(i, speed_tol), contact_qdot.worst(i, qdot), dwell_qdot.worst(i, qdot),
                           dwell_speed.worst(i, speed_tol), exact_speed.worst(i, [&](int) { return tol.exact_speed; }),
                           {}};
    finish_safety_run(s, bounds, m, lane(max_v_oc, i), lane(finished, i) != 0.0, {lane(x.q0, i), lane(x.q1, i)}, now,
                      std::move(r.detail), out);
    results[scheduler.run(i)] = std::move(out);
  };
  auto start_run = [&](std::size_t i, std::size_t run) {
    const SafetyRunSetup& u = setups[run];
    SafetyLaneRun& r = scheduler.book(i);
    r.detail = safety_initial_violation(s, bounds, u.q0, u.qd0, u.obstacle.start);
    r.result.assumptions_hold = r.detail.empty();
    set_lane(x.q0, i, u.q0(0)), set_lane(x.q1, i, u.q0(1)), set_lane(x.v0, i, u.qd0(0)), set_lane(x.v1, i, u.qd0(1));
    set_lane(t, i, 0.0), set_lane(fv, i, u.truth.fv), set_lane(fs, i, u.truth.fs), set_lane(force_y, i, 0.0);
    set_lane(outside, i, 1.0), set_lane(was_in, i, 0.0), set_lane(entry_t, i, 0.0), set_lane(inside_since, i, -1.0);
    set_lane(max_v_oc, i, 0.0), set_lane(psi0, i, 0.0), set_lane(psi1, i, 0.0), set_lane(tau0, i, 0.0), set_lane(tau1, i, 0.0),
        set_lane(live, i, 1.0);
    set_lane(px, i, u.obstacle.start(0)), set_lane(py, i, u.obstacle.start(1));
    for (auto* w : {&constraint, &contact, &contact_qdot, &dwell_qdot, &dwell_speed, &exact_speed}) w->reset(i);
    set_leg(i);
    set_target(i);
    return true;
  };
  auto idle = [&](std::size_t i) { set_lane(live, i, 0.0); };
  scheduler.fill(start_run, idle);

  const B tol_c0(tol.constraint[0].value), tol_c1(tol.constraint[1].value), tol_q0(tol.qdot[0].value);
  const B tol_q1(tol.qdot[1].value), tol_speed(tol.speed.value), tol_exact(tol.exact_speed.value);
  const B ok_c0(tol.constraint[0].meaningful()), ok_c1(tol.constraint[1].meaningful());
  const B ok_q0(tol.qdot[0].meaningful()), ok_q1(tol.qdot[1].meaningful());
  const B ok_speed(tol.speed.meaningful()), ok_exact(tol.exact_speed.meaningful());
  const B v_col(th.v_collision.hi), qdot_M(th.qdot_M.hi), tau(th.tau.hi);
  const std::array<double, 2> alpha{controllers::alpha(s.task.joints[0]), controllers::alpha(s.task.joints[1])};
  while (xsimd::any(live != B(0.0))) {
    const M on = live != B(0.0);
    const plants::LinkTrig<B> trig = plants::link_trig(x.q0, x.q1);   // links (5.212)-(5.214), (5.152) and (5.147)
    const Planar<B> elbow{B(d1) * trig.c1, B(d1) * trig.s1};
    const Planar<B> tip{elbow.x + B(d2) * trig.c12, elbow.y + B(d2) * trig.s12};
    // The robot point nearest p_oc (the pursuit's target, the contact point) and the distance (5.211).
    const controllers::Nearest<B> near = controllers::nearest_on_links(elbow, tip, Planar<B>{px, py});
    const Planar<B>& nearest = near.point;
    const B& distance = near.distance;
    // ObstacleMotion::choose_velocity: towards the leg's target at its speed, stopping on it.
    const M go_to = kind == B(kGoTo), pursue = kind == B(kPursue), along = kind == B(kAlongLink);
    const M link1 = link == B(1.0);
    const B tx = xsimd::select(go_to, to_x, xsimd::select(pursue, nearest.x, xsimd::select(link1, elbow.x, tip.x)));
    const B ty = xsimd::select(go_to, to_y, xsimd::select(pursue, nearest.y, xsimd::select(link1, elbow.y, tip.y)));
    const Approach<B> head = approach(Planar<B>{px, py}, Planar<B>{tx, ty}, speed, dt);
    const M arrive = head.arrives;
    const M moving = (go_to | pursue | along) & (finished == B(0.0));
    const B vx = xsimd::select(moving, head.v.x, B(0.0)), vy = xsimd::select(moving, head.v.y, B(0.0));
    const M timed_out = leg_time + B(dt) >= duration;
    const M leg_done = (finished == B(0.0)) & ((go_to & arrive) | ((!go_to) & timed_out));
    // SafeRobotCsmc::step: S (5.199), Algorithm 4, the contour graph (5.198), (5.217)-(5.218), Algorithm 3.
    const M in_s = distance <= B(f.b);
    controllers::stop_zone_switch(in_s, outside, star, act, plants::Joints<B>{x.q0, x.q1});   // Algorithm 4
    const B l = graph.value(px, py), l_dot = graph.rate(px, py, vx, vy);   // (5.198), (5.217)-(5.218)
    const std::array<B, 2> e{act[0] - x.q0, act[1] - x.q1};
    const LoopStep<B> step = closed_loop_step<B>(s.task.joints, alpha, p, trig, joint_powers(s.task.joints, e), e, {x.v0, x.v1},
                                                 {l, l}, {l_dot, l_dot}, fv, fs, force_y);
    const B nu0 = step.nu[0], nu1 = step.nu[1], a0 = step.qdd[0], a1 = step.qdd[1];
    psi0 = xsimd::select(on, xsimd::max(psi0, xsimd::abs(a0 - nu0)), psi0);   // Gamma_j = 1 (5.154)-(5.155)
    psi1 = xsimd::select(on, xsimd::max(psi1, xsimd::abs(a1 - nu1)), psi1);
    tau0 = xsimd::select(on, xsimd::max(tau0, xsimd::abs(step.tau[0])), tau0);
    tau1 = xsimd::select(on, xsimd::max(tau1, xsimd::abs(step.tau[1])), tau1);
    // The monitors of simulate_safety().
    const B in_now = xsimd::select(in_s, B(1.0), B(0.0));
    const M toggled = on & (in_now != was_in);
    const B abs0 = xsimd::abs(x.v0), abs1 = xsimd::abs(x.v1);
    const B qd_max = xsimd::max(abs0, abs1);
    const M j0 = abs0 >= abs1;   // j_max = 0
    const B j_max = xsimd::select(j0, B(0.0), B(1.0));
    const B tol_jmax = xsimd::select(j0, tol_q0, tol_q1), ok_jmax = xsimd::select(j0, ok_q0, ok_q1);
    constraint.update(on, l, abs0, t, B(0.0), tol_c0, ok_c0);   // (5.223)
    constraint.update(on, l, abs1, t, B(1.0), tol_c1, ok_c1);
    max_v_oc = xsimd::select(on, xsimd::max(max_v_oc, xsimd::sqrt(vx * vx + vy * vy)), max_v_oc);
    const B v_fast = controllers::fastest_point_speed(d1, d2, trig.c2, x.v0, x.v1);   // (5.273)
    const B v_bound = controllers::point_speed_bound(d1, d2, x.v0, x.v1);
    exact_speed.update(on, v_bound, v_fast, t, B(0.0), tol_exact, ok_exact);   // (5.264)
    const M touching = on & (distance <= B(f.ro));
    contact.update(touching, v_col, v_fast, t, B(0.0), tol_speed, ok_speed);   // (5.229)
    contact_qdot.update(touching, qdot_M, qd_max, t, j_max, tol_jmax, ok_jmax);
    // (5.237)-(5.238): from entry + tau while p_oc in S (entry_t as updated by this step's toggle).
    const B entry_now = xsimd::select(toggled & in_s, t, entry_t);
    const M dwelling = on & in_s & (t - entry_now >= tau);
    dwell_qdot.update(dwelling, qdot_M, qd_max, t, j_max, tol_jmax, ok_jmax);
    dwell_speed.update(dwelling, v_col, v_fast, t, B(0.0), tol_speed, ok_speed);
    // Rare per-lane work: S entered or left, a contact (its exact speed and point), the obstacle path.
    const bool any_toggle = xsimd::any(toggled), any_touch = xsimd::any(touching);
    const std::uint64_t toggles = any_toggle ? lanes::lane_bits(toggled) : 0;
    const std::uint64_t touches = any_touch ? lanes::lane_bits(touching) : 0;
    for (std::size_t i = 0; i < N; ++i) {
      if (!scheduler.busy(i)) continue;
      SafetyLaneRun& run = scheduler.book(i);
      SafetyRunResult& out = run.result;
      if ((toggles >> i) & 1) {
        const bool entry = lane(in_now, i) != 0.0;
        const double now = lane(t, i);
        out.events.push_back({now, entry, {lane(x.q0, i), lane(x.q1, i)}, {lane(px, i), lane(py, i)}});
        if (!entry) out.longest_stay_s = std::max(out.longest_stay_s, now - lane(entry_t, i));
      }
      if ((touches >> i) & 1) {
        const core::Vec2 q{lane(x.q0, i), lane(x.q1, i)}, qd{lane(x.v0, i), lane(x.v1, i)}, o{lane(px, i), lane(py, i)};
        out.collided = true;
        out.worst_collision_speed =
            std::max(out.worst_collision_speed, controllers::fastest_contact_speed(d1, d2, q, qd, o, f.ro));
        if (out.contact_points.size() < 4000 && run.steps % 20 == 0)
          out.contact_points.push_back({lane(nearest.x, i), lane(nearest.y, i)});
      }
      if (run.steps % path_every == 0)
        out.obstacle_path.push_back({lane(px, i), lane(py, i)});
    }
    entry_t = entry_now;
    was_in = xsimd::select(on, in_now, was_in);
    // One interval with the torque held (sampled_loop.hpp's Euler); ObstacleMotion::move.
    x = select(on, euler_step(x, RobotLanes<B>{x.v0, x.v1, a0, a1}, dt), x);
    px = xsimd::select(on, px + vx * B(dt), px);
    py = xsimd::select(on, py + vy * B(dt), py);
    leg_time = xsimd::select(on & (finished == B(0.0)), leg_time + B(dt), leg_time);
    t = xsimd::select(on, t + B(dt), t);
    // The task: each waypoint within er_M (5.239) for hold_s (paused while stopped), the last one once
    // the obstacle has left.
    const M inside = (!in_s) & (xsimd::abs(w0 - x.q0) <= B(er_M0)) & (xsimd::abs(w1 - x.q1) <= B(er_M1));
    inside_since = xsimd::select(on, xsimd::select(inside, xsimd::select(inside_since < B(0.0), t, inside_since), B(-1.0)),
                                 inside_since);
    const M held = on & (inside_since >= B(0.0)) & (t - inside_since >= B(s.task.hold_s));
    const M next_waypoint = held & (last == B(0.0));
    const M leg_ends = on & leg_done;
    const M gone = (finished != B(0.0)) | (leg_ends & (last_leg != B(0.0)));   // obstacle.finished() after move
    const M done = held & (last != B(0.0)) & gone & !in_s;
    const M out_of_time = on & !done & (t >= B(f.max_time_s));   // simulate_safety's loop condition
    for (std::size_t i = 0; i < N; ++i)
      if (scheduler.busy(i)) ++scheduler.book(i).steps;
    const M run_ends = done | out_of_time;
    lanes::for_each_lane(leg_ends | next_waypoint | run_ends, [&](std::size_t i) {
      SafetyLaneRun& run = scheduler.book(i);
      const std::uint64_t bit = std::uint64_t{1} << i;
      if (lanes::lane_bits(leg_ends) & bit) ++run.leg, set_leg(i);
      if (lanes::lane_bits(next_waypoint) & bit) {
        ++run.target;
        set_lane(inside_since, i, -1.0);
        set_target(i);
      }
      if (lanes::lane_bits(run_ends) & bit) finish(i), scheduler.refill(i, start_run, idle);
    });
  }
}

}  // namespace smcv::analysis::batched

namespace smcv::analysis {

template <class Arch>
void SafetyKernel::operator()(Arch, const SafetyScenario& s, const SafetyScenarioBounds& bounds,
                              std::span<const SafetyRunSetup> setups, std::span<SafetyRunResult> results) const {
  batched::run_safety<Arch>(s, bounds, setups, results);
}

}  // namespace smcv::analysis
