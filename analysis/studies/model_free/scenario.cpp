#include "analysis/studies/model_free/scenario.hpp"

#include <cmath>
#include <set>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/thesis_reference.hpp"
#include "controllers/model_free/min_ls.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

using namespace schema;

std::vector<Field> identifier_fields() {
  return {integer("ny", 1, 100, "past outputs in the regressor p", "(4.5)"),
          integer("nu", 1, 100, "past inputs in the regressor p", "(4.5)"),
          number("alpha", "", "the weights' random-walk variance alpha I", "(4.17)").at_least(0),
          number("beta", "", "the output noise variance beta I", "(4.17)").above(0),
          number("P0", "", "the initial covariance P0 = p0 I, positive definite", "(4.14)").above(0),
          number("zeta0", "", "every initial weight", "(4.10)")};
}

std::vector<Field> qp_fields() {
  return {number("Q_cont", "", "the tracking weight Q = Q_cont I (positive semi-definite)", "(4.29)").at_least(0),
          number("R_cont", "", "the input weight R = R_cont I (positive definite)", "(4.29)").above(0),
          choice("solver", {"quickqp", "bleic", "denseaul", "denseipm", "active_set"}, "ALGLIB minqp's algorithm for the QP, or active_set: the suite's primal active-set method (box constraints only)", "(4.40)"),
          number("tolerance", "", "the QP solver's stopping tolerance", "(4.40)").above(0)};
}

Field horizon_field(const char* key, const char* meaning) { return integer(key, 1, 10000, meaning, "(4.29)"); }

namespace {

// At most this many controllers per scenario (each is one closed-loop experiment).
constexpr std::size_t kMaxControllers = 64;

const Section& constraint_section() {
  static const Section s{"the soft output constraint F y <= f_max with slack weight W = w I (Appendix B)", {
      integer("output", 1, 3, "the constrained level h_i", "(4.55)"),
      number("max_m", "m", "its bound", "(4.55)"),
      number("slack_weight", "", "the slack's weight w", "(B.4)").at_least(0)}};
  return s;
}

const Section& polytope_section() {
  static const Section s{"a hard input constraint a u_k <= b at every step of the control horizon, the polytope (4.35)", {
      numbers("a", 1, 8, "", "the row a, one weight per input (m of them)", "(4.35)"),
      number("b_m3_s", "m^3/s", "its bound b on a u, in the inputs' unit", "(4.35)")}};
  return s;
}

const Section& controller_section() {
  static const Section s{"one controller of the comparison", {
      choice("type", {"min-LS", "PC"}, "min-LS (4.28) or the predictive controller (4.40)", "Section 4.1"),
      horizon_field("np", "prediction horizon").when({"PC"}),
      horizon_field("nc", "control horizon").when({"PC"}),
      section("constraint", constraint_section(), "a soft output constraint").optional("none").when({"PC"}),
      section("input_polytope", polytope_section(), "a hard input polytope").optional("none").when({"PC"}),
      choice("solver", {"quickqp", "bleic", "denseaul", "denseipm", "active_set"},
             "this controller's QP solver (a constraint or polytope needs bleic, denseaul or denseipm)", "(4.40)")
          .optional("predictive.solver")
          .when({"PC"})},
      "type", {"each controller at most once"}};
  return s;
}

ControllerSpec read_controller(const Reader& n, const controllers::PredictiveParams& shared,
                               const plants::NarxShape& shape) {
  ControllerSpec c;
  if (n.text("type") == "min-LS") {
    n.done();
    c.type = ControllerSpec::Type::kMinLs;
    c.name = "min-LS";
    return c;
  }
  c.type = ControllerSpec::Type::kPredictive;
  c.pc = shared;
  c.pc.np = static_cast<int>(n.integer("np"));
  c.pc.nc = static_cast<int>(n.integer("nc"));
  if (n.has("solver")) c.pc.algorithm = *controllers::qp_algorithm_named(n.text("solver"));
  c.name = fmt::format("PC np={}", c.pc.np);
  if (n.has("constraint")) {
    const Reader k = n.child("constraint");
    const int out = static_cast<int>(k.integer("output"));
    if (out > shape.r) k.fail("output", out, fmt::format("be <= r = {}", shape.r));
    c.pc.F = Eigen::MatrixXd::Zero(1, shape.r);
    c.pc.F(0, out - 1) = 1;
    c.pc.f_max = Eigen::VectorXd::Constant(1, k.number("max_m"));
    c.pc.slack_weight = k.number("slack_weight");
    k.done();
    c.name += fmt::format(" h{}<={:g} w={:g}", out, c.pc.f_max(0), c.pc.slack_weight);
  }
  if (n.has("input_polytope")) {   // A_c = I_nc (x) a, b_c = b 1 (4.35)
    const Reader k = n.child("input_polytope");
    const auto a = k.numbers("a");
    if (static_cast<int>(a.size()) != shape.m)
      k.fail("a", static_cast<double>(a.size()), fmt::format("have m = {} entries, one per input", shape.m));
    c.polytope_a = Eigen::Map<const Eigen::RowVectorXd>(a.data(), static_cast<long>(a.size()));
    c.polytope_b = k.number("b_m3_s");
    k.done();
    const int nc = c.pc.nc, m = shape.m;
    c.pc.A_c = Eigen::MatrixXd::Zero(nc, static_cast<long>(nc) * m);
    for (int j = 0; j < nc; ++j) c.pc.A_c.block(j, static_cast<long>(j) * m, 1, m) = c.polytope_a;
    c.pc.b_c = Eigen::VectorXd::Constant(nc, c.polytope_b);
    std::string row;
    for (int i = 0; i < m; ++i) row += fmt::format("{}{:g} u{}", i == 0 ? "" : " + ", a[static_cast<std::size_t>(i)], i + 1);
    c.name += fmt::format(" {} <= {:g}", row, c.polytope_b);
  }
  n.done();
  require_hypotheses_at(n.path(), controllers::check(c.pc, shape));
  return c;
}

}  // namespace

