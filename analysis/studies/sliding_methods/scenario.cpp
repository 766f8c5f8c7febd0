#include "analysis/studies/sliding_methods/scenario.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "controllers/terminal_smc/terminal_chain.hpp"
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
      range("chain_gamma_fraction", "", "r > 3: each gamma_j = lo_j + f (1 - lo_j), f drawn in this range, lo_j = (r-j-1)/(r-j)",
            "(2.144)").above(0).below(1).optional("[0.1, 0.85]"),
      integer("chain_max_order", 3, controllers::kMaxChainOrder, "the chain is checked for r = 3 ... this order", "(2.143)")
          .optional(TerminalFamilies{}.chain_max_order),
      number("eta", "", "the reaching margin of both relay gains, k = sup |Psi| + eta", "(2.84), (2.141)").above(0)
          .optional(TerminalFamilies{}.eta),
      number("dt_s", "s", "the sampling time of both families' loops", "sampled-data loop").at_least(1e-7).at_most(1e-3)
          .optional(TerminalFamilies{}.dt)}};
  static const Section super_twisting{"the super-twisting algorithm and the plant class it is certified on", {
      number("lambda", "", "gain lambda of the square-root term", "(2.133)").above(0),
      number("alpha", "", "gain alpha of the integral term", "(2.134)").above(0),
      number("gamma_m", "", "lower bound of the unknown input gain Gamma", "(2.132)").above(0),
      number("gamma_M", "", "upper bound of the unknown input gain Gamma", "(2.132)").rule(">= gamma_m"),
      number("psi_dot_M", "", "bound of |Psi'|, the derivative of the matched uncertainty", "(2.132)").at_least(0),
      number("dt_s", "s", "the sampling time of the loop", "sampled-data loop").at_least(1e-7).at_most(1e-3)
          .optional(SuperTwistingFamily{}.dt)},
      "", {"the Lyapunov certificate of Moreno and Osorio (2012) holds for (lambda, alpha) on the class "
           "(gamma_m, gamma_M, psi_dot_M), checked at load (2.132)-(2.134)"}};
  static const LinearFamily shipped;
  static const Section linear{"the linear methods' designs on their random test systems: unit vector (2.17)-(2.27), "
                              "integral tracking (2.44)-(2.59), boundary layer (2.119)-(2.120), integral SMC (2.108)-(2.114), unmatched "
                              "uncertainty (2.63)-(2.67)", {
      number("xi_M", "", "the matched disturbance bound ||xi|| <= xi_M the gains are sized for; the runs' disturbances "
             "reach it", "(2.26), (2.57), (2.113)").at_least(0).optional(shipped.xi_M),
      number("gamma", "", "the reaching margin of the gain k_s = ||SB|| xi_M + gamma", "(2.25), (2.57)").above(0)
          .optional(shipped.gamma),
      number("delta", "", "the boundary layer's width", "(2.119)").above(0).optional(shipped.delta),
      number("dt_s", "s", "the sampling time of the loop (the law held over each interval)", "sampled-data loop")
          .at_least(1e-6).at_most(1e-2).optional(shipped.dt),
      number("f_M", "", "the unmatched disturbance bound ||f~_u|| <= f_M of the unit vector's unmatched check; the runs' "
             "disturbances reach it", "(2.63)-(2.66)").at_least(0).optional(shipped.f_M)}};
  static const Section relay{"the MIMO relay (2.89)-(2.97) on its coupled test systems", {
      number("dt_s", "s", "the sampling time of the loop", "sampled-data loop").at_least(1e-7).at_most(1e-3)
          .optional(SlidingMethodsScenario{}.relay_dt)}};
  static const EdwardsShtesselFamily es;
  static const Section edwards_shtessel{"Edwards and Shtessel's adaptive gain (2.149)-(2.158) on its test family", {
      number("eta", "", "the reaching margin", "(2.152)").above(0).optional(es.eta),
      number("tau", "s", "the filter's time constant", "(2.153)").above(0).optional(es.tau),
      number("alpha", "", "the gain's share of ||u_eq||", "(2.154)").above(0).below(1).optional(es.alpha),
      number("eps", "", "the width of the domain |delta| <= eps / 2", "(2.154)").above(0).optional(es.eps),
      number("rho_factor", "", "rho = rho_factor ||Psi'||_M / alpha, above the rate of ||u_eq|| / alpha", "(2.156)")
          .above(0).optional(es.rho_factor),
      number("dt_s", "s", "the sampling time of the loop", "sampled-data loop").at_least(1e-7).at_most(1e-3).optional(es.dt),
      number("t_end_s", "s", "each run's horizon (the domain must be kept over its second half)", "(2.157)-(2.158)")
          .above(0).rule("t_end_s / dt_s <= 1e7 steps").optional(es.t_end)}};
  static const RobotFastTerminal rft;
  static const Section robot_fast_terminal{"the fast terminal SM per joint of Chapter 5's two-link robot, k = sup |Psi_j| + eta", {
      number("alpha", "1/s", "the manifold's linear gain", "(2.138)").above(0).optional(rft.alpha),
      number("beta", "", "the manifold's terminal gain", "(2.138)").above(0).optional(rft.beta),
      number("gamma", "", "the manifold's exponent", "(2.138)").above(0).below(1).optional(rft.gamma),
      number("eta", "rad/s^2", "the reaching margin over the certified sup |Psi_j|", "(2.141)").above(0).optional(rft.eta),
      number("dt_s", "s", "the sampling time of the loop", "sampled-data loop").at_least(1e-6).at_most(1e-2)
          .optional(rft.dt)}};
  static const ArbitraryOrderFamily ao;
  static const Section arbitrary_order{"Levant (2003)'s r-sliding controllers (2.128) and (2.131) on chains of integrators", {
      number("psi_M", "", "|Psi| <= psi_M", "(2.127)").at_least(0).optional(ao.psi_M),
      number("gamma_m", "", "lower bound of the input gain Gamma", "(2.127)").above(0).optional(ao.gamma_m),
      number("gamma_M", "", "upper bound of the input gain Gamma", "(2.127)").rule(">= gamma_m").optional(ao.gamma_M),
      numbers("alpha", 4, 4, "", "the gain alpha for r = 1, 2, 3, 4 (the theorem asks it large enough)", "(2.128)").above(0)
          .optional("2, 8, 20, 60"),
      numbers("taus", 2, 12, "s", "sampling steps of the order-of-accuracy fit", "(2.128)").above(0).rule("distinct")
          .optional("0.008, 0.004, 0.002, 0.001, 0.0005"),
      number("t_end_s", "s", "each run's horizon; sup |sigma| is taken over its second half", "(2.128)").above(0)
          .rule("t_end_s / min(taus) <= 1e7 steps").optional(ao.t_end),
      number("tolerance", "", "|fitted order - r| <= tolerance r", "(2.128)").above(0).below(1).optional(ao.tolerance)}};
  static const MultiInputCmSmcFamily mi;
  static const Section multi_input_cm_smc{"Algorithm 1 with m inputs (4.59)-(4.64) on seeded random systems, Theorem 6 per channel", {
      integer("channels", 1, 8, "m, the inputs and sliding variables", "(4.60)").optional(mi.channels),
      number("psi", "", "the boundary layer of every channel", "Algorithm 1").above(0).optional(mi.psi),
      number("p", "", "the exponent of eta~", "(4.69)").above(0).optional(mi.p),
      number("xi", "", "the slope of mu~; k(t0) = xi psi", "(4.70)").above(0).optional(mi.xi),
      number("kappa", "1/s", "the gain rate", "(4.66)").above(0).optional(mi.kappa),
      number("u_max", "", "|u_i| <= u_max (above v_M,i / m_m,i on the family: the return bound exists)", "(4.73)")
          .at_least(5).optional(mi.u_max),
      number("Ts_s", "s", "u* held over Ts", "(4.62)-(4.63)").above(0).optional(mi.Ts),
      number("dt_s", "s", "the law's step", "sampled-data loop").at_least(1e-6).at_most(1e-2).optional(mi.dt),
      number("t_end_s", "s", "each run's horizon", "Theorem 6").above(0).rule("t_end_s / dt_s <= 1e7 steps").optional(mi.t_end)}};
  static const Section top = top_level("sliding_methods", "Chapter 2's sliding mode methods, each with its section's "
                                       "bound checked on seeded random test systems", {
      section("campaign", campaign, "the seeded runs"),
      section("terminal", terminal, "the terminal sliding families (2.138), (2.144)"),
      section("super_twisting", super_twisting, "the super-twisting family (2.132)-(2.134)"),
      section("linear", linear, "the linear methods' designs").optional("as below"),
      section("relay", relay, "the MIMO relay's loop").optional("as below"),
      section("edwards_shtessel", edwards_shtessel, "Edwards-Shtessel's design").optional("as below"),
      section("robot_fast_terminal", robot_fast_terminal, "the robot's fast terminal SM").optional("as below"),
      section("arbitrary_order", arbitrary_order, "the r-sliding controllers' order-of-accuracy family").optional("as below"),
      section("multi_input_cm_smc", multi_input_cm_smc, "Algorithm 1 with m inputs").optional("as below")});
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
  if (tm.has("chain_gamma_fraction")) s.terminal.chain_gamma_fraction = tm.range("chain_gamma_fraction");
  s.terminal.chain_max_order = static_cast<int>(tm.integer("chain_max_order"));
  s.terminal.eta = tm.number("eta");
  s.terminal.dt = tm.number("dt_s");
  tm.done();
  const auto st = top.child("super_twisting");
  auto& f = s.super_twisting;
  f.params = {st.number("lambda"), st.number("alpha"), numerics::Discretization::explicit_euler};
  f.bounds = {st.number("gamma_m"), st.number("gamma_M"), st.number("psi_dot_M")};
  f.dt = st.number("dt_s");
  if (!(f.bounds.gamma_M >= f.bounds.gamma_m))
    st.fail("gamma_M", f.bounds.gamma_M, fmt::format("be >= super_twisting.gamma_m = {}", f.bounds.gamma_m));
  st.done();
  if (top.has("relay")) {
    const auto r = top.child("relay");
    s.relay_dt = r.number("dt_s");
    r.done();
  }
  if (top.has("edwards_shtessel")) {
    const auto e = top.child("edwards_shtessel");
    s.edwards_shtessel = {e.number("eta"), e.number("tau"), e.number("alpha"), e.number("eps"), e.number("rho_factor"),
                          e.number("dt_s"), e.number("t_end_s")};
    if (!(s.edwards_shtessel.t_end / s.edwards_shtessel.dt <= 1e7))
      e.fail("t_end_s", s.edwards_shtessel.t_end, fmt::format("be <= 1e7 dt_s (dt_s = {} s): at most 1e7 steps", s.edwards_shtessel.dt),
             "absurd work");
    e.done();
  }
  if (top.has("robot_fast_terminal")) {
    const auto r = top.child("robot_fast_terminal");
    s.robot_fast_terminal = {r.number("alpha"), r.number("beta"), r.number("gamma"), r.number("eta"), r.number("dt_s")};
    r.done();
  }
  if (top.has("multi_input_cm_smc")) {
    const auto c = top.child("multi_input_cm_smc");
    auto& mi = s.multi_input_cm_smc;
    mi.channels = static_cast<int>(c.integer("channels"));
    mi.psi = c.number("psi"), mi.p = c.number("p"), mi.xi = c.number("xi"), mi.kappa = c.number("kappa");
    mi.u_max = c.number("u_max"), mi.Ts = c.number("Ts_s"), mi.dt = c.number("dt_s"), mi.t_end = c.number("t_end_s");
    if (!(mi.t_end / mi.dt <= 1e7))
      c.fail("t_end_s", mi.t_end, fmt::format("be <= 1e7 dt_s (dt_s = {} s): at most 1e7 steps", mi.dt), "absurd work");
    c.done();
  }
  if (top.has("arbitrary_order")) {
    const auto a = top.child("arbitrary_order");
    auto& ao = s.arbitrary_order;
    ao.psi_M = a.number("psi_M"), ao.gamma_m = a.number("gamma_m"), ao.gamma_M = a.number("gamma_M");
    if (!(ao.gamma_M >= ao.gamma_m)) a.fail("gamma_M", ao.gamma_M, fmt::format("be >= arbitrary_order.gamma_m = {}", ao.gamma_m));
    if (a.has("alpha")) {
      const auto al = a.numbers("alpha");
      for (std::size_t i = 0; i < ao.alpha.size(); ++i) ao.alpha[i] = al[i];
    }
    if (a.has("taus")) ao.taus = a.numbers("taus");
    if (std::set<double>(ao.taus.begin(), ao.taus.end()).size() != ao.taus.size())
      a.fail("taus", "values must be distinct (a fitted slope needs them)");
    ao.t_end = a.number("t_end_s");
    const double finest = *std::min_element(ao.taus.begin(), ao.taus.end());
    if (!(ao.t_end / finest <= 1e7))
      a.fail("t_end_s", ao.t_end, fmt::format("be <= 1e7 min(taus) (min(taus) = {} s): at most 1e7 steps", finest), "absurd work");
    ao.tolerance = a.number("tolerance");
    a.done();
  }
  if (top.has("linear")) {
    const auto l = top.child("linear");
    s.linear = {l.number("xi_M"), l.number("gamma"), l.number("delta"), l.number("dt_s"), l.number("f_M")};
    l.done();
  }
  top.done();
  auto cert = controllers::certify_super_twisting(f.params, f.bounds);
  cert.hypothesis.remedy = "raise super_twisting.alpha above super_twisting.psi_dot_M / super_twisting.gamma_m, and super_twisting.lambda with it";
  core::require_all({cert.hypothesis});
  return s;
}

}  // namespace smcv::analysis
