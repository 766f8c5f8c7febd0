#include "analysis/studies/constrained_smc/results_json.hpp"

#include "analysis/common/json_helpers.hpp"
#include "analysis/common/thesis_reference.hpp"

namespace smcv::analysis {

nlohmann::json waypoints_json(const Scenario& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& w : s.waypoints)
    out.push_back({{"name", w.name}, {"x_m", w.xy(0)}, {"y_m", w.xy(1)}, {"q_rad", {w.q(0), w.q(1)}}});
  return out;
}

nlohmann::json robot_parameters(const Scenario& s) {
  nlohmann::json controller = nlohmann::json::array();
  for (int j = 0; j < 2; ++j) {
    nlohmann::json c = nlohmann::json::object();
    for (const auto& [name, member] : controllers::kCsmcFields) c[name] = s.joints[j].*member;
    for (const auto& [name, member] : controllers::kCsmcConstraintFields) {   // one number when both constraints agree
      const auto& v = s.joints[j].*member;
      c[name] = v[0] == v[1] ? nlohmann::json(v[0]) : nlohmann::json::array({v[0], v[1]});
    }
    c["mu_e_fraction"] = s.mu_e_fraction[j];
    controller.push_back(c);
  }
  nlohmann::json waypoints = nlohmann::json::array();
  for (const auto& w : s.waypoints) waypoints.push_back({{"name", w.name}, {"q_rad", {w.q(0), w.q(1)}}});
  return {{"bounds",
           {{"controller", controller},
            {"constraints", {{"a_c_per_rad_s", s.bound.a_c}, {"b_c_rad_s", s.bound.b_c}, {"c_c_rad_s", s.bound.c_c}}},
            {"waypoints", waypoints},
            {"initial", {{"q_halfwidth_rad", {s.q_halfwidth(0), s.q_halfwidth(1)}},
                         {"qdot_halfwidth_rad_s", {s.qdot_halfwidth(0), s.qdot_halfwidth(1)}}}}}},
          {"run",
           {{"robot", {{"fv", s.robot.fv}, {"fs", s.robot.fs}, {"d1_m", s.robot.d1}, {"d2_m", s.robot.d2}}},
            {"payload", {{"mass_kg", s.payload_kg}, {"pick_at", s.pick_at}}},
            {"simulation", {{"dt_s", s.dt}, {"integrator", to_string(s.integration)}, {"hold_s", s.hold_s},
                            {"run_to_tf", s.run_to_tf}, {"max_segment_s", s.max_segment_s}}},
            {"campaign", {{"payload_kg", s.payload_range}, {"fv", s.fv_range}, {"fs", s.fs_range},
                          {"q0_perturb_rad", s.q0_perturb}, {"seed", s.seed}}}}}};
}

namespace {

// The thesis's values for a move, from the scenario's `thesis.segments` list (matched by from/to), or
// the text of a thesis reference that does not apply (thesis_reference.hpp).
nlohmann::json thesis_for(const nlohmann::json& thesis, const std::string& from, const std::string& to, int j) {
  if (!thesis.is_object()) return thesis;
  if (!thesis.contains("segments")) return nullptr;
  for (const auto& seg : thesis["segments"])
    if (seg.value("from", "") == from && seg.value("to", "") == to && seg.contains("joints") &&
        seg["joints"].size() > static_cast<std::size_t>(j))
      return seg["joints"][j];
  return nullptr;
}

}  // namespace

nlohmann::json bounds_json(const Scenario& s, const ScenarioBounds& b) {
  const nlohmann::json parameters = robot_parameters(s);
  const ThesisReference ref = thesis_reference(s.thesis, parameters["bounds"]);
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& seg : b.segments) {
    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < 2; ++j) {
      const auto& r = seg.joints[j];
      joints.push_back({{"sigma_r_M_rad_s", r.sigma_r_M.value},
                        {"er_M_rad", r.er_M.value},
                        {"er_M_star_rad", r.er_M_star.value},
                        {"tau1_s", r.tau1.value},
                        {"tau2_s", r.tau2.value},
                        {"tf_s", r.tf.value},
                        {"ydot_bound_rad_s", r.ydot_bound.value},
                        {"eta_dot_sup_rad_s2", r.eta_dot_sup.value},
                        {"rho_rad_s2", r.rho.value},
                        {"certified",
                         {{"sigma_r_M_rad_s", certified_json(r.sigma_r_M)},
                          {"er_M_rad", certified_json(r.er_M)},
                          {"er_M_star_rad", certified_json(r.er_M_star)},
                          {"tau1_s", certified_json(r.tau1)},
                          {"tau2_s", certified_json(r.tau2)},
                          {"tf_s", certified_json(r.tf)},
                          {"ydot_bound_rad_s", certified_json(r.ydot_bound)},
                          {"eta_dot_sup_rad_s2", certified_json(r.eta_dot_sup)}}},
                        {"thesis", thesis_for(ref.effective(), seg.from, seg.to, j)}});
    }
    segs.push_back({{"from", seg.from}, {"to", seg.to}, {"joints", joints}});
  }
  return {{"scenario", s.name},
          {"parameters", parameters},
          {"thesis_reference", ref.summary()},
          {"hypotheses", hypotheses_json(b.hypotheses)},
          {"segments", segs},
          {"psi_bound", psi_json(s, b.psi)},
          {"psi_certified", b.psi_certified},
          {"waypoints", waypoints_json(s)},
          {"thesis", s.thesis}};
}

nlohmann::json run_json(const RunResult& r) {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& s : r.segments)
    segs.push_back({{"from", s.from}, {"to", s.to}, {"start_s", s.start_s},
                    {"reached_at_s", s.reached_at_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.reached_at_s)},
                    {"end_s", s.end_s}});
  return {{"segments", segs},
          {"worst_constraint_margin_rad_s", r.worst_constraint_margin},
          {"max_abs_psi_rad_s2", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"max_abs_tau_Nm", {r.max_abs_tau(0), r.max_abs_tau(1)}},
          {"assumptions_hold", r.assumptions_hold},
          {"passed", r.passed()},
          {"worst_robustness", worst_robustness(verdicts_json(r.verdicts), r.assumptions_hold)},
          {"verdicts", verdicts_json(r.verdicts)}};
}

nlohmann::json psi_json(const Scenario& s, const proofs_check::PsiBracket& psi) {
  nlohmann::json out = nlohmann::json::array();
  for (int j = 0; j < 2; ++j)
    out.push_back({{"lower", psi.lower[j]},
                   {"upper", psi.upper[j]},
                   {"assumed", s.joints[j].Psi_M},
                   {"maximizer", psi.maximizer[j]},
                   {"boxes", psi.boxes[j]}});
  return out;
}

}  // namespace smcv::analysis
