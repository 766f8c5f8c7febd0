#include "analysis/studies/hrc_safety/obstacle_motion.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::analysis {

using core::Vec2;

ObstaclePlan scripted_plan(const SafetySpec& s) {
  ObstaclePlan plan{"scripted", s.obstacle_start, {}};
  for (const auto& leg : s.path) {
    plan.legs.push_back({LegKind::kGoTo, leg.to, 2, leg.speed, 0});
    if (leg.dwell_s > 0) plan.legs.push_back({LegKind::kDwell, Vec2::Zero(), 2, 0, leg.dwell_s});
  }
  return plan;
}

ObstaclePlan random_plan(const SafetySpec& s, double disk_radius, const std::string& kind,
                         const controllers::RobotLinks& robot0, core::Rng& rng) {
  if (kind == "scripted") return scripted_plan(s);
  const double D = disk_radius;
  auto polar = [](double r, double a) { return Vec2(r * std::cos(a), r * std::sin(a)); };
  auto angle = [&] { return core::uniform(rng, -std::numbers::pi, std::numbers::pi); };
  ObstaclePlan plan{kind, polar(core::uniform(rng, D + 0.3, D + 1.5), angle()), {}};
  auto dwell = [&](double lo, double hi) {
    plan.legs.push_back({LegKind::kDwell, Vec2::Zero(), 2, 0, core::uniform(rng, lo, hi)});
  };
  if (kind == "pursuit") {
    // Adversarial: straight at the nearest robot point, full speed, while the robot moves.
    dwell(0, 3);
    plan.legs.push_back({LegKind::kPursue, Vec2::Zero(), 2, s.v_max, core::uniform(rng, 2, 6)});
  } else if (kind == "random_waypoints") {
    const int n = 2 + static_cast<int>(core::uniform(rng, 0, 3));
    for (int k = 0; k < n; ++k) {
      plan.legs.push_back({LegKind::kGoTo, polar(D * std::sqrt(core::uniform(rng, 0, 1)), angle()), 2,
                           s.v_max * core::uniform(rng, 0.3, 1.0), 0});
      dwell(0, 2);
    }
  } else if (kind == "along_link") {
    // Adversarial: on the axis of a link beyond its far end, then head-on along it.
    const int link = core::uniform(rng, 0, 1) < 0.5 ? 1 : 2;
    const Vec2 base = link == 1 ? Vec2::Zero() : robot0.elbow;
    const Vec2 far = link == 1 ? robot0.elbow : robot0.tip;
    plan.start = far + (far - base).normalized() * (D + 0.3);
    dwell(0, 3);
    plan.legs.push_back({LegKind::kAlongLink, Vec2::Zero(), link, s.v_max, core::uniform(rng, 2, 5)});
    dwell(0, 1.5);
  } else {
    throw core::InvalidParameter(fmt::format("obstacle path kind '{}' is unknown", kind));
  }
  // Leave for good: to a point well outside the safety disk.
  plan.legs.push_back({LegKind::kGoTo, polar(D + 2.0, angle()), 2, s.v_max, 0});
  return plan;
}

ObstacleMotion::ObstacleMotion(ObstaclePlan plan) : plan_(std::move(plan)), p_(plan_.start) {}

void ObstacleMotion::choose_velocity(double dt, const controllers::RobotLinks& robot) {
  v_.setZero();
  leg_done_ = false;
  if (finished()) return;
  const MotionLeg& leg = plan_.legs[leg_];
  // Towards `target` at `speed`, stopping on it rather than overshooting.
  auto head_for = [&](const Vec2& target) {
    const Approach<double> a = approach(controllers::planar(p_), controllers::planar(target), leg.speed, dt);
    v_ = {a.v.x, a.v.y};
    return a.arrives;
  };
  const bool timed_out = leg_time_ + dt >= leg.duration_s;
  switch (leg.kind) {
    case LegKind::kGoTo:
      leg_done_ = head_for(leg.to);
      break;
    case LegKind::kPursue:
      head_for(controllers::nearest_robot_point(robot, p_));
      leg_done_ = timed_out;
      break;
    case LegKind::kAlongLink:
      head_for(leg.link == 1 ? robot.elbow : robot.tip);
      leg_done_ = timed_out;
      break;
    case LegKind::kDwell:
      leg_done_ = timed_out;
      break;
  }
}

void ObstacleMotion::move(double dt) {
  p_ += v_ * dt;
  if (finished()) return;
  leg_time_ += dt;
  if (leg_done_) {
    ++leg_;
    leg_time_ = 0;
  }
}

}  // namespace smcv::analysis
