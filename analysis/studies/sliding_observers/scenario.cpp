#include "analysis/studies/sliding_observers/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/study.hpp"
#include "core/errors.hpp"
#include "estimators/sliding_observers/edwards_spurgeon.hpp"
#include "estimators/sliding_observers/utkin_observer.hpp"
#include "estimators/sliding_observers/walcott_zak.hpp"

namespace smcv::analysis {

namespace {

Eigen::MatrixXd matrix(const schema::Reader& parent, const std::string& key) {
  const auto rows = parent.matrix(key);
  Eigen::MatrixXd M(static_cast<long>(rows.size()), static_cast<long>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) M(static_cast<long>(i), static_cast<long>(j)) = rows[i][j];
  return M;
}

// The existence conditions of every listed observer, on the named system, at load.
void require_observers_exist(const ObservedSystem& s, const std::vector<std::string>& observers, const ObserverDesigns& d) {
  for (const auto& name : observers) {
    std::vector<core::Hypothesis> h;
    if (name == "utkin") {
      h = estimators::check(estimators::UtkinParams{
          s.A, s.B, s.C, Eigen::VectorXcd::Constant(std::max(0L, s.A.rows() - s.C.rows()), d.utkin_pole), 1});
    } else if (name == "walcott_zak") {
      const estimators::WalcottZakParams p{s.A, s.B, s.C, d.xi_M, d.walcott_zak_eta};
      h = estimators::check(p);
      if (core::all_hold(h)) h.push_back(estimators::design_walcott_zak(p).hypothesis);
    } else {
      h = estimators::check(estimators::EdwardsSpurgeonParams{s.A, s.B, s.M, s.C, edwards_spurgeon_poles(d, s.C.rows()),
                                                              Eigen::VectorXd(), 1, 0});
    }
    for (auto& x : h)
      if (!x.holds)
        throw core::InvalidParameter(fmt::format("system: {} does not admit observer {}: {}: {} ({})", s.name, name, x.id, x.detail,
                                                 x.equation));
  }
}

}  // namespace

const schema::Section& sliding_observers_schema() {
  using namespace schema;
  static const Section campaign{"the seeded random test systems of every observer", {
      integer("seed", 0, kMaxSeed, "seed of the test systems, initial states and faults", "campaign"),
      integer("runs", 1, 10000, "runs per observer (the report uses min(--runs, runs))", "campaign")}};
  static const Section system{"run 0 of every linear observer's check and simulate's example: x' = A x + B u + M xi, y = C x", {
      text("name", "names the system in outputs"),
      matrix("A", 20, "the state matrix", "(2.159)"),
      matrix("B", 20, "the input matrix", "(2.159)"),
      matrix("C", 20, "the output matrix", "(2.160)"),
      matrix("M", 20, "the fault or disturbance matrix", "(2.173)").optional("B")},
      "", {"every listed observer's existence conditions hold for (A, B, C, M), checked at load (2.159)-(2.178)"}};
  static const Section differentiator{"Levant (2003)'s differentiator on multi-sines with |f^(n+1)| <= L", {
      numbers("orders", 1, estimators::kMaxDifferentiatorOrder, "", "the differentiation orders n checked", "(2.185)-(2.188)")
          .at_least(1).at_most(estimators::kMaxDifferentiatorOrder)
          .rule("distinct integers"),
      number("L", "", "the Lipschitz constant of f^(n)", "(2.184)").above(0),
      numbers("lambda", 6, 6, "", "lambda_0 ... lambda_5", "(2.185)-(2.188)").above(0)
          .optional("Levant (2003): 1.1, 1.5, 2, 3, 5, 8"),
      number("t_end_s", "s", "length of each run", "simulation").above(0),
      numbers("taus", 2, 12, "s", "sampling steps of the tau exponent's fit (no noise)", "(2.185)-(2.188), Levant (2003)'s accuracy").above(0)
          .rule("distinct"),
      numbers("noises", 2, 12, "", "noise bounds of the eps exponent's fit, sampled at noise_tau", "(2.185)-(2.188), Levant (2003)'s accuracy").above(0)
          .rule("distinct"),
      number("noise_tau", "s", "sampling step of the noise runs", "(2.185)-(2.188), Levant (2003)'s accuracy").above(0),
      number("exponent_tolerance", "", "|fitted - theory| allowed per exponent, relative below 1: tolerance x min(1, exponent)",
             "(2.185)-(2.188), Levant (2003)'s accuracy").above(0)},
      "", {"t_end_s / min(taus, noise_tau) <= --max-steps"}};
  static const ObserverDesigns shipped;
  static const Section designs{"the observer designs: the named system's (simulate, the report's figure) and, for xi_M and "
                               "the two eta, every run of the Walcott-Zak and Edwards-Spurgeon campaigns", {
      number("xi_M", "", "the disturbance bound |xi_i| <= xi_M the Walcott-Zak and Edwards-Spurgeon designs assume; "
             "the example's sinusoid has this amplitude", "(2.163)").at_least(0).optional(shipped.xi_M),
      number("utkin_pole", "1/s", "every eigenvalue of Utkin's A11 + L A21", "(2.161)-(2.162)").below(0).optional(shipped.utkin_pole),
      number("utkin_rho_factor", "", "Utkin's rho over the gain keeping |(A21 e1)_i| < rho for the initial error", "(2.162)")
          .above(0).optional(shipped.utkin_rho_factor),
      number("walcott_zak_eta", "", "Walcott-Zak's rho = xi_M + eta", "(2.168)").above(0).optional(shipped.walcott_zak_eta),
      numbers("edwards_spurgeon_poles", 2, 2, "1/s", "A_s22's p eigenvalues, spread evenly from the first to the last",
              "(2.177)").below(0).of("first, last").optional("-2, -3"),
      number("edwards_spurgeon_eta", "", "Edwards-Spurgeon's reaching margin of rho", "(2.179)").above(0)
          .optional(shipped.edwards_spurgeon_eta)}};
  static const Section top = top_level("sliding_observers", "Chapter 2, Section 2.2: the sliding mode observers and "
                                       "Levant's differentiator, each checked on seeded random test systems", {
      section("campaign", campaign, "the seeded runs"),
      section("system", system, "the named example"),
      choice_list("observers", {"utkin", "walcott_zak", "edwards_spurgeon"}, 1, 3, "the linear observers checked",
                  "Section 2.2"),
      section("designs", designs, "the named system's observer designs").optional("as below"),
      section("differentiator", differentiator, "the differentiator (2.184)-(2.188)")});
  return top;
}

SlidingObserversScenario load_sliding_observers_scenario(const std::string& path, long long max_steps) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "sliding_observers", sliding_observers_schema());
  SlidingObserversScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  const auto c = top.child("campaign");
  s.seed = static_cast<unsigned long long>(c.integer("seed"));
  s.runs = static_cast<int>(c.integer("runs"));
  c.done();
  const auto sys = top.child("system");
  s.system = {sys.text("name"), matrix(sys, "A"), matrix(sys, "B"), matrix(sys, "C"), Eigen::MatrixXd()};
  s.system.M = sys.has("M") ? matrix(sys, "M") : s.system.B;
  sys.done();
  s.observers = top.choice_list("observers");
  if (top.has("designs")) {
    const auto g = top.child("designs");
    auto& d = s.designs;
    d.xi_M = g.number("xi_M");
    d.utkin_pole = g.number("utkin_pole");
    d.utkin_rho_factor = g.number("utkin_rho_factor");
    d.walcott_zak_eta = g.number("walcott_zak_eta");
    if (g.has("edwards_spurgeon_poles")) d.edwards_spurgeon_poles = g.pair("edwards_spurgeon_poles");
    d.edwards_spurgeon_eta = g.number("edwards_spurgeon_eta");
    g.done();
  }
  require_observers_exist(s.system, s.observers, s.designs);
  const auto d = top.child("differentiator");
  auto& f = s.differentiator;
  const auto orders = d.numbers("orders");
  f.orders.clear();
  for (std::size_t i = 0; i < orders.size(); ++i) {
    if (orders[i] != std::floor(orders[i]))
      d.fail("orders", orders[i], fmt::format("list integers (entry {})", i));
    if (std::find(f.orders.begin(), f.orders.end(), static_cast<int>(orders[i])) != f.orders.end())
      d.fail("orders", orders[i], fmt::format("list each order once (entry {} repeats it)", i));
    f.orders.push_back(static_cast<int>(orders[i]));
  }
  if (d.has("lambda")) {
    const auto l = d.numbers("lambda");
    for (std::size_t i = 0; i < l.size(); ++i) f.lambda[i] = l[i];
  }
  f.L = d.number("L");
  f.t_end = d.number("t_end_s");
  auto distinct = [&](const std::vector<double>& v, const char* key) {
    if (std::set<double>(v.begin(), v.end()).size() != v.size())
      d.fail(key, "values must be distinct (a fitted slope needs them)");
  };
  f.taus = d.numbers("taus");
  distinct(f.taus, "taus");
  f.noises = d.numbers("noises");
  distinct(f.noises, "noises");
  f.noise_tau = d.number("noise_tau");
  s.exponent_tolerance = d.number("exponent_tolerance");
  d.done();
  top.done();
  const double smallest = std::min(*std::min_element(f.taus.begin(), f.taus.end()), f.noise_tau);
  require_steps("differentiator.t_end_s / the smallest of differentiator.taus and differentiator.noise_tau", f.t_end / smallest, max_steps);
  return s;
}

}  // namespace smcv::analysis
