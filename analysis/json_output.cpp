#include "analysis/json_output.hpp"

#include <numbers>

namespace smcv::analysis {

nlohmann::json hypotheses_json(const std::vector<core::Hypothesis>& hs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& h : hs)
    out.push_back({{"id", h.id}, {"equation", h.equation}, {"holds", h.holds}, {"detail", h.detail}});
  return out;
}

nlohmann::json certified_json(const core::Certified& c) {
  return {{"value", c.value}, {"lo", c.lo}, {"hi", c.hi}};
}

namespace {

nlohmann::json waypoints_json(const Scenario& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& w : s.waypoints)
    out.push_back({{"name", w.name}, {"x_m", w.xy(0)}, {"y_m", w.xy(1)}, {"q_rad", {w.q(0), w.q(1)}}});
  return out;
}

// The thesis's values for a move, from the scenario's `thesis.segments` list (matched by from/to).
nlohmann::json thesis_for(const Scenario& s, const std::string& from, const std::string& to, int j) {
  if (!s.thesis.contains("segments")) return nullptr;
  for (const auto& seg : s.thesis["segments"])
    if (seg.value("from", "") == from && seg.value("to", "") == to && seg.contains("joints") &&
        seg["joints"].size() > static_cast<std::size_t>(j))
      return seg["joints"][j];
  return nullptr;
}

}  // namespace

nlohmann::json bounds_json(const Scenario& s, const ScenarioBounds& b) {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& seg : b.segments) {
    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < 2; ++j) {
      const auto& r = seg.joints[j];
      joints.push_back({{"sigma_r_M", r.sigma_r_M.value},
                        {"er_M_rad", r.er_M.value},
                        {"er_M_star_rad", r.er_M_star.value},
                        {"tau1_s", r.tau1.value},
                        {"tau2_s", r.tau2.value},
                        {"tf_s", r.tf.value},
                        {"ydot_bound_rad_s", r.ydot_bound.value},
                        {"eta_dot_sup_rad_s2", r.eta_dot_sup.value},
                        {"rho", r.rho.value},
                        {"certified",
                         {{"sigma_r_M", certified_json(r.sigma_r_M)},
                          {"er_M_rad", certified_json(r.er_M)},
                          {"er_M_star_rad", certified_json(r.er_M_star)},
                          {"tau1_s", certified_json(r.tau1)},
                          {"tau2_s", certified_json(r.tau2)},
                          {"tf_s", certified_json(r.tf)},
                          {"ydot_bound_rad_s", certified_json(r.ydot_bound)},
                          {"eta_dot_sup_rad_s2", certified_json(r.eta_dot_sup)}}},
                        {"thesis", thesis_for(s, seg.from, seg.to, j)}});
    }
    segs.push_back({{"from", seg.from}, {"to", seg.to}, {"joints", joints}});
  }
  return {{"scenario", s.name},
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
          {"max_abs_psi", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"assumptions_hold", r.assumptions_hold},
          {"passed", r.passed()},
          {"verdicts", verdicts_json(r.verdicts)}};
}

nlohmann::json verdicts_json(const std::vector<core::Verdict>& verdicts) {
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : verdicts)
    v.push_back({{"property", x.property}, {"outcome", core::to_string(x.outcome)},
                 {"margin", x.margin}, {"tolerance", x.tolerance}, {"time_of_worst_s", x.time_of_worst},
                 {"detail", x.detail}});
  return v;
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

nlohmann::json safety_bounds_json(const Scenario& s, const SafetyScenarioBounds& b) {
  const auto& t = b.theorem;
  // The thesis's values in the suite's units (SI, radians).
  nlohmann::json thesis = nlohmann::json::object();
  const double deg = std::numbers::pi / 180;
  const nlohmann::json& th = s.thesis;
  auto copy = [&](const char* from, const char* to, double scale) {
    if (th.contains(from)) thesis[to] = th[from].get<double>() * scale;
  };
  copy("qdot_M_deg_s", "qdot_M_rad_s", deg);
  copy("v_collision_bound_m_s", "v_collision_bound_m_s", 1);
  copy("tau_s", "tau_s", 1);
  copy("b_required_m", "b_required_m", 1);
  copy("b_m", "b_m", 1);
  copy("er_M_deg", "er_M_rad", deg);
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : t.joints)
    joints.push_back({{"rho", certified_json(j.rho)},
                      {"tau1_s", certified_json(j.tau1)},
                      {"er_M_star_rad", certified_json(j.er_M_star)},
                      {"er_M_rad", certified_json(j.er_M)},
                      {"tau2_s", certified_json(j.tau2)},
                      {"qdot_M_rad_s", certified_json(j.qdot_M)}});
  const auto& f = *s.safety;
  nlohmann::json safety = {
      {"qdot_M_rad_s", t.qdot_M.value},
      {"v_collision_bound_m_s", t.v_collision.value},
      {"tau_s", t.tau.value},
      {"tau_proof_s", t.tau_proof.value},
      {"b_required_m", t.b_required.value},
      {"b_required_proof_m", t.b_required_proof.value},
      {"b_m", f.b},
      {"b_sufficient", t.b_sufficient},
      {"er_M_rad", t.er_M.value},
      {"v_max_m_s", f.v_max},
      {"v_max_admissible_m_s", t.v_max_admissible},
      {"v_max_binding", t.v_max_binding},
      {"radius_m", f.ro},
      {"contour_graph", {{"l_high_rad_s", f.graph.l_high}, {"l_low_rad_s", f.graph.l_low}, {"m", f.graph.m},
                         {"safety_disk_radius_m", f.graph.disk_radius}}},
      {"point_speed_bracket", {{"lower", t.point_speed.lower}, {"upper", t.point_speed.upper},
                               {"claimed", t.point_speed.claimed}, {"boxes", t.point_speed.boxes}}},
      {"certified", {{"qdot_M_rad_s", certified_json(t.qdot_M)},
                     {"v_collision_bound_m_s", certified_json(t.v_collision)},
                     {"tau_s", certified_json(t.tau)},
                     {"tau_proof_s", certified_json(t.tau_proof)},
                     {"b_required_m", certified_json(t.b_required)},
                     {"er_M_rad", certified_json(t.er_M)}}},
      {"joints", joints},
      {"thesis", thesis}};
  return {{"scenario", s.name},
          {"hypotheses", hypotheses_json(b.hypotheses)},
          {"safety", safety},
          {"psi_bound", psi_json(s, b.psi)},
          {"psi_certified", b.psi_certified},
          {"waypoints", waypoints_json(s)},
          {"thesis", s.thesis}};
}

nlohmann::json safety_run_json(const SafetyRunResult& r) {
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events)
    events.push_back({{"t_s", e.t}, {"entry", e.entry}, {"q_rad", {e.q(0), e.q(1)}},
                      {"p_oc_m", {e.p_oc(0), e.p_oc(1)}}});
  return {{"collided", r.collided},
          {"worst_collision_speed_m_s", r.worst_collision_speed},
          {"stop_zone_events", events},
          {"longest_stay_s", r.longest_stay_s},
          {"reached_at_s", r.reached_at_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.reached_at_s)},
          {"end_s", r.end_s},
          {"worst_constraint_margin_rad_s", r.worst_constraint_margin},
          {"max_abs_psi", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"assumptions_hold", r.assumptions_hold},
          {"passed", r.passed()},
          {"verdicts", verdicts_json(r.verdicts)}};
}

}  // namespace smcv::analysis
