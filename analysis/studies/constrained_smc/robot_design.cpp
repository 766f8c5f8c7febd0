#include "analysis/studies/constrained_smc/robot_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "analysis/studies/constrained_smc/campaign.hpp"
#include "analysis/studies/constrained_smc/simulation.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace {

constexpr double kInfeasible = std::numeric_limits<double>::infinity();

Scenario with_gains(const Scenario& s, const std::vector<double>& z) {
  Scenario c = s;
  for (int j = 0; j < 2; ++j) c.joints[j] = scaled_gains(s.joints[j], z);
  return c;
}

// The screening run: from the first waypoint at rest with the campaign's heaviest payload and
// largest friction, each move ending once both joints are within er_M (the torque peaks while the
// joints reach their bound; the campaign checks the whole move).
RunSetup screening_setup(const Scenario& c) {
  RunSetup u = nominal_setup(c);
  u.payload_kg = c.payload_range[1];
  u.truth.fv = c.fv_range[1], u.truth.fs = c.fs_range[1];
  return u;
}

// The certified objective of `c`, or +inf when a check fails or the screening run asks for more
// torque than the limit.
double objective(const Scenario& c, const std::string& minimize) {
  for (const auto& p : c.joints)
    for (const auto& h : controllers::check(p))
      if (!h.holds) return kInfeasible;
  const ScenarioBounds b = move_bounds(c);
  if (!core::all_hold(b.hypotheses) || b.segments.size() + 1 != c.waypoints.size()) return kInfeasible;
  if (!coarse_tolerances(b).empty() || !short_moves(c, b).empty()) return kInfeasible;
  Scenario screen = c;
  screen.run_to_tf = false, screen.hold_s = 0;
  const RunResult run = simulate(screen, b, screening_setup(c));
  if (!torque_limit_violation(c, run.max_abs_tau).empty()) return kInfeasible;
  return design_objective(b, minimize);
}

}  // namespace

double design_objective(const ScenarioBounds& b, const std::string& minimize) {
  double tf = 0, er = 0;
  for (const auto& seg : b.segments) {
    tf += seg.tf_max();
    for (const auto& j : seg.joints) er = std::max(er, j.er_M.hi);
  }
  return minimize == "tf" ? tf : er;
}

RobotDesign design_robot(const Scenario& s, const DesignOptions& o) {
  check_minimize(o.minimize);
  if (!std::isfinite(s.tau_max(0)) || !std::isfinite(s.tau_max(1)))
    throw core::InvalidParameter(fmt::format("{}: design needs robot.tau_max_Nm, the actuators' torque limit (5.152): without one the "
                                             "largest gains would win; each confirming run checks it",
                                             s.name));
  const Scenario c = campaign_view(s);
  const GainSearchOptions so{o.budget, o.seed, o.confirm_candidates};
  RobotDesign r;
  r.search = search_gains(
      kGainDims, so, o.minimize, [&](const std::vector<double>& z) { return objective(with_gains(c, z), o.minimize); },
      [&](const std::vector<double>& z) {   // a seeded campaign of the claimed bounds, |tau_j| within the limit
        CampaignOptions co;
        co.runs = o.confirm_runs, co.threads = 2, co.seed = o.seed, co.progress = false;
        return run_campaign(with_gains(s, z), co);
      });
  r.start = s.joints;
  r.start_bounds = compute_bounds(c);
  const Scenario best = with_gains(c, r.search.best);
  r.best = best.joints;
  r.best_bounds = compute_bounds(best);
  return r;
}

}  // namespace smcv::analysis
