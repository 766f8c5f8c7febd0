#include "analysis/studies/model_free/scenario.hpp"

#include <cmath>
#include <set>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "controllers/model_free/min_ls.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

// At most this many controllers per scenario (each is one closed-loop experiment).
constexpr long long kMaxControllers = 64;

controllers::QpAlgorithm read_solver(const Node& n, const std::string& key) {
  const std::string v = n.text(key);
  if (auto a = controllers::qp_algorithm_named(v)) return *a;
  throw InvalidParameter(fmt::format("{}.{}: '{}' must be quickqp, bleic, denseaul or denseipm (ALGLIB minqp)",
                                     n.path(), key, v));
}

ControllerSpec read_controller(const Node& n, const controllers::PredictiveParams& shared,
                               const plants::NarxShape& shape) {
  const std::string type = n.text("type");
  ControllerSpec c;
  if (type == "min-LS") {
    n.allow({"type"});
    c.type = ControllerSpec::Type::kMinLs;
    c.name = "min-LS";
    return c;
  }
  if (type != "PC")
    throw InvalidParameter(fmt::format("{}.type: '{}' must be min-LS or PC", n.path(), type));
  n.allow({"type", "np", "nc", "constraint"});
  c.type = ControllerSpec::Type::kPredictive;
  c.pc = shared;
  c.pc.np = static_cast<int>(n.integer("np", 1, 10000, "(4.29)"));
  c.pc.nc = static_cast<int>(n.integer("nc", 1, 10000, "(4.29)"));
  c.name = fmt::format("PC np={}", c.pc.np);
  if (n.has("constraint")) {
    const Node k = n.child("constraint");
    k.allow({"output", "max_m", "slack_weight"});
    const int out = static_cast<int>(k.integer("output", 1, shape.r, "(4.55)"));
    c.pc.F = Eigen::MatrixXd::Zero(1, shape.r);
    c.pc.F(0, out - 1) = 1;
    c.pc.f_max = Eigen::VectorXd::Constant(1, k.number("max_m"));
    c.pc.slack_weight = k.number("slack_weight");
    require_non_negative(k.path() + ".slack_weight", c.pc.slack_weight, "(B.4): W = w I must be >= 0");
    c.name += fmt::format(" h{}<={:g} w={:g}", out, c.pc.f_max(0), c.pc.slack_weight);
  }
  require_hypotheses_at(n.path(), controllers::check(c.pc, shape));
  return c;
}

}  // namespace

