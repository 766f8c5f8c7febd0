#pragma once
// The safe robot controller of Section 5.2.1: Algorithm 3 per joint on the contour-graph bounds
// eta_ci,j = l_ci,j - eps_ci,j (5.216), the stop-zone set-point shifting of Algorithm 4, and the
// computed-torque wrapper (5.152) on the nominal model.
#include <array>

#include "controllers/constrained_smc/computed_torque.hpp"
#include "controllers/safety/contour_graph.hpp"
#include "controllers/constrained_smc/csmc.hpp"
#include "controllers/safety/safety_geometry.hpp"

namespace smcv::controllers {

// Algorithm 4's switch when p_oc enters or leaves S, generic in the scalar (core/math.hpp): on entry
// w*_j <- w_j and w_j <- q_j, on leaving w_j <- w*_j. `outside` is 1 while IsOutside holds, else 0.
template <class T, class Mask>
void stop_zone_switch(const Mask& in_stop_zone, T& outside, plants::Joints<T>& w_star, plants::Joints<T>& w,
                      const plants::Joints<T>& q) {
  const auto is_out = outside != T(0.0);
  const auto enter = is_out & in_stop_zone, leave = (!is_out) & (!in_stop_zone);
  for (int j = 0; j < 2; ++j) {
    w_star[j] = core::select(enter, w[j], w_star[j]);
    w[j] = core::select(enter, q[j], core::select(leave, w_star[j], w[j]));
  }
  outside = core::select(enter, T(0.0), core::select(leave, T(1.0), outside));
}

// Algorithm 4. IsOutside starts true and p_oc(t0) is assumed outside S. The set point variable w_j is
// the supervisor's: the task assigns it (a new w outside a stop), Algorithm 4 stores it in w* and holds
// q on entry, and restores w* on leaving, which stays the set point until the task assigns another. A
// task that assigned a new set point during a stop would see it replaced by w* on leaving (the literal
// algorithm); the safety simulation pauses its task while the robot is stopped, so it never does.
class StopSupervisor {
 public:
  // The set point to track this step, given whether p_oc is in S, the task's set point w and q.
  const core::Vec2& update(bool in_stop_zone, const core::Vec2& w, const core::Vec2& q) {
    if (!assigned_ || w != task_w_) {   // the task writes w_j
      assigned_ = true;
      task_w_ = w;
      if (is_outside()) active_ = {w(0), w(1)};
    }
    stop_zone_switch(in_stop_zone, outside_, w_star_, active_, plants::Joints<double>{q(0), q(1)});
    setpoint_ = {active_[0], active_[1]};
    return setpoint_;
  }
  bool is_outside() const { return outside_ != 0.0; }
  core::Vec2 stored_setpoint() const { return {w_star_[0], w_star_[1]}; }

 private:
  bool assigned_ = false;
  double outside_ = 1.0;
  core::Vec2 task_w_ = core::Vec2::Zero();
  plants::Joints<double> w_star_{0.0, 0.0}, active_{0.0, 0.0};
  core::Vec2 setpoint_ = core::Vec2::Zero();
};

class SafeRobotCsmc {
 public:
  // The contour graph's disk follows from the nominal links and b (5.197).
  SafeRobotCsmc(const std::array<CsmcParams, 2>& joints, const ContourLimits& limits, double b,
                const plants::TwoLinkParams& nominal)
      : joints_{Csmc(joints[0]), Csmc(joints[1])},
        graph_(contour_graph(limits, nominal.d1, nominal.d2, b)),
        b_(b),
        nominal_(nominal) {
    core::require_all(check(graph_));   // throws core::InvalidParameter naming the rule
    if (!(b > 0)) throw core::InvalidParameter("b", b, "must be > 0", "(5.199)");
  }

  // Joint torques for the task's set point w, given the obstacle centre and its velocity (the
  // derivative (5.218) needs it); no allocation, no exceptions. `trig` is joint_trig(q), which the
  // caller shares with the plant.
  core::Vec2 step(const core::Vec2& q, const core::Vec2& qd, const core::Vec2& w,
                  const core::Vec2& p_oc, const core::Vec2& p_oc_dot) {
    return step(q, qd, w, p_oc, p_oc_dot, plants::joint_trig(q));
  }
  core::Vec2 step(const core::Vec2& q, const core::Vec2& qd, const core::Vec2& w,
                  const core::Vec2& p_oc, const core::Vec2& p_oc_dot, const plants::JointTrig& trig) {
    in_stop_zone_ = controllers::in_stop_zone(robot_links(nominal_.d1, nominal_.d2, q), p_oc, b_);
    const core::Vec2& target = supervisor_.update(in_stop_zone_, w, q);
    setpoint_ = target;
    l_ = graph_.value(p_oc);
    const double l_dot = graph_.rate(p_oc, p_oc_dot);
    for (int j = 0; j < 2; ++j) {
      const auto& eps_c = joints_[j].params().eps_c;   // eta_ci = l - eps_ci (5.216)
      nu_(j) = joints_[j].step({target(j) - q(j), qd(j), {l_ - eps_c[0], l_ - eps_c[1]}, {l_dot, l_dot}});
    }
    return computed_torque(nominal_, trig, qd, nu_);
  }

  const Csmc& joint(int j) const { return joints_[j]; }
  const core::Vec2& nu() const { return nu_; }
  double bound() const { return l_; }                        // l_ci,j of this step
  bool in_stop_zone() const { return in_stop_zone_; }
  const core::Vec2& setpoint() const { return setpoint_; }          // after Algorithm 4

 private:
  std::array<Csmc, 2> joints_;
  ContourGraph graph_;
  double b_;
  plants::TwoLinkParams nominal_;
  StopSupervisor supervisor_;
  core::Vec2 nu_ = core::Vec2::Zero();
  core::Vec2 setpoint_ = core::Vec2::Zero();
  double l_ = 0;
  bool in_stop_zone_ = false;
};

}  // namespace smcv::controllers
