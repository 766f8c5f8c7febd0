#pragma once
// The MIMO constrained controller of Section 5.1.5: one Algorithm-3 channel per joint (5.161)-(5.164)
// with eta_ci,j = l_ci,j - eps_ci,j (5.165) on the quadratic bound (5.151), wrapped in the
// computed-torque law (5.152) on the nominal model.
#include <array>

#include "controllers/constrained_smc/computed_torque.hpp"
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc.hpp"

namespace smcv::controllers {

class RobotCsmc {
 public:
  RobotCsmc(const std::array<CsmcParams, 2>& joints, const QuadraticBound& bound,
            const plants::TwoLinkParams& nominal, CsmcVariant variant = CsmcVariant::kPractical)
      : joints_{Csmc(joints[0], variant), Csmc(joints[1], variant)},
        bound_(bound),
        nominal_(nominal) {
    core::require_all(check(bound));   // throws core::InvalidParameter naming the rule
  }

  // Joint torques for the reference w; no allocation, no exceptions. `trig` is joint_trig(q), which
  // the caller shares with the plant.
  core::Vec2 step(const core::Vec2& q, const core::Vec2& qd, const core::Vec2& w) {
    return step(q, qd, w, plants::joint_trig(q));
  }
  core::Vec2 step(const core::Vec2& q, const core::Vec2& qd, const core::Vec2& w, const plants::JointTrig& trig) {
    for (int j = 0; j < 2; ++j) {
      const double e = w(j) - q(j);
      const auto& eps_c = joints_[j].params().eps_c;
      const double l = bound_.value(e);
      const double eta_dot = bound_.rate(e, qd(j));
      nu_(j) = joints_[j].step({e, qd(j), {eta_from_bound(l, eps_c[0]), eta_from_bound(l, eps_c[1])}, {eta_dot, eta_dot}});
    }
    return computed_torque(nominal_, trig, qd, nu_);
  }

  const Csmc& joint(int j) const { return joints_[j]; }
  const core::Vec2& nu() const { return nu_; }
  const QuadraticBound& bound() const { return bound_; }

 private:
  std::array<Csmc, 2> joints_;
  QuadraticBound bound_;
  plants::TwoLinkParams nominal_;
  core::Vec2 nu_ = core::Vec2::Zero();
};

}  // namespace smcv::controllers
