#include "analysis/plant_study/plant_scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using core::InvalidParameter;

std::vector<std::shared_ptr<schema::Section>> loop_sections(const std::string& output, const std::string& y,
                                                           std::vector<schema::Field>& fields) {
  using namespace schema;
  auto controller = std::make_shared<Section>(
      fmt::format("the constrained SMC of Algorithms 2-3 on y_r = {} [{}], Table 5.3 names (unit y = {})", output, y, y),
      channel_controller_fields(), "",
      std::vector<std::string>{"mu_c1, mu_c2 >= mu_r (Theorem 12)", "Gamma_m <= Gamma_M (5.34)",
                               "Psi_M, Gamma_m, Gamma_M cover the certified bracket on the operating box (5.34)"});
  auto constraints = std::make_shared<Section>("the velocity bound l(er) = min(a_c er^2 + b_c, c_c) on y_r'", channel_constraint_fields());
  auto reference = std::make_shared<Section>("the set point", std::vector<Field>{
      number("w", y, fmt::format("the set point of {}", output), "(5.30)")});
  auto simulation = std::make_shared<Section>("the sampled-data loop: the input held over dt, the plant integrated by RK4",
                                              std::vector<Field>{
      number("dt", "s", "sampling time", "sampled-data loop").above(0),
      integer("steps", 1, 100000000, "sampling steps of the horizon", "simulation")});
  auto campaign = std::make_shared<Section>("the campaign", std::vector<Field>{
      integer("seed", 0, 4294967295LL, "the campaign's seed (--seed overrides it)", "campaign")});
  auto relay = std::make_shared<Section>(
      "the relay of Section 2.1.2 on the relative-degree form, instead of controller and constraints", std::vector<Field>{
      number("lambda", "1/s", "the sliding variable sigma = e' + lambda e, e = y_r - w", "(2.77)").above(0),
      number("mu", "y/s^2", "the reachability rate: sgn(sigma) sigma' <= -mu / sqrt2", "(2.82)").above(0)});
  fields.push_back(section("controller", *controller, "Algorithms 2-3").optional("none: the relay"));
  fields.push_back(section("constraints", *constraints, "the bound (5.151)").optional("none: the relay"));
  fields.push_back(section("relay", *relay, "the relay (2.89)-(2.91) instead of Algorithms 2-3").optional("none: Algorithms 2-3"));
  fields.push_back(section("reference", *reference, "the set point (5.30)"));
  fields.push_back(section("simulation", *simulation, "the loop"));
  fields.push_back(section("campaign", *campaign, "the campaign"));
  auto reach = std::make_shared<Section>(
      "the interval reachability of the output channel between samples under the held input, Algorithms 2-3 only", reach_fields());
  fields.push_back(section("reach", *reach, "the reachability").optional("none: reach needs it"));
  return {controller, constraints, relay, reference, simulation, campaign, reach};
}

std::shared_ptr<const OwnedSection> owned_top_level(const std::string& kind, const std::string& title, std::vector<schema::Field> fields,
                                                    std::vector<std::shared_ptr<schema::Section>> parts) {
  auto top = std::make_shared<OwnedSection>(schema::top_level(kind, title, std::move(fields)));
  top->parts = std::move(parts);
  return top;
}

std::shared_ptr<const schema::Section> plant_schema(const PlantModel& m, const std::string& kind, const std::string& title) {
  using namespace schema;
  std::vector<Field> fields;
  auto parts = loop_sections(m.output.name, m.output.unit.empty() ? "y" : m.output.unit, fields);
  auto initial = std::make_shared<Section>("the box of initial states (inside the operating box)", std::vector<Field>{});
  for (const auto& s : m.states)
    initial->fields.push_back(range(s.name, s.unit, fmt::format("{} at t = 0", s.meaning), "(5.28)")
                                  .rule(fmt::format("within the operating box [{}, {}]", s.lo, s.hi)));
  auto parameters = std::make_shared<Section>("the parameters' uncertainty box (narrows the plant's declared one)",
                                              std::vector<Field>{});
  for (const auto& p : m.parameters)
    parameters->fields.push_back(range(p.name, p.unit, p.meaning, "(5.34)")
                                     .optional(fmt::format("[{}, {}]", p.lo, p.hi))
                                     .rule(fmt::format("within [{}, {}]", p.lo, p.hi)));
  fields.push_back(section("initial", *initial, "the initial box"));
  fields.push_back(section("parameters", *parameters, "the parameter box").optional("the plant's declared box"));
  parts.push_back(initial), parts.push_back(parameters);
  return owned_top_level(kind, title, std::move(fields), std::move(parts));
}

namespace {

std::array<double, 2> inside(const schema::Reader& c, const plants::Variable& v) {
  const Range r = c.range(v.name);
  if (r[0] < v.lo || r[1] > v.hi)
    throw InvalidParameter(fmt::format("{}: [{}, {}] {}: must lie within [{}, {}] {} (the plant's declared box, (5.34))", c.at(v.name),
                                       r[0], r[1], v.unit, v.lo, v.hi, v.unit));
  return {r[0], r[1]};
}

}  // namespace

