#include "analysis/studies/incremona/scenario.hpp"

#include <set>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

const schema::Section& incremona_schema() {
  using namespace schema;
  static const Section plant{"the plant sigma2' = Psi + Gamma u", {
      number("Psi_M", "", "bound of |Psi|", "(5.8)-(5.9)").at_least(0),
      number("Gamma_m", "", "lower bound of Gamma", "(5.8)-(5.9)").above(0),
      number("Gamma_M", "", "upper bound of Gamma", "(5.8)-(5.9)").rule(">= Gamma_m")}};
  static const Section incremona{"Incremona et al. (2016)'s law (5.10)-(5.11) on the box S_b", {
      number("alpha", "", "the law's gain", "(5.10)").rule("> Psi_M / Gamma_m"),
      range("s1", "", "the box S_b in sigma1", "(5.3)").rule("contains 0"),
      range("s2", "", "the box S_b in sigma2", "(5.3)").rule("contains 0"),
      number("smoothing_delta", "", "the smoothed variant's boundary layer", "(5.10)").above(0)}};
  static const Section algorithm3 = [] {
    return Section{"Algorithm 3 on the same plant under the moving bound |sigma2| <= s2_hi(t), Table 5.3 names "
                   "(Psi_M, Gamma_m, Gamma_M from plant)", csmc_fields(false), "",
                   {"mu_c1, mu_c2 >= mu_r (Theorem 12)",
                    "eta_dot_M >= the moving bound's rate (s2_hi - ramp.s2_hi_end) / (ramp.t1 - ramp.t0) (5.38)",
                    "eta_m <= ramp.s2_hi_end - eps_c,M (5.37)"}};
  }();
  static const Section ramp{"the velocity bound s2_hi falls to s2_hi_end over [t0, t1] (an approaching obstacle)", {
      number("s2_hi_end", "", "the bound's end value", "(5.3)").above(0).rule("<= incremona.s2[1]"),
      number("t0", "s", "start of the fall", "the moving bound").at_least(0),
      number("t1", "s", "end of the fall", "the moving bound").rule("in (t0, comparison.t_end)")}};
  static const Section comparison{"the side-by-side run of both laws", {
      number("dt", "s", "sampling time", "explicit Euler").above(0).at_most(1e-2),
      number("t_end", "s", "horizon", "simulation").above(0).rule("t_end / dt <= 1e7 steps"),
      number("sigma1_0", "", "initial sigma1", "(5.3)").rule("(sigma1_0, sigma2_0) in S_I, the box (5.3) without the "
                                                             "corners beyond (5.27)"),
      number("sigma2_0", "", "initial sigma2", "(5.3)"),
      section("ramp", ramp, "the moving bound")}};
  static const Section campaign{"starts drawn in S_I", {
      integer("seed", 0, kMaxSeed, "the campaign's seed", "campaign"),
      integer("runs", 1, 10000, "domain-of-attraction runs (the report uses min(--runs, runs))", "campaign")}};
  static const Section top = top_level("incremona", "Section 5.1.1: Incremona et al. (2016)'s constrained SMC with "
                                       "its domain of attraction S_I, against Algorithm 3 on the same plant", {
      section("plant", plant, "the plant (5.8)-(5.9)"),
      section("incremona", incremona, "the law (5.10)-(5.11)"),
      section("algorithm3", algorithm3, "Algorithm 3"),
      section("comparison", comparison, "the comparison run"),
      section("campaign", campaign, "the campaign")});
  return top;
}

IncremonaScenario load_incremona_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "incremona", incremona_schema());
  IncremonaScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");

  const auto plant = top.child("plant");
  auto& L = s.law;
  L.Psi_M = plant.number("Psi_M"), L.Gamma_m = plant.number("Gamma_m"), L.Gamma_M = plant.number("Gamma_M");
  plant.done();
  const auto inc = top.child("incremona");
  L.alpha = inc.number("alpha");
  const Range s1 = inc.range("s1"), s2 = inc.range("s2");
  L.s1_lo = s1[0], L.s1_hi = s1[1], L.s2_lo = s2[0], L.s2_hi = s2[1];
  for (const auto& h : controllers::check(L))
    if (!h.holds) throw InvalidParameter(fmt::format("incremona / plant: {} violated: {} ({})", h.id, h.detail, h.equation));
  s.smoothing_delta = inc.number("smoothing_delta");
  inc.done();

  const auto a3 = top.child("algorithm3");
  controllers::CsmcParams from_plant;
  from_plant.Psi_M = L.Psi_M, from_plant.Gamma_m = L.Gamma_m, from_plant.Gamma_M = L.Gamma_M;
  s.algorithm3 = read_csmc(a3, from_plant);
  a3.done();

  const auto c = top.child("comparison");
  s.dt = c.number("dt"), s.t_end = c.number("t_end");
  if (!(s.t_end / s.dt <= 1e7))
    c.fail("t_end", s.t_end, fmt::format("be <= 1e7 dt (dt = {}): at most 1e7 steps", s.dt), "absurd work");
  s.s1_0 = c.number("sigma1_0"), s.s2_0 = c.number("sigma2_0");
  if (!controllers::in_domain_of_attraction(L, s.s1_0, s.s2_0))
    throw InvalidParameter(fmt::format("comparison.sigma1_0, sigma2_0 = ({}, {}): must lie in Incremona's domain of attraction S_I "
                                       "(the box (5.3) without the corners beyond (5.27))", s.s1_0, s.s2_0));
  const auto ramp = c.child("ramp");
  s.ramp_s2_hi_end = ramp.number("s2_hi_end"), s.ramp_t0 = ramp.number("t0"), s.ramp_t1 = ramp.number("t1");
  if (!(s.ramp_s2_hi_end <= L.s2_hi)) ramp.fail("s2_hi_end", s.ramp_s2_hi_end, fmt::format("be <= s2_hi = {}", L.s2_hi));
  if (!(s.ramp_t1 > s.ramp_t0 && s.ramp_t1 < s.t_end))
    ramp.fail("t1", s.ramp_t1, fmt::format("satisfy t0 = {} < t1 < t_end = {}", s.ramp_t0, s.t_end));
  ramp.done();
  c.done();
  const double rate = (L.s2_hi - s.ramp_s2_hi_end) / (s.ramp_t1 - s.ramp_t0);
  if (!(s.algorithm3.eta_dot_M >= rate && s.algorithm3.eta_m <= s.ramp_s2_hi_end - controllers::eps_c_max(s.algorithm3)))
    throw InvalidParameter(fmt::format("algorithm3: the moving bound needs eta_dot_M >= {} (its rate) and eta_m <= {} "
                                       "(its end minus eps_c); got eta_dot_M = {}, eta_m = {} ((5.37)-(5.38))",
                                       rate, s.ramp_s2_hi_end - controllers::eps_c_max(s.algorithm3), s.algorithm3.eta_dot_M,
                                       s.algorithm3.eta_m));

  const auto camp = top.child("campaign");
  s.seed = static_cast<unsigned long long>(camp.integer("seed"));
  s.runs = static_cast<int>(camp.integer("runs"));
  camp.done();
  top.done();
  return s;
}

}  // namespace smcv::analysis
