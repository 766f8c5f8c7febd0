#include "analysis/studies/hrc_safety/results_json.hpp"

#include <numbers>

#include "analysis/common/json_helpers.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "analysis/studies/constrained_smc/results_json.hpp"

namespace smcv::analysis {

nlohmann::json safety_parameters(const SafetyScenario& s) {
  nlohmann::json p = robot_parameters(s.task);
  p["bounds"].erase("constraints");   // the contour graph replaces (5.151)
  const auto& f = s.safety;
  p["bounds"]["safety"] = {{"l_high_rad_s", f.contour.l_high}, {"l_low_rad_s", f.contour.l_low},
                           {"m_rad_s_per_m", f.contour.m}, {"b_m", f.b}, {"obstacle_radius_m", f.ro},
                           {"v_oc_M_m_s", f.v_max}, {"d1_m", s.task.robot.d1}, {"d2_m", s.task.robot.d2}};
  p["run"]["safety"] = {{"max_time_s", f.max_time_s}, {"campaign_paths", f.campaign_paths}};
  return p;
}

nlohmann::json safety_bounds_json(const SafetyScenario& s, const SafetyScenarioBounds& b) {
  const auto& t = b.theorem;
  const nlohmann::json parameters = safety_parameters(s);
  const ThesisReference ref = thesis_reference(s.task.thesis, parameters["bounds"]);
  // The thesis's values in the suite's units (SI, radians), when they belong to these parameters.
  nlohmann::json thesis = ref.applies ? nlohmann::json::object() : ref.effective();
  const double deg = std::numbers::pi / 180;
  const nlohmann::json th = ref.applies ? s.task.thesis : nlohmann::json::object();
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
    joints.push_back({{"rho_rad_s2", certified_json(j.rho)},
                      {"tau1_s", certified_json(j.tau1)},
                      {"er_M_star_rad", certified_json(j.er_M_star)},
                      {"er_M_rad", certified_json(j.er_M)},
                      {"tau2_s", certified_json(j.tau2)},
                      {"qdot_M_rad_s", certified_json(j.qdot_M)}});
  const auto& f = s.safety;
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
      {"contour_graph", {{"l_high_rad_s", f.contour.l_high}, {"l_low_rad_s", f.contour.l_low},
                         {"m_rad_s_per_m", f.contour.m}, {"safety_disk_radius_m", safety_graph(s).disk_radius}}},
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
  return {{"scenario", s.task.name},
          {"parameters", parameters},
          {"thesis_reference", ref.summary()},
          {"hypotheses", hypotheses_json(b.hypotheses)},
          {"safety", safety},
          {"psi_bound", psi_json(s.task, b.psi)},
          {"psi_certified", b.psi_certified},
          {"waypoints", waypoints_json(s.task)},
          {"thesis", s.task.thesis}};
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
          {"max_abs_psi_rad_s2", {r.max_abs_psi(0), r.max_abs_psi(1)}},
          {"max_abs_tau_Nm", {r.max_abs_tau(0), r.max_abs_tau(1)}},
          {"assumptions_hold", r.assumptions_hold},
          {"passed", r.passed()},
          {"worst_robustness", worst_robustness(verdicts_json(r.verdicts), r.assumptions_hold)},
          {"verdicts", verdicts_json(r.verdicts)}};
}

}  // namespace smcv::analysis
