#include "analysis/studies/constrained_smc/robot_bounds.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "proofs_check/constrained_smc/sampling_tolerance.hpp"

namespace smcv::analysis {

namespace {

// What would satisfy a Theorem 14 hypothesis of joint j, in the scenario's keys.
std::string remedy(const std::string& id, const Scenario& s, int j, const proofs_check::JointProblem& pr,
                   const proofs_check::JointBounds& jb) {
  const auto& p = pr.params;
  const double deg = 180 / std::numbers::pi;
  if (id == "eta_ci > 0" || id == "eta_m < min eta_ci")
    return fmt::format("controller.eta_m < constraints.b_c_deg_s - eps_c = {:.6g} rad/s, i.e. constraints.b_c_deg_s "
                       "> {:.6g} (eta_m + eps_c), or a smaller controller.eta_m / controller.eps_c",
                       s.bound.min_value() - controllers::eps_c_max(p), (p.eta_m + controllers::eps_c_max(p)) * deg);
  if (id == "sup |eta_dot_ci| < eta_dot_M")
    return fmt::format("controller.eta_dot_M > {:.6g} rad/s^2 (the certified sup of (5.169)), or a flatter bound "
                       "(smaller constraints.a_c or c_c_deg_s)", jb.eta_dot_sup.hi);
  if (id == "0 < mu_e <= eta_m sqrt2") return "controller.mu_e_fraction in (0, 1]";
  if (id == "sigma_ci(t0) <= eps_ci") {
    // l grows with |e| (5.151): its smallest value over the initial errors is at the smallest |e|.
    const double lo = pr.initial.er_lo, hi = pr.initial.er_hi;
    const double e_min = lo <= 0 && hi >= 0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
    return fmt::format("initial.qdot_halfwidth_deg_s[{}] <= {:.6g}, the smallest bound l at the start of the move",
                       j + 1, s.bound.value(e_min) * deg);
  }
  if (id == "eps_c <= l_ci - eta_ci") return "controller.eps_c no larger than the gap between l and eta (5.165)";
  return "";
}

}  // namespace

std::string short_moves(const Scenario& s, const ScenarioBounds& b) {
  std::string out;
  double longest = 0;
  for (const auto& seg : b.segments)
    if (seg.tf_max() > s.max_segment_s) {
      out += fmt::format("{}{}->{}: tf = {:.4g} s", out.empty() ? "" : ", ", seg.from, seg.to, seg.tf_max());
      longest = std::max(longest, seg.tf_max());
    }
  if (out.empty()) return "";
  return fmt::format("{} (5.121) exceeds simulation.max_segment_s = {:.4g} s, where a move ends: raise simulation.max_segment_s to "
                     ">= {:.4g}, or pass --allow-unchecked", out, s.max_segment_s, std::ceil(longest));
}

ScenarioBounds move_bounds(const Scenario& s) {
  ScenarioBounds out;
  // Initial box of the first move, in (q, q').
  core::Vec2 q_center = s.waypoints[0].q, q_half = s.q_halfwidth, v_half = s.qdot_halfwidth;
  for (std::size_t k = 0; k + 1 < s.waypoints.size(); ++k) {
    SegmentBounds seg{s.waypoints[k].name, s.waypoints[k + 1].name, {}, {}};
    for (int j = 0; j < 2; ++j) {
      proofs_check::JointProblem pr;
      pr.params = s.joints[j];
      pr.bound = s.bound;
      pr.mu_e = s.mu_e_fraction[j] * s.joints[j].eta_m * std::numbers::sqrt2;
      const double e = s.waypoints[k + 1].q(j) - q_center(j);
      pr.initial = {e - q_half(j), e + q_half(j), -v_half(j), v_half(j)};
      seg.joints[j] = proofs_check::theorem14(pr);
      seg.tolerances[j] = joint_tolerances(s, j, seg.joints[j]);
      for (auto h : seg.joints[j].hypotheses) {
        h.remedy = remedy(h.id, s, j, pr, seg.joints[j]);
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
  return out;
}

ScenarioBounds compute_bounds(const Scenario& s) {
  ScenarioBounds out = move_bounds(s);
  PsiCheck psi = psi_check(s, s.bound.max_value());
  out.hypotheses.insert(out.hypotheses.end(), psi.hypotheses.begin(), psi.hypotheses.end());
  out.psi = psi.bracket;
  out.psi_box = psi.box;
  out.psi_certified = psi.certified;
  return out;
}

JointTolerances joint_tolerances(const Scenario& s, int j, const proofs_check::JointBounds& jb) {
  return channel_tolerances(s.joints[j], s.bound, jb, s.dt);
}

JointTolerances channel_tolerances(const controllers::CsmcParams& p, const controllers::QuadraticBound& bound,
                                   const proofs_check::JointBounds& jb, double dt) {
  using namespace proofs_check;
  const double eta_dot = jb.eta_dot_sup.hi;
  // The gain term g(e) |y'| is bounded on the sigma_r band of (5.95) for every property: off it, near
  // e = 0, g is singular (g(er_floor) y' with er_floor = 1e-12) and no a priori rate bound of the
  // reaching phase is small enough to check anything (README, "Tolerances").
  const Regime band = domain_regime(p, bound, eta_dot, jb.sigma_r_domain);
  Regime outside = band;
  outside.outside_layer = true;   // (5.94) is checked where |sigma_r| > eps_r + eps_c,M > eps_r
  const LawRates on_band = law_rates(p, band), reaching = law_rates(p, outside);
  const LawRates after_tf = law_rates(p, bounded_speed_regime(p, bound, eta_dot, jb.ydot_bound.hi));
  JointTolerances t;
  t.constraint = {dt * (eta_dot + on_band.ydd_M), bound.min_value(), "dt (eta'_sup + y''_M)"};
  t.sigma_domain = {dt * on_band.sigma_r_dot_M, jb.sigma_r_domain, "dt sigma_r'_M"};
  t.sigma_rate = {dt * (jb.rho.hi + reaching.sigma_r_dot_M), jb.sigma_r_domain,
                  "dt (rho + sigma_r'_M for |sigma_r| >= eps_r)"};
  t.er = {dt * jb.ydot_bound.hi, jb.er_M.hi, "dt ydot_bound (5.127)"};
  t.ydot = {dt * after_tf.ydd_M, jb.ydot_bound.hi, "dt y''_M on |e| <= er_M, |y'| <= (5.127)"};
  return t;
}

std::vector<std::string> coarse_tolerances(const ScenarioBounds& b) {
  std::vector<std::string> out;
  for (const auto& seg : b.segments)
    for (int j = 0; j < 2; ++j) {
      const JointTolerances& t = seg.tolerances[j];
      const std::tuple<const char*, const char*, const Tolerance*> all[] = {
          {"constraints (5.62)", "rad/s", &t.constraint}, {"sigma_r domain (5.95)", "rad/s", &t.sigma_domain},
          {"sigma_r rate (5.94)", "rad/s", &t.sigma_rate}, {"|er| <= er_M (5.118)", "rad", &t.er},
          {"|q'| bound (5.127)", "rad/s", &t.ydot}};
      for (const auto& [name, unit, tol] : all)
        if (!tol->meaningful())
          out.push_back(coarse_line(fmt::format("{}->{} joint {}: {}", seg.from, seg.to, j + 1, name), unit, *tol));
    }
  return out;
}

std::string psi_lines(const Scenario& s, const proofs_check::PsiBracket& psi) {
  std::string out;
  for (int j = 0; j < 2; ++j)
    out += fmt::format("sup |Psi_{}| in [{:.6g}, {:.6g}] rad/s^2, assumed Psi_M = {} rad/s^2{}\n", j + 1, psi.lower[j], psi.upper[j],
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
                              fmt::format("Gamma_m = {}, Gamma_M = {}", g_m, g_M),
                              "controller.Gamma_m <= 1 <= controller.Gamma_M (computed torque on the nominal "
                              "model makes Gamma_j = 1)"});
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
         fmt::format("payload up to {} kg (payload.mass_kg, campaign.payload_kg), friction fv <= {}, fs <= {} "
                     "(robot, campaign.fv, campaign.fs) and |q_j'| <= {:.6g} rad/s raise sup |Psi_{}| to {:.6g} "
                     "rad/s^2 (attained at the Ipopt maximizer; certified sup <= {:.6g}) against Psi_M = {} rad/s^2 "
                     "(controller.Psi_M)",
                     out.box.mass_kg[1], out.box.fv[1], out.box.fs[1], qdot_max, j + 1, out.bracket.lower[j],
                     out.bracket.upper[j], assumed),
         fmt::format("controller.Psi_M >= {:.6g} (the certified sup), or a smaller payload or friction range",
                     out.bracket.upper[j])});
  }
  return out;
}

}  // namespace smcv::analysis
