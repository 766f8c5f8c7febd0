#include "analysis/studies/siso_csmc/results_json.hpp"

#include <fmt/format.h>

#include "analysis/common/json_helpers.hpp"

namespace smcv::analysis {

nlohmann::json siso_parameters(const SisoScenario& s) {
  nlohmann::json c = nlohmann::json::object();
  for (const auto& [name, member] : controllers::kCsmcFields) c[name] = s.params.*member;
  for (const auto& [name, member] : controllers::kCsmcConstraintFields) {
    const auto& v = s.params.*member;
    c[name] = v[0] == v[1] ? nlohmann::json(v[0]) : nlohmann::json::array({v[0], v[1]});
  }
  c["mu_e_fraction"] = s.mu_e_fraction;
  c["algorithm"] = s.ideal ? 2 : 3;
  return {{"controller", c},
          {"constraints", {{"a_c", s.bound.a_c}, {"b_c", s.bound.b_c}, {"c_c", s.bound.c_c}}},
          {"plant", {{"Psi_M", s.plant.Psi_M}, {"Gamma_m", s.plant.Gamma_m}, {"Gamma_M", s.plant.Gamma_M}}},
          {"initial", {{"er", {s.initial.er_lo, s.initial.er_hi}}, {"ydot", {s.initial.ydot_lo, s.initial.ydot_hi}}}},
          {"simulation", {{"dt", s.dt}, {"steps", s.steps}, {"hold_steps", s.hold_steps}}},
          {"campaign", {{"seed", s.seed}}},
          {"falsify", {{"segments", s.segments}}},
          {"reach", {{"steps", s.reach_steps}, {"cell_er", s.cell_er}, {"cell_ydot", s.cell_ydot}, {"split", s.split}, {"snap_every", s.snap_every}, {"max_boxes", s.max_boxes}}}};
}

nlohmann::json siso_bounds_json(const SisoScenario& s, const SisoChecks& c) {
  const auto& b = c.bounds;
  auto tol = [](const Tolerance& t) { return nlohmann::json{{"value", t.value}, {"bound", t.bound}, {"rule", t.rule}}; };
  return {{"kind", "siso_csmc"},
          {"scenario", s.name},
          {"parameters", siso_parameters(s)},
          {"hypotheses", hypotheses_json(b.hypotheses)},
          {"plant_hypotheses", hypotheses_json(plant_hypotheses(s))},
          {"in_domain_of_attraction", b.in_domain_of_attraction},
          {"bounds",
           {{"eta_dot_sup", certified_json(b.eta_dot_sup)}, {"sigma_r_M", certified_json(b.sigma_r_M)},
            {"rho", certified_json(b.rho)}, {"sigma_r_domain", b.sigma_r_domain}, {"tau1_s", certified_json(b.tau1)},
            {"er_M", certified_json(b.er_M)}, {"er_M_star", certified_json(b.er_M_star)},
            {"tau2_s", certified_json(b.tau2)}, {"tf_s", certified_json(b.tf)}, {"ydot_bound", certified_json(b.ydot_bound)}}},
          {"tolerances", {{"constraint", tol(c.constraint)}, {"sigma_domain", tol(c.sigma_domain)}, {"er", tol(c.er)}}}};
}

nlohmann::json siso_run_json(const SisoRun& r) {
  return {{"passed", r.passed}, {"assumptions_hold", r.assumptions_hold}, {"verdicts", verdicts_json(r.verdicts)}};
}

nlohmann::json reach_json(const SisoScenario& s, const ReachResult& r) {
  auto box = [](const proofs_check::StateBox& b) {
    return nlohmann::json{{"er", {b.er.lower(), b.er.upper()}}, {"ydot", {b.ydot.lower(), b.ydot.upper()}}};
  };
  nlohmann::json j = {{"kind", "siso_csmc"},
                      {"scenario", s.name},
                      {"property", "constraints (5.31)-(5.32): |y'| <= l(er) + tolerance at every step"},
                      {"proved", r.proved},
                      {"steps", r.steps},
                      {"steps_proved", r.steps_proved},
                      {"horizon_s", static_cast<double>(r.steps_proved) * s.dt},
                      {"boxes", r.boxes},
                      {"box_maps", r.box_maps},
                      {"lower_bound_margin", r.lower_bound_margin},
                      {"tolerance", r.tolerance},
                      {"seconds", r.seconds},
                      {"failure", r.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.failure)},
                      {"disturbance", {{"Psi_M", s.plant.Psi_M}, {"Gamma_m", s.plant.Gamma_m}, {"Gamma_M", s.plant.Gamma_M}}},
                      {"model", s.held_input ? "the plant between samples under the held input: y'' = Psi + Gamma u with Psi, Gamma in "
                                               "the certified bracket (5.34), valid while the state stays in the operating box (the "
                                               "runs of verify check it)"
                                             : "the family's Euler step of y'' = Psi + Gamma u (5.33)"}};
  if (r.failure == "constraint") {
    j["failed_step"] = r.failed_step;
    j["failed_box"] = box(r.failed_box);
    j["failed_margin"] = r.failed_margin;
    j["counterexample"] = r.counterexample ? nlohmann::json{{"er0", r.counterexample_start.er},
                                                            {"ydot0", r.counterexample_start.ydot},
                                                            {"step", r.counterexample_step},
                                                            {"margin", r.counterexample_margin},
                                                            {"disturbance", r.counterexample_source}}
                                           : nlohmann::json(nullptr);
  }
  return j;
}

namespace {

std::string unproved_reason(const ReachResult& r) {
  if (r.failure == "max_boxes")
    return fmt::format("not proved: the enclosure needed more than reach.max_boxes cells after step {}; raise reach.max_boxes "
                       "or refine reach.cell_er / reach.cell_ydot", r.steps_proved);
  if (r.failure == "interrupted") return fmt::format("not proved: interrupted after step {} (proved up to it)", r.steps_proved);
  return fmt::format("not proved: the enclosure crosses the constraint at step {} and no sampled run does; refine "
                     "reach.cell_er / reach.cell_ydot", r.failed_step);
}

}  // namespace

SectionClaim reach_claim(const ReachResult& r) {
  const bool refuted = !r.proved && r.failure == "constraint" && r.counterexample;
  return decided_claim("reachability: |y'| <= l(er) + tolerance at every step for every admissible Psi_k, Gamma_k",
                       "(5.31)-(5.32)",
                       r.proved ? core::ClaimOutcome::kHolds
                       : refuted ? core::ClaimOutcome::kExceeded
                                 : core::ClaimOutcome::kNotChecked,
                       fmt::format("certified margin >= {:.4g} (tolerance {:.3g})", r.lower_bound_margin, r.tolerance),
                       fmt::format("{} of {} steps, {} boxes", r.steps_proved, r.steps, r.boxes),
                       r.proved || refuted ? "" : unproved_reason(r));
}

}  // namespace smcv::analysis