ModelFreeScenario load_model_free_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  require_kind(root, path, "model_free");
  const Node top(root, "");
  top.allow({"kind", "format_version", "name", "description", "plant", "identification", "experiment", "predictive",
             "controllers", "thesis"});
  ModelFreeScenario s;
  s.name = require_identifier("name", top.text("name"));
  if (top.has("description")) s.description = top.text("description");
  ThreeTankExperiment& x = s.experiment;

  const Node plant = top.child("plant");
  plant.allow({"SA_m2", "Sn_m2", "h_max_m", "Q_max_m3_s", "gamma1", "gamma2", "gamma3"});
  x.plant = {plant.number("SA_m2"),  plant.number("Sn_m2"),  plant.number("h_max_m"), plant.number("Q_max_m3_s"),
             plant.number("gamma1"), plant.number("gamma2"), plant.number("gamma3")};
  require_hypotheses_at("plant", plants::check(x.plant));

  const Node id = top.child("identification");
  id.allow({"r", "m", "ny", "nu", "alpha", "beta", "P0", "zeta0"});
  x.shape = {static_cast<int>(id.integer("r", 3, 3, "(4.43)-(4.45): the three levels")),
             static_cast<int>(id.integer("m", 2, 2, "(4.43)-(4.45): the two pumps")),
             static_cast<int>(id.integer("ny", 1, 100, "(4.5)")), static_cast<int>(id.integer("nu", 1, 100, "(4.5)"))};
  require_hypotheses_at("identification", plants::check(x.shape));
  x.kalman = {id.number("alpha"), id.number("beta"), id.number("P0"), id.number("zeta0")};
  require_hypotheses_at("identification", estimators::check(x.kalman));

  const Node e = top.child("experiment");
  e.allow({"Ts_s", "training_s", "training_reading", "run_s", "samples", "pc_reference", "controlled_outputs", "rank_tolerance",
           "free_run"});
  x.Ts = e.number("Ts_s");
  require_positive("experiment.Ts_s", x.Ts, "(4.5): the sampling time");
  x.training_s = e.number("training_s");
  require_non_negative("experiment.training_s", x.training_s, "(4.51)");
  x.run_s = e.number("run_s");
  require_positive("experiment.run_s", x.run_s, "(4.52)-(4.53)");
  if (!(x.Ts <= x.run_s))   // the means of e^2 and u^2 need at least one sample of the run
    throw InvalidParameter("experiment.Ts_s", x.Ts, fmt::format("must be <= experiment.run_s = {} (one sample at least)", x.run_s),
                           "(4.5), (4.52)-(4.53)");
  const std::string reading = e.text("training_reading");
  if (reading == "every_second") x.reading = TrainingReading::kEverySecond;
  else if (reading == "blocks_of_333s") x.reading = TrainingReading::kBlocksOf333s;
  else throw InvalidParameter(fmt::format("experiment.training_reading: '{}' must be every_second or blocks_of_333s "
                                          "(the two readings of (4.51))", reading));
  const std::string samples = e.text("samples");
  if (samples == "zero_to_end") x.samples = RunSamples::kZeroToEnd;
  else if (samples == "after_each_step") x.samples = RunSamples::kAfterEachStep;
  else throw InvalidParameter(fmt::format("experiment.samples: '{}' must be zero_to_end (t = 0 ... run_s, as Table 4.2 counts "
                                          "them) or after_each_step (the run_s / Ts_s samples after each step)", samples));
  const std::string pc_reference = e.text("pc_reference");
  if (pc_reference == "current") x.pc_reference = PredictiveReference::kCurrent;
  else if (pc_reference == "next") x.pc_reference = PredictiveReference::kNext;
  else throw InvalidParameter(fmt::format("experiment.pc_reference: '{}' must be current (z_ref,k in the augmented state "
                                          "(4.36), as printed) or next (z_ref,k+1)", pc_reference));
  const auto outs = e.pair("controlled_outputs");
  x.L = Eigen::MatrixXd::Zero(2, x.shape.r);
  for (int i = 0; i < 2; ++i) {
    if (outs[i] != std::floor(outs[i]) || outs[i] < 1 || outs[i] > x.shape.r)
      throw InvalidParameter(fmt::format("experiment.controlled_outputs[{}]", i), outs[i],
                             fmt::format("must be an output index in 1..{}", x.shape.r), "(4.22)");
    x.L(i, static_cast<int>(outs[i]) - 1) = 1;
  }
  x.rank_tolerance = e.number("rank_tolerance");
  require_hypotheses_at("experiment", controllers::check(controllers::MinLsParams{x.L, x.rank_tolerance}, x.shape));
  if (e.has("free_run")) {
    const Node f = e.child("free_run");
    f.allow({"start_s", "span_s"});
    x.free_run_start_s = f.number("start_s");
    x.free_run_span_s = f.number("span_s");
    require_non_negative("experiment.free_run.start_s", x.free_run_start_s, "Fig. 4.4a");
    require_positive("experiment.free_run.span_s", x.free_run_span_s, "Fig. 4.4a");
    if (!(x.free_run_start_s + x.free_run_span_s <= x.run_s))
      throw InvalidParameter("experiment.free_run.start_s", x.free_run_start_s,
                             fmt::format("start_s + span_s must be <= run_s = {}", x.run_s), "Fig. 4.4a");
  }

  const Node p = top.child("predictive");
  p.allow({"Q_cont", "R_cont", "solver", "tolerance"});
  controllers::PredictiveParams shared;
  shared.L = x.L;
  const double q = p.number("Q_cont"), r = p.number("R_cont");
  require_non_negative("predictive.Q_cont", q, "(4.29): Q = Q_cont I must be positive semi-definite");
  require_positive("predictive.R_cont", r, "(4.29): R = R_cont I must be positive definite");
  shared.Q_cont = q * Eigen::MatrixXd::Identity(2, 2);
  shared.R_cont = r * Eigen::MatrixXd::Identity(x.shape.m, x.shape.m);
  shared.u_min = Eigen::VectorXd::Zero(x.shape.m);                    // (4.50)
  shared.u_max = Eigen::VectorXd::Constant(x.shape.m, x.plant.Q_max);
  shared.fallback_u = Eigen::VectorXd::Zero(x.shape.m);               // pumps off: the tanks only drain
  shared.algorithm = read_solver(p, "solver");
  shared.tolerance = p.number("tolerance");
  require_positive("predictive.tolerance", shared.tolerance, "(4.40)");

  const Node list = top.child("controllers");
  if (!list.raw().IsSequence() || list.raw().size() == 0 || list.raw().size() > kMaxControllers)
    throw InvalidParameter(fmt::format("controllers: must be a list of 1 to {} controllers", kMaxControllers));
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.raw().size(); ++i) {
    auto c = read_controller(Node(list.raw()[i], fmt::format("controllers[{}]", i)), shared, x.shape);
    if (!names.insert(c.name).second)
      throw InvalidParameter(fmt::format("controllers[{}]: '{}' is listed twice (each controller at most once)", i,
                                         c.name));
    s.controllers.push_back(std::move(c));
  }
  if (top.has("thesis")) s.thesis = yaml_to_json(root["thesis"], "thesis");
  check_thesis_block(s.thesis, "thesis");
  return s;
}