const schema::Section& model_free_schema() {
  static const Section plant{"the three-tank system of Table 4.1", {
      number("SA_m2", "m^2", "cross-section of each tank", "Table 4.1").above(0),
      number("Sn_m2", "m^2", "cross-section of the connecting pipes", "Table 4.1").above(0),
      number("h_max_m", "m", "height of the tanks", "Table 4.1").above(0),
      number("Q_max_m3_s", "m^3/s", "the pumps' largest flow: each inflow is clamped to [0, Q_max]", "Table 4.1, (4.50)").above(0),
      number("gamma1", "", "outflow coefficient of pipe 1", "Table 4.1").above(0),
      number("gamma2", "", "outflow coefficient of pipe 2", "Table 4.1").above(0),
      number("gamma3", "", "outflow coefficient of pipe 3", "Table 4.1").above(0)}};
  static const Section identification = [] {
    Section s{"the local model's regressor and the Kalman identifier's weights", {
        integer("r", 3, 3, "outputs of the local model: the three levels", "(4.43)-(4.45)"),
        integer("m", 2, 2, "inputs of the local model: the two pumps", "(4.43)-(4.45)")}};
    for (auto& f : identifier_fields()) s.fields.push_back(std::move(f));
    return s;
  }();
  static const Section free_run{"the free run of Fig. 4.4a (the identified model alone)", {
      number("start_s", "s", "its start", "Fig. 4.4a").at_least(0).rule("start_s + span_s <= run_s"),
      number("span_s", "s", "its length", "Fig. 4.4a").above(0)}};
  static const Section experiment{"the experiment's timing and the choices the thesis leaves open", {
      number("Ts_s", "s", "sampling time", "(4.5)").above(0).rule("<= run_s"),
      number("training_s", "s", "length of the training before the run", "(4.51)").at_least(0),
      choice("training_reading", {"every_second", "blocks_of_333s"}, "the two readings of the training input (4.51)", "(4.51)"),
      number("run_s", "s", "length of the controlled run", "(4.52)-(4.53)").above(0),
      choice("samples", {"zero_to_end", "after_each_step"},
             "the samples the means run over: t = 0 ... run_s (as Table 4.2 counts them) or the run_s / Ts_s after each step",
             "Table 4.2"),
      choice("pc_reference", {"current", "next"}, "z_ref,k in the augmented state (as printed) or z_ref,k+1", "(4.36)"),
      numbers("controlled_outputs", 2, 2, "", "the two levels the controllers track (indices 1..r)", "(4.22)")
          .at_least(1).of("first, second"),
      number("rank_tolerance", "", "min-LS's rank tolerance (the thesis gives none)", "(4.28)").at_least(0),
      section("free_run", free_run, "the free run").optional("none")}};
  static const Section predictive = [] {
    Section s{"the predictive controllers' shared weights, solver and input limit", qp_fields()};
    s.fields.push_back(number("u_max_m3_s", "m^3/s", "the controller's input limit u in [0, u_max] (the pumps clamp at "
                              "plant.Q_max_m3_s)", "(4.50)").above(0).optional("plant.Q_max_m3_s"));
    return s;
  }();
  static const Section top = top_level("model_free", "Chapter 4, Section 4.1: the model-free predictive controller "
                                       "and min-LS on the online-identified local model of the three-tank system", {
      section("plant", plant, "the plant (Table 4.1)"),
      section("identification", identification, "the identifier (4.5)-(4.17)"),
      section("experiment", experiment, "the experiment (4.51)-(4.53)"),
      section("predictive", predictive, "the predictive controllers (4.29)-(4.40)"),
      section_list("controllers", controller_section(), 1, kMaxControllers, "the controllers compared"),
      free("thesis", "the thesis's printed values, shown beside the suite's").optional("none")});
  return top;
}

