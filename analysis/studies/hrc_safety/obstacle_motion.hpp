#pragma once
// Obstacle motion (5.194)-(5.196): a sequence of legs, each at a speed <= v_oc,M. A leg goes to a
// fixed point (scripted paths, random way-points, leaving), chases the robot point nearest to the
// obstacle for a while (pursuit), or travels head-on along the current axis of a link towards its
// base joint (approach along a link). Dwell legs stand still. The velocity of a step is constant,
// so p' is exactly what the controller's (5.218) sees.
#include <string>
#include <vector>

#include "analysis/studies/hrc_safety/scenario.hpp"
#include "controllers/safety/safety_geometry.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

// One interval dt towards `target` at `speed`, stopping on it rather than overshooting: the velocity
// and whether it arrives, for any scalar type (a run, the batched safety kernel's lanes).
template <class T>
struct Approach {
  controllers::Planar<T> v;
  decltype(T() <= T()) arrives;
};
template <class T>
Approach<T> approach(const controllers::Planar<T>& p, const controllers::Planar<T>& target, const T& speed, double dt) {
  const T dx = target.x - p.x, dy = target.y - p.y;
  const T dist = core::sqrt(dx * dx + dy * dy);
  const auto arrives = dist <= speed * T(dt);
  return {{core::select(arrives, dx / T(dt), dx * (speed / dist)), core::select(arrives, dy / T(dt), dy * (speed / dist))},
          arrives};
}

enum class LegKind { kGoTo, kPursue, kAlongLink, kDwell };

struct MotionLeg {
  LegKind kind = LegKind::kGoTo;
  core::Vec2 to = core::Vec2::Zero();   // kGoTo
  int link = 2;                          // kAlongLink: 1 or 2
  double speed = 0;                      // [m/s]
  double duration_s = 0;                 // kPursue, kAlongLink, kDwell
};

struct ObstaclePlan {
  std::string kind;                      // scripted, pursuit, random_waypoints, along_link
  core::Vec2 start = core::Vec2::Zero();
  std::vector<MotionLeg> legs;
};

// The scenario's scripted path.
ObstaclePlan scripted_plan(const SafetySpec& s);
// A random plan of the given kind; starts outside the safety disk D of radius `disk_radius`, ends
// far outside it (the obstacle leaves). `robot0`: the links at t0, which the approach along a link
// aims at.
ObstaclePlan random_plan(const SafetySpec& s, double disk_radius, const std::string& kind,
                         const controllers::RobotLinks& robot0, core::Rng& rng);

class ObstacleMotion {
 public:
  explicit ObstacleMotion(ObstaclePlan plan);

  // Choose the velocity for the step [t, t + dt) from the robot's links (the controller reads it
  // for (5.218)), then move with it.
  void choose_velocity(double dt, const controllers::RobotLinks& robot);
  void move(double dt);

  const core::Vec2& position() const { return p_; }
  const core::Vec2& velocity() const { return v_; }   // of the step last taken
  bool finished() const { return leg_ >= plan_.legs.size(); }

 private:
  ObstaclePlan plan_;
  std::size_t leg_ = 0;
  double leg_time_ = 0;
  bool leg_done_ = false;
  core::Vec2 p_, v_ = core::Vec2::Zero();
};

}  // namespace smcv::analysis