nlohmann::json model_free_parameters(const ModelFreeScenario& s) {
  const ThreeTankExperiment& x = s.experiment;
  nlohmann::json c = nlohmann::json::array();   // one line each: the name, and nc for the predictive ones
  for (const auto& k : s.controllers)
    c.push_back(k.type == ControllerSpec::Type::kPredictive ? fmt::format("{} (nc={})", k.name, k.pc.nc) : k.name);
  nlohmann::json pred = nlohmann::json::object();
  for (const auto& k : s.controllers)
    if (k.type == ControllerSpec::Type::kPredictive) {
      pred = {{"Q_cont", k.pc.Q_cont(0, 0)}, {"R_cont", k.pc.R_cont(0, 0)}, {"solver", to_string(k.pc.algorithm)},
              {"tolerance", k.pc.tolerance}};
      break;
    }
  return {{"plant", {{"SA_m2", x.plant.SA}, {"Sn_m2", x.plant.Sn}, {"h_max_m", x.plant.h_max},
                     {"Q_max_m3_s", x.plant.Q_max}, {"gamma1", x.plant.gamma1}, {"gamma2", x.plant.gamma2},
                     {"gamma3", x.plant.gamma3}}},
          {"identification", {{"r", x.shape.r}, {"m", x.shape.m}, {"ny", x.shape.ny}, {"nu", x.shape.nu},
                              {"alpha", x.kalman.alpha}, {"beta", x.kalman.beta}, {"P0", x.kalman.p0},
                              {"zeta0", x.kalman.zeta0}}},
          {"experiment", {{"Ts_s", x.Ts}, {"training_s", x.training_s}, {"run_s", x.run_s},
                          {"training_reading", x.reading == TrainingReading::kEverySecond ? "every_second"
                                                                                           : "blocks_of_333s"},
                          {"samples", x.samples == RunSamples::kZeroToEnd ? "zero_to_end" : "after_each_step"},
                          {"pc_reference", x.pc_reference == PredictiveReference::kCurrent ? "current" : "next"},
                          {"rank_tolerance", x.rank_tolerance}}},
          {"predictive", pred},
          {"controllers", c}};
}

void require_predictive_work(const ModelFreeScenario& s) {
  double work = 0, largest = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    const double w = predictive_work(s, s.controllers[i]);
    work += w;
    if (w > largest) largest = w, at = i;
  }
  if (work > kMaxPredictiveWork)
    throw InvalidParameter(fmt::format("controllers[{}] (np = {}, nc = {}): the predictive controllers' work is about {:.2g} "
                                       "(per run step (m nc)^3 + np nc m r, m = r = 2, over experiment.run_s / Ts_s steps), "
                                       "above the limit {:.0e}: lower nc and np (4.29)", at, s.controllers[at].pc.np,
                                       s.controllers[at].pc.nc, work, kMaxPredictiveWork));
}

double predictive_work(const ModelFreeScenario& s, const ControllerSpec& c) {
  if (c.type != ControllerSpec::Type::kPredictive) return 0;
  constexpr double m = 2, r = 2;   // the three-tank system's pumps and controlled levels (4.52)-(4.53)
  const double nc = c.pc.nc, np = c.pc.np;
  return s.experiment.run_s / s.experiment.Ts * (std::pow(m * nc, 3) + np * nc * m * r);
}

double model_free_steps(const ModelFreeScenario& s) {
  return (s.experiment.training_s + s.experiment.run_s) / s.experiment.Ts;
}

}  // namespace smcv::analysis