ModelFreeScenario load_model_free_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const Reader top = open_scenario(root, path, "model_free", model_free_schema());
  ModelFreeScenario s;
  s.name = top.text("name");
  s.description = top.text_or("description", "");
  ThreeTankExperiment& x = s.experiment;

  const Reader plant = top.child("plant");
  x.plant = {plant.number("SA_m2"),  plant.number("Sn_m2"),  plant.number("h_max_m"), plant.number("Q_max_m3_s"),
             plant.number("gamma1"), plant.number("gamma2"), plant.number("gamma3")};
  plant.done();
  require_hypotheses_at("plant", plants::check(x.plant));

  const Reader id = top.child("identification");
  x.shape = {static_cast<int>(id.integer("r")), static_cast<int>(id.integer("m")), static_cast<int>(id.integer("ny")),
             static_cast<int>(id.integer("nu"))};
  require_hypotheses_at("identification", plants::check(x.shape));
  x.kalman = {id.number("alpha"), id.number("beta"), id.number("P0"), id.number("zeta0")};
  id.done();
  require_hypotheses_at("identification", estimators::check(x.kalman));

  const Reader e = top.child("experiment");
  x.Ts = e.number("Ts_s");
  x.training_s = e.number("training_s");
  x.run_s = e.number("run_s");
  if (!(x.Ts <= x.run_s))   // the means of e^2 and u^2 need at least one sample of the run
    e.fail("Ts_s", x.Ts, fmt::format("be <= experiment.run_s = {} s (one sample at least)", x.run_s), "(4.5), (4.52)-(4.53)");
  x.reading = e.text("training_reading") == "every_second" ? TrainingReading::kEverySecond : TrainingReading::kBlocksOf333s;
  x.samples = e.text("samples") == "zero_to_end" ? RunSamples::kZeroToEnd : RunSamples::kAfterEachStep;
  x.pc_reference = e.text("pc_reference") == "current" ? PredictiveReference::kCurrent : PredictiveReference::kNext;
  const auto outs = e.pair("controlled_outputs");
  x.L = Eigen::MatrixXd::Zero(2, x.shape.r);
  for (int i = 0; i < 2; ++i) {
    if (outs[i] != std::floor(outs[i]) || outs[i] > x.shape.r)
      e.fail("controlled_outputs", outs[i], fmt::format("list output indices in 1..{} (entry {})", x.shape.r, i));
    x.L(i, static_cast<int>(outs[i]) - 1) = 1;
  }
  x.rank_tolerance = e.number("rank_tolerance");
  require_hypotheses_at("experiment", controllers::check(controllers::MinLsParams{x.L, x.rank_tolerance}, x.shape));
  if (e.has("free_run")) {
    const Reader f = e.child("free_run");
    x.free_run_start_s = f.number("start_s");
    x.free_run_span_s = f.number("span_s");
    if (!(x.free_run_start_s + x.free_run_span_s <= x.run_s))
      f.fail("start_s", x.free_run_start_s, fmt::format("satisfy start_s + span_s <= run_s = {} s", x.run_s));
    f.done();
  }
  e.done();

  const Reader p = top.child("predictive");
  controllers::PredictiveParams shared;
  shared.L = x.L;
  shared.Q_cont = p.number("Q_cont") * Eigen::MatrixXd::Identity(2, 2);
  shared.R_cont = p.number("R_cont") * Eigen::MatrixXd::Identity(x.shape.m, x.shape.m);
  shared.u_min = Eigen::VectorXd::Zero(x.shape.m);                    // (4.50)
  shared.u_max = Eigen::VectorXd::Constant(x.shape.m, p.number_or("u_max_m3_s", x.plant.Q_max));
  shared.fallback_u = Eigen::VectorXd::Zero(x.shape.m);               // pumps off: the tanks only drain
  shared.algorithm = *controllers::qp_algorithm_named(p.text("solver"));
  shared.tolerance = p.number("tolerance");
  p.done();

  std::set<std::string> names;
  for (const Reader& c : top.items("controllers")) {
    auto spec = read_controller(c, shared, x.shape);
    if (!names.insert(spec.name).second)
      throw InvalidParameter(fmt::format("{}: '{}' is listed twice (each controller at most once)", c.path(), spec.name));
    s.controllers.push_back(std::move(spec));
  }
  s.thesis = top.free("thesis");
  check_thesis_block(s.thesis, "thesis");
  top.done();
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
              {"tolerance", k.pc.tolerance}, {"u_max_m3_s", k.pc.u_max(0)}};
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

nlohmann::json model_free_row_parameters(const ModelFreeScenario& s, const ControllerSpec& c) {
  nlohmann::json p = model_free_parameters(s);
  p.erase("controllers");
  if (c.type == ControllerSpec::Type::kMinLs) {
    p.erase("predictive");
    p["controller"] = "min-LS";
    return p;
  }
  p["controller"] = {{"np", c.pc.np}, {"nc", c.pc.nc}};
  if (c.pc.F.rows() > 0) {
    int output = 0;
    c.pc.F.row(0).maxCoeff(&output);
    p["controller"]["constraint"] = {{"output", output + 1}, {"max_m", c.pc.f_max(0)}, {"slack_weight", c.pc.slack_weight}};
  }
  if (c.polytope_a.size() > 0)
    p["controller"]["input_polytope"] = {{"a", std::vector<double>(c.polytope_a.data(), c.polytope_a.data() + c.polytope_a.size())},
                                         {"b_m3_s", c.polytope_b}};
  return p;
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
