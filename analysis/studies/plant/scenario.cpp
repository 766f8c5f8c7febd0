#include "analysis/studies/plant/scenario.hpp"

#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/scenario_file.hpp"
#include "analysis/common/yaml_node.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

namespace {

std::shared_ptr<const OwnedSection> build_schema() {
  using namespace schema;
  auto state = std::make_shared<Section>("a state x_i: its operating box, its start box and x_i' = f_i + g_i u", std::vector<Field>{
      text("name", "the state's symbol in the expressions (an identifier)"),
      text("unit", "its unit").optional("none"),
      text("meaning", "what it is").optional("none"),
      range("range", "", "the operating box: the bounds are certified on it, a run that leaves it verifies nothing", "(5.34)"),
      range("start", "", "the box of x_i(0)", "(5.28)").rule("within range"),
      text("f", "f_i(x, p) of (2.68), an expression of the states and parameters"),
      text("g", "g_i(x, p) of (2.68), an expression of the states and parameters")});
  auto parameter = std::make_shared<Section>("a parameter p_j known only by its box", std::vector<Field>{
      text("name", "the parameter's symbol in the expressions (an identifier)"),
      text("unit", "its unit").optional("none"),
      text("meaning", "what it is").optional("none"),
      range("range", "", "its uncertainty box", "(5.34)"),
      number("nominal", "", "its nominal value", "(5.34)").optional("the box's midpoint").rule("within range")});
  auto input = std::make_shared<Section>("the input u", std::vector<Field>{
      text("name", "the input's name in outputs"),
      text("unit", "its unit").optional("none"),
      number("limit", "", "|u| <= limit: a run whose controller asks for more verifies nothing", "input limit").above(0)});
  auto output = std::make_shared<Section>("the control variable y_r = h(x, p)", std::vector<Field>{
      text("name", "its name in outputs"),
      text("unit", "its unit (the unit y of the controller's keys)").optional("none"),
      text("h", "h(x, p) of (2.69), an expression of the states and parameters")});
  auto plant = std::make_shared<Section>("the plant x' = f(x, p) + g(x, p) u, y_r = h(x, p) (2.68)-(2.69)", std::vector<Field>{
      text("name", "the plant's name in outputs"),
      section_list("states", *state, 1, 32, "the states, in order"),
      section_list("parameters", *parameter, 1, 32, "the parameters").optional("none"),
      section("input", *input, "the input"),
      section("output", *output, "the output")});
  std::vector<Field> fields{section("plant", *plant, "the plant, its boxes and its dynamics")};
  auto parts = loop_sections("y_r", "y", fields);
  for (const auto& s : {state, parameter, input, output, plant}) parts.push_back(s);
  return owned_top_level("plant", "a plant written in the scenario file: its dynamics as expressions, under Algorithm 2 or 3",
                         std::move(fields), std::move(parts));
}

constexpr std::size_t kMaxPlantTerms = 2000;

const std::set<std::string> kFunctions = {"sin", "cos", "exp", "log", "sqrt"};

std::string identifier(const schema::Reader& c, std::set<std::string>& taken) {
  const std::string name = c.text("name");
  bool ok = !name.empty() && name.size() <= 32 && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (char ch : name) ok &= std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  if (!ok) c.fail("name", fmt::format("'{}': must be an identifier of at most 32 letters, digits and _ (it is a symbol of the "
                                      "expressions)", name));
  if (kFunctions.count(name)) c.fail("name", fmt::format("'{}': is a function of the expressions, not a symbol", name));
  if (!taken.insert(name).second) c.fail("name", fmt::format("'{}': names another state or parameter", name));
  return name;
}

plants::Expression expression(const schema::Reader& c, const std::string& key, const std::vector<std::string>& symbols) {
  const std::string text = c.text(key);
  try {
    return plants::Expression(text, symbols);
  } catch (const plants::ExpressionError& e) {
    std::string near;
    if (!e.symbol.empty()) {
      const std::string n = nearest_key(e.symbol, std::set<std::string>(symbols.begin(), symbols.end()));
      if (!n.empty()) near = fmt::format(", did you mean `{}`?", n);
    }
    throw InvalidParameter(fmt::format("{} = '{}': {}{}", c.at(key), text, e.what(), near));
  }
}

}  // namespace

