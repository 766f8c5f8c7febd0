#include "analysis/studies/sliding_methods/scenario.hpp"

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

const schema::Section& sliding_methods_schema() {
  using namespace schema;
  static const Section campaign{"the seeded random test systems of every method", {
      integer("seed", 0, kMaxSeed, "seed of the test systems, initial states and disturbances", "campaign"),
      integer("runs", 1, 10000, "runs per method (the report uses min(--runs, runs))", "campaign")}};
  static const Section terminal{"exponent ranges of the random terminal families, drawn per run", {
      range("ftsm_gamma", "", "exponent of the fast terminal manifold", "(2.138)").above(0).below(1),
      range("chain_gamma0", "", "exponent gamma_0 of the terminal chain, r = 3: inside ((r-1)/r, 1)", "(2.144)")
          .above(2.0 / 3, "2/3").below(1),
      range("chain_gamma1", "", "exponent gamma_1 of the terminal chain, r = 3: inside ((r-2)/(r-1), 1)", "(2.144)")
          .above(0.5, "1/2").below(1),
      number("eta", "", "the reaching margin of both relay gains, k = sup |Psi| + eta", "(2.84), (2.141)").above(0)
          .optional(TerminalFamilies{}.eta),
      number("dt_s", "s", "the sampling time of both families' loops", "sampled-data loop").at_least(1e-7).at_most(1e-3)
          .optional(TerminalFamilies{}.dt)}};
  static const Section super_twisting{"the super-twisting algorithm and the plant class it is certified on", {
      number("lambda", "", "gain lambda of the square-root term", "(2.133)").above(0),
      number("alpha", "", "gain alpha of the integral term", "(2.134)").above(0),
      number("gamma_m", "", "lower bound of the unknown input gain Gamma", "(2.132)").above(0),
      number("gamma_M", "", "upper bound of the unknown input gain Gamma", "(2.132)").rule(">= gamma_m"),
      number("psi_dot_M", "", "bound of |Psi'|, the derivative of the matched uncertainty", "(2.132)").at_least(0)},
      "", {"the Lyapunov certificate of Moreno and Osorio (2012) holds for (lambda, alpha) on the class "
           "(gamma_m, gamma_M, psi_dot_M), checked at load (2.132)-(2.134)"}};
  static const LinearFamily shipped;
  static const Section linear{"the linear methods' designs on their random test systems: unit vector (2.17)-(2.27), "
                              "integral tracking (2.44)-(2.59), boundary layer (2.119)-(2.120), integral SMC (2.108)-(2.114)", {
      number("xi_M", "", "the matched disturbance bound ||xi|| <= xi_M the gains are sized for; the runs' disturbances "
             "reach it", "(2.26), (2.57), (2.113)").at_least(0).optional(shipped.xi_M),
      number("gamma", "", "the reaching margin of the gain k_s = ||SB|| xi_M + gamma", "(2.25), (2.57)").above(0)
          .optional(shipped.gamma),
      number("delta", "", "the boundary layer's width", "(2.119)").above(0).optional(shipped.delta),
      number("dt_s", "s", "the sampling time of the loop (the law held over each interval)", "sampled-data loop")
          .at_least(1e-6).at_most(1e-2).optional(shipped.dt)}};
  static const Section top = top_level("sliding_methods", "Chapter 2's sliding mode methods, each with its section's "
                                       "bound checked on seeded random test systems", {
      section("campaign", campaign, "the seeded runs"),
      section("terminal", terminal, "the terminal sliding families (2.138), (2.144)"),
      section("super_twisting", super_twisting, "the super-twisting family (2.132)-(2.134)"),
      section("linear", linear, "the linear methods' designs").optional("as below")});
  return top;
}

SlidingMethodsScenario load_sliding_methods_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "sliding_methods", sliding_methods_schema());
  SlidingMethodsScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  const auto c = top.child("campaign");
  s.seed = static_cast<unsigned long long>(c.integer("seed"));
  s.runs = static_cast<int>(c.integer("runs"));
  c.done();
  const auto tm = top.child("terminal");
  s.terminal.ftsm_gamma = tm.range("ftsm_gamma");
  s.terminal.chain_gamma0 = tm.range("chain_gamma0");
  s.terminal.chain_gamma1 = tm.range("chain_gamma1");
  s.terminal.eta = tm.number("eta");
  s.terminal.dt = tm.number("dt_s");
  tm.done();
  const auto st = top.child("super_twisting");
  auto& f = s.super_twisting;
  f.params = {st.number("lambda"), st.number("alpha"), numerics::Discretization::explicit_euler};
  f.bounds = {st.number("gamma_m"), st.number("gamma_M"), st.number("psi_dot_M")};
  if (!(f.bounds.gamma_M >= f.bounds.gamma_m))
    st.fail("gamma_M", f.bounds.gamma_M, fmt::format("be >= super_twisting.gamma_m = {}", f.bounds.gamma_m));
  st.done();
  if (top.has("linear")) {
    const auto l = top.child("linear");
    s.linear = {l.number("xi_M"), l.number("gamma"), l.number("delta"), l.number("dt_s")};
    l.done();
  }
  top.done();
  auto cert = controllers::certify_super_twisting(f.params, f.bounds);
  cert.hypothesis.remedy = "raise super_twisting.alpha above super_twisting.psi_dot_M / super_twisting.gamma_m, and super_twisting.lambda with it";
  core::require_all({cert.hypothesis});
  return s;
}

}  // namespace smcv::analysis
