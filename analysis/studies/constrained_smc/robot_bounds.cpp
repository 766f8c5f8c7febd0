#include "analysis/studies/constrained_smc/robot_bounds.hpp"

#include <numbers>

#include <fmt/format.h>

namespace smcv::analysis {

ScenarioBounds compute_bounds(const Scenario& s) {
  ScenarioBounds out;
  // Initial box of the first move, in (q, q').
  core::Vec2 q_center = s.waypoints[0].q, q_half = s.q_halfwidth, v_half = s.qdot_halfwidth;
  for (std::size_t k = 0; k + 1 < s.waypoints.size(); ++k) {
    SegmentBounds seg{s.waypoints[k].name, s.waypoints[k + 1].name, {}};
    for (int j = 0; j < 2; ++j) {
      proofs_check::JointProblem pr;
      pr.params = s.joints[j];
      pr.bound = s.bound;
      pr.mu_e = s.mu_e_fraction[j] * s.joints[j].eta_m * std::numbers::sqrt2;
      const double e = s.waypoints[k + 1].q(j) - q_center(j);
      pr.initial = {e - q_half(j), e + q_half(j), -v_half(j), v_half(j)};
      seg.joints[j] = proofs_check::theorem14(pr);
      for (auto h : seg.joints[j].hypotheses) {
        h.id = fmt::format("{}->{} joint {}: {}", seg.from, seg.to, j + 1, h.id);
        out.hypotheses.push_back(h);
      }
    }
    const bool ok = core::all_hold(seg.joints[0].hypotheses) && core::all_hold(seg.joints[1].hypotheses);
    out.segments.push_back(seg);
    if (!ok) break;
    q_center = s.waypoints[k + 1].q;
    for (int j = 0; j < 2; ++j) {
      q_half(j) = seg.joints[j].er_M.hi;
      v_half(j) = seg.joints[j].ydot_bound.hi;
    }
  }

  PsiCheck psi = psi_check(s, s.bound.max_value());
  out.hypotheses.insert(out.hypotheses.end(), psi.hypotheses.begin(), psi.hypotheses.end());
  out.psi = psi.bracket;
  out.psi_box = psi.box;
  out.psi_certified = psi.certified;
  return out;
}

std::string psi_lines(const Scenario& s, const proofs_check::PsiBracket& psi) {
  std::string out;
  for (int j = 0; j < 2; ++j)
    out += fmt::format("sup |Psi_{}| in [{:.6g}, {:.6g}], assumed Psi_M = {}{}\n", j + 1, psi.lower[j], psi.upper[j],
                       s.joints[j].Psi_M,
                       s.joints[j].Psi_M >= psi.upper[j] ? "" : " (applicability NOT certified for this joint)");
  return out;
}

PsiCheck psi_check(const Scenario& s, double qdot_max) {
  PsiCheck out;
  for (int j = 0; j < 2; ++j) {
    const double g_m = s.joints[j].Gamma_m, g_M = s.joints[j].Gamma_M;
    out.hypotheses.push_back({fmt::format("joint {}: Gamma_m <= Gamma_j = 1 <= Gamma_M", j + 1),
                              "(5.157)", g_m <= 1.0 && 1.0 <= g_M,
                              fmt::format("Gamma_m = {}, Gamma_M = {}", g_m, g_M)});
  }
  // Operating box of sup |Psi_j|: any configuration, |q'_j| within the largest bound (Theorem 8),
  // the payload and friction ranges of the scenario and its campaign.
  out.box.qdot_max = qdot_max;
  out.box.mass_kg = {std::min(0.0, s.payload_range[0]), std::max(s.payload_kg, s.payload_range[1])};
  out.box.fv = {std::min(s.robot.fv, s.fv_range[0]), std::max(s.robot.fv, s.fv_range[1])};
  out.box.fs = {std::min(s.robot.fs, s.fs_range[0]), std::max(s.robot.fs, s.fs_range[1])};
  out.bracket = proofs_check::psi_bracket(s.robot, out.box);
  out.certified = true;
  for (int j = 0; j < 2; ++j) {
    const double assumed = s.joints[j].Psi_M;
    out.certified &= assumed >= out.bracket.upper[j];
    out.hypotheses.push_back(
        {fmt::format("joint {}: Psi_M >= sup |Psi_j| (lower end of the bracket)", j + 1),
         "(5.34), (5.156)", assumed >= out.bracket.lower[j],
         fmt::format("Psi_M = {} must be >= {:.6g} = |Psi_{}| attained at the Ipopt maximizer; "
                     "certified sup <= {:.6g}",
                     assumed, out.bracket.lower[j], j + 1, out.bracket.upper[j])});
  }
  return out;
}

}  // namespace smcv::analysis