void read_loop_sections(const schema::Reader& top, PlantScenario& s) {
  SisoScenario& l = s.loop;
  l.name = top.text("name");
  l.description = top.text_or("description", "");
  const bool relay = top.has("relay"), csmc = top.has("controller") || top.has("constraints");
  if (relay == csmc)
    throw InvalidParameter(fmt::format("{}: the law: give either controller and constraints (Algorithms 2-3, Section 5.1.3) or relay "
                                       "((2.89)-(2.91)), not {}", top.path(), relay ? "both" : "neither"));
  if (csmc && !(top.has("controller") && top.has("constraints")))
    throw InvalidParameter(fmt::format("{}: {}: Algorithms 2-3 need both controller and constraints (Section 5.1.3, (5.151))",
                                       top.path(), top.has("controller") ? "constraints is missing" : "controller is missing"));
  if (relay) {
    const auto c = top.child("relay");
    s.relay = RelaySettings{c.number("lambda"), c.number("mu")};
    c.done();
  } else {
    read_channel_law(top.child("controller"), top.child("constraints"), l);
  }
  {
    const auto c = top.child("reference");
    s.w = c.number("w");
    c.done();
  }
  {
    const auto c = top.child("simulation");
    l.dt = c.number("dt");
    l.steps = c.integer("steps");
    c.done();
  }
  {
    const auto c = top.child("campaign");
    l.seed = static_cast<unsigned long long>(c.integer("seed"));
    c.done();
  }
  if (top.has("reach")) {
    if (relay) top.fail("reach", "applies to Algorithms 2-3 (the constraint (5.31)-(5.32)); the scenario gives the relay");
    read_reach(top.child("reach"), l);
  }
  l.held_input = true;
  l.hold_steps = 1;
}

void certify_plant(const PlantModel& m, PlantScenario& s, const std::string& path, bool allow_unsafe) {
  SisoScenario& l = s.loop;
  BoxRanges operating;
  for (const auto& v : m.states) operating.push_back({v.lo, v.hi});
  s.bracket = plant_bracket(m, operating, s.parameter_box, l.seed);
  // L_g h vanishes identically where the relative degree is two; its enclosure is then the exact zero
  // widened by the interval type's underflow rule (numerics/interval.hpp: one ulp around results below
  // 2^-960), so "zero" is a certified bound at that scale.
  constexpr double kZeroEnclosure = 0x1p-960;
  if (!(s.bracket.lg_h.certified <= kZeroEnclosure))
    throw InvalidParameter(fmt::format("{}: the relative degree two of y_r = {} is not certified on the operating box: sup |L_g h| "
                                       "<= {:.6g} (attained {:.6g}); (5.33) needs L_g h = 0 (2.68)-(2.75)",
                                       path, m.output.name, s.bracket.lg_h.certified, s.bracket.lg_h.attained));
  l.plant = s.bracket.certified();
  if (!(l.plant.Gamma_m > 0))
    throw InvalidParameter(fmt::format("{}: Gamma = L_g L_f h is not certified positive on the operating box: inf Gamma >= {:.6g} "
                                       "(attained {:.6g}); (5.34) needs 0 < Gamma_m",
                                       path, l.plant.Gamma_m, -s.bracket.gamma_min.attained));
  l.initial = initial_enclosure(m, s.w, s.start, s.parameter_box);
  if (s.relay) return;   // the relay's own bounds: plant_relay.hpp
  if (!allow_unsafe)
    for (const auto& h : plant_hypotheses(l))
      if (!h.holds)
        throw InvalidParameter(fmt::format("{}: {} ({}): the plant's certified bracket on the operating box; --allow-unsafe runs it "
                                           "anyway, as a variant the claims do not cover", path, h.detail, h.equation));
}

PlantScenario load_plant_scenario(const PlantModel& m, const std::string& kind, const schema::Section& top_section,
                                  const std::string& path, bool allow_unsafe) {
  const YAML::Node root = load_yaml_file(path);
  const schema::Reader top = schema::open_scenario(root, path, kind, top_section);
  PlantScenario s;
  read_loop_sections(top, s);
  {
    const auto c = top.child("initial");
    for (const auto& v : m.states) s.start.push_back(inside(c, v));
    c.done();
  }
  if (top.has("parameters")) {
    const auto c = top.child("parameters");
    for (const auto& v : m.parameters) s.parameter_box.push_back(c.has(v.name) ? inside(c, v) : std::array<double, 2>{v.lo, v.hi});
    c.done();
  } else {
    for (const auto& v : m.parameters) s.parameter_box.push_back({v.lo, v.hi});
  }
  top.done();
  certify_plant(m, s, path, allow_unsafe);
  return s;
}

}  // namespace smcv::analysis
