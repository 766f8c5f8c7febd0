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

// A matrix written as a list of rows of numbers, every row as long as the first.
Eigen::MatrixXd matrix(const Node& parent, const std::string& key) {
  const Node c = parent.child(key);
  const YAML::Node& rows = c.raw();
  if (!rows.IsSequence() || rows.size() == 0 || rows.size() > 20)
    throw core::InvalidParameter(fmt::format("{}: must be a list of 1 to 20 rows (each a list of numbers)", c.path()));
  Eigen::MatrixXd M;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].IsSequence() || rows[i].size() == 0 || rows[i].size() > 20)
      throw core::InvalidParameter(fmt::format("{}[{}]: must be a list of 1 to 20 numbers", c.path(), i));
    if (i == 0) M.resize(static_cast<long>(rows.size()), static_cast<long>(rows[0].size()));
    if (static_cast<long>(rows[i].size()) != M.cols())
      throw core::InvalidParameter(fmt::format("{}[{}]: has {} entries, row 0 has {} (a matrix's rows have one length)", c.path(),
                                               i, rows[i].size(), M.cols()));
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      const std::string where = fmt::format("{}[{}][{}]", c.path(), i, j);
      double v = 0;
      try {
        v = rows[i][j].as<double>();
      } catch (const YAML::Exception&) {
        throw core::InvalidParameter(fmt::format("{}: not a number", where));
      }
      core::require_finite(where, v, "(2.159)-(2.160)");
      M(static_cast<long>(i), static_cast<long>(j)) = v;
    }
  }
  return M;
}

// The existence conditions of every listed observer, on the named system, at load.
void require_observers_exist(const ObservedSystem& s, const std::vector<std::string>& observers) {
  for (const auto& name : observers) {
    std::vector<core::Hypothesis> h;
    if (name == "utkin") {
      h = estimators::check(estimators::UtkinParams{s.A, s.B, s.C, Eigen::VectorXcd::Constant(std::max(0L, s.A.rows() - s.C.rows()), -3), 1});
    } else if (name == "walcott_zak") {
      h = estimators::check(estimators::WalcottZakParams{s.A, s.B, s.C, 0.5, 0.2});
      if (core::all_hold(h)) h.push_back(estimators::design_walcott_zak({s.A, s.B, s.C, 0.5, 0.2}).hypothesis);
    } else {
      h = estimators::check(estimators::EdwardsSpurgeonParams{s.A, s.B, s.M, s.C, Eigen::VectorXd::Constant(s.C.rows(), -2),
                                                              Eigen::VectorXd(), 1, 0});
    }
    for (auto& x : h)
      if (!x.holds)
        throw core::InvalidParameter(fmt::format("system: {} does not admit observer {}: {}: {} ({})", s.name, name, x.id, x.detail,
                                                 x.equation));
  }
}

}  // namespace

SlidingObserversScenario load_sliding_observers_scenario(const std::string& path, long long max_steps) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "sliding_observers");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "campaign", "system", "observers", "differentiator"});
  SlidingObserversScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  const Node c = top.child("campaign");
  c.allow({"seed", "runs"});
  s.seed = static_cast<unsigned long long>(c.integer("seed", 0, kMaxSeed));
  s.runs = static_cast<int>(c.integer("runs", 1, 10000, "runs per observer"));
  const Node sys = top.child("system");
  sys.allow({"name", "A", "B", "C", "M"});
  s.system = {sys.text("name"), matrix(sys, "A"), matrix(sys, "B"), matrix(sys, "C"), Eigen::MatrixXd()};
  s.system.M = sys.has("M") ? matrix(sys, "M") : s.system.B;
  const Node obs = top.child("observers");
  if (!obs.raw().IsSequence() || obs.raw().size() == 0 || obs.raw().size() > 3)
    throw core::InvalidParameter("observers: must be a list of 1 to 3 of utkin, walcott_zak, edwards_spurgeon");
  for (std::size_t i = 0; i < obs.raw().size(); ++i) {
    const std::string name = scalar_text(obs.raw()[i], fmt::format("observers[{}]", i), "an observer name");
    if (name != "utkin" && name != "walcott_zak" && name != "edwards_spurgeon")
      throw core::InvalidParameter(fmt::format("observers[{}]: '{}' is not a linear observer (allowed: utkin, walcott_zak, edwards_spurgeon)", i, name));
    if (std::find(s.observers.begin(), s.observers.end(), name) != s.observers.end())
      throw core::InvalidParameter(fmt::format("observers[{}]: '{}' is listed twice", i, name));
    s.observers.push_back(name);
  }
  require_observers_exist(s.system, s.observers);
  const Node d = top.child("differentiator");
  d.allow({"orders", "L", "lambda", "t_end_s", "taus", "noises", "noise_tau", "exponent_tolerance"});
  auto& f = s.differentiator;
  const auto orders = d.numbers("orders", 1, 5);
  f.orders.clear();
  for (std::size_t i = 0; i < orders.size(); ++i) {
    if (orders[i] != std::floor(orders[i]) || orders[i] < 1 || orders[i] > estimators::kMaxDifferentiatorOrder)
      throw core::InvalidParameter(fmt::format("differentiator.orders[{}]", i), orders[i], "must be an integer in 1..5", "(2.185)-(2.188)");
    if (std::find(f.orders.begin(), f.orders.end(), static_cast<int>(orders[i])) != f.orders.end())
      throw core::InvalidParameter(fmt::format("differentiator.orders[{}]", i), orders[i], "is listed twice", "(2.185)-(2.188)");
    f.orders.push_back(static_cast<int>(orders[i]));
  }
  if (d.has("lambda")) {
    const auto l = d.numbers("lambda", 6, 6);
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (!(l[i] > 0))
        throw core::InvalidParameter(fmt::format("differentiator.lambda[{}]", i), l[i], "must be > 0", "(2.185)-(2.188)");
      f.lambda[i] = l[i];
    }
  }
  f.L = d.number("L");
  if (!(f.L > 0)) throw core::InvalidParameter("differentiator.L", f.L, "must be > 0 (the Lipschitz constant of f^(n))", "(2.184)");
  f.t_end = d.number("t_end_s");
  if (!(f.t_end > 0)) throw core::InvalidParameter("differentiator.t_end_s", f.t_end, "must be > 0", "scenario format");
  auto steps = [&](const std::vector<double>& v, const char* key) {
    std::set<double> distinct;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] > 0))
        throw core::InvalidParameter(fmt::format("differentiator.{}[{}]", key, i), v[i], "must be > 0", "(2.185)-(2.188)");
      distinct.insert(v[i]);
    }
    if (distinct.size() != v.size())
      throw core::InvalidParameter(fmt::format("differentiator.{}: values must be distinct (a fitted slope needs them)", key));
  };
  f.taus = d.numbers("taus", 2, 12);
  steps(f.taus, "taus");
  f.noises = d.numbers("noises", 2, 12);
  steps(f.noises, "noises");
  f.noise_tau = d.number("noise_tau");
  steps({f.noise_tau}, "noise_tau");
  s.exponent_tolerance = d.number("exponent_tolerance");
  if (!(s.exponent_tolerance > 0))
    throw core::InvalidParameter("differentiator.exponent_tolerance", s.exponent_tolerance, "must be > 0", "scenario format");
  const double smallest = std::min(*std::min_element(f.taus.begin(), f.taus.end()), f.noise_tau);
  require_steps("differentiator.t_end_s / the smallest of differentiator.taus and differentiator.noise_tau", f.t_end / smallest, max_steps);
  return s;
}

}  // namespace smcv::analysis