const schema::Section& plant_file_schema() {
  static const std::shared_ptr<const OwnedSection> s = build_schema();
  return *s;
}

LoadedPlant load_plant_file(const std::string& path, bool allow_unsafe) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, "plant", plant_file_schema());
  auto plant = std::make_shared<plants::ExpressionPlant>();
  PlantScenario s;
  std::vector<std::string> symbols;
  struct Pending {
    std::string where_f, where_g;
  };
  {
    const auto c = top.child("plant");
    plant->name = c.text("name");
    std::set<std::string> taken;
    const auto states = c.items("states");
    for (const auto& st : states) {
      plants::Variable v;
      v.name = identifier(st, taken);
      v.unit = st.text_or("unit", ""), v.meaning = st.text_or("meaning", v.name);
      const Range r = st.range("range"), start = st.range("start");
      if (start[0] < r[0] || start[1] > r[1])
        throw InvalidParameter(fmt::format("{}: [{}, {}]: must lie within {} = [{}, {}] (the operating box, (5.146))", st.at("start"),
                                           start[0], start[1], st.at("range"), r[0], r[1]));
      v.lo = r[0], v.hi = r[1];
      plant->states.push_back(v);
      s.start.push_back({start[0], start[1]});
      symbols.push_back(v.name);
    }
    std::vector<schema::Reader> params;
    if (c.has("parameters")) params = c.items("parameters");
    for (const auto& pr : params) {
      plants::Variable v;
      v.name = identifier(pr, taken);
      v.unit = pr.text_or("unit", ""), v.meaning = pr.text_or("meaning", v.name);
      const Range r = pr.range("range");
      v.lo = r[0], v.hi = r[1];
      v.nominal = pr.number_or("nominal", 0.5 * (r[0] + r[1]));
      if (v.nominal < r[0] || v.nominal > r[1]) pr.fail("nominal", v.nominal, fmt::format("lie within range [{}, {}]", r[0], r[1]));
      plant->parameters.push_back(v);
      s.parameter_box.push_back({r[0], r[1]});
      symbols.push_back(v.name);
    }
    for (const auto& st : states) {
      plant->f_expr.push_back(expression(st, "f", symbols));
      plant->g_expr.push_back(expression(st, "g", symbols));
      st.done();
    }
    for (const auto& pr : params) pr.done();
    {
      const auto in = c.child("input");
      plant->input = {in.text("name"), in.text_or("unit", ""), "the input", -in.number("limit"), in.number("limit")};
      in.done();
    }
    {
      const auto out = c.child("output");
      plant->output = {out.text("name"), out.text_or("unit", ""), "the control variable"};
      plant->h_expr = expression(out, "h", symbols);
      out.done();
    }
    // The work of one evaluation of the plant bounds the work of the bracket (supremum_bracket's box budget).
    std::size_t terms = plant->h_expr.size();
    for (std::size_t i = 0; i < states.size(); ++i) terms += plant->f_expr[i].size() + plant->g_expr[i].size();
    if (terms > kMaxPlantTerms)
      throw InvalidParameter(fmt::format("{}: the expressions hold {} terms, at most {} (each bound evaluates them on up to 100000 "
                                         "boxes)", c.at("states"), terms, kMaxPlantTerms));
    // Every division, sqrt and log defined on the operating box x the parameter box.
    std::vector<numerics::Interval> box;
    for (const auto& v : plant->states) box.emplace_back(v.lo, v.hi);
    for (const auto& v : plant->parameters) box.emplace_back(v.lo, v.hi);
    auto domain = [&](const plants::Expression& e, const std::string& where) {
      try {
        e.check_domain<numerics::Interval>(box);
      } catch (const plants::ExpressionError& err) {
        throw InvalidParameter(fmt::format("{} = '{}': {} (the expressions must be defined and smooth on the whole box)", where,
                                           e.text(), err.what()));
      }
    };
    for (std::size_t i = 0; i < states.size(); ++i) {
      domain(plant->f_expr[i], states[i].at("f"));
      domain(plant->g_expr[i], states[i].at("g"));
    }
    domain(plant->h_expr, c.child("output").at("h"));
    c.done();
  }
  read_loop_sections(top, s);
  top.done();
  auto model = std::make_shared<const PlantModel>(plant_model(plant));
  certify_plant(*model, s, path, allow_unsafe);
  return {model, std::move(s)};
}

}  // namespace smcv::analysis
