#pragma once
// A scenario of a user's plant (`kind:` the user's study): Algorithm 2 or 3 with its parameters, the
// velocity bound (5.151), the set point w, the box of initial states, the parameters' box (the plant's
// declared one unless narrowed), the sampled loop and the campaign. Reading it computes the certified
// bracket of (5.34) over the operating box (plant_bounds.hpp), so every check before work is made.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/plant_study/plant_bounds.hpp"
#include "analysis/plant_study/plant_model.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"

namespace smcv::analysis {

// The relay of Section 2.1.2 instead of Algorithms 2-3: sigma = e' + lambda e (2.77), the rate mu of (2.82).
struct RelaySettings {
  double lambda = 0, mu = 0;
};

struct PlantScenario {
  SisoScenario loop;                         // the law, the bound, dt, horizon, seed; `plant` is the certified
                                             // bracket and `initial` the enclosure of (er, y') over the start box
  double w = 0;                              // the set point of y_r (5.30)
  std::vector<std::array<double, 2>> start;  // box of x(0), one range per state
  std::vector<std::array<double, 2>> parameter_box;
  PlantBracket bracket;                      // (5.34) on the operating box x the parameter box
  std::optional<RelaySettings> relay;        // the law: the relay, else Algorithm 2 or 3 (loop.params)
};

// A schema that owns the sections its fields point to.
struct OwnedSection : schema::Section {
  explicit OwnedSection(schema::Section s) : schema::Section(std::move(s)) {}
  std::vector<std::shared_ptr<schema::Section>> parts;
};

// The sections every plant scenario has (controller, constraints, reference, simulation, campaign,
// reach), appended to `fields`; the returned sections must outlive them.
std::vector<std::shared_ptr<schema::Section>> loop_sections(const std::string& output, const std::string& y_unit,
                                                           std::vector<schema::Field>& fields);
std::shared_ptr<const OwnedSection> owned_top_level(const std::string& kind, const std::string& title, std::vector<schema::Field> fields,
                                                    std::vector<std::shared_ptr<schema::Section>> parts);

// The scenario keys of `m`'s study, declared once (the state and parameter names are keys).
std::shared_ptr<const schema::Section> plant_schema(const PlantModel& m, const std::string& kind, const std::string& title);

// Throws core::InvalidParameter naming the key, value, rule and equation: also when the relative
// degree two is not certified on the operating box (sup |L_g h| > 0 or inf Gamma <= 0), when the
// start box leaves the operating box, or when the law's (5.34) does not cover the certified bracket
// (without allow_unsafe).
PlantScenario load_plant_scenario(const PlantModel& m, const std::string& kind, const schema::Section& top,
                                  const std::string& path, bool allow_unsafe = false);

// The parts load_plant_scenario is made of: the loop's sections of the file, then (with s.start and
// s.parameter_box set) the bracket and every check of the plant named above.
void read_loop_sections(const schema::Reader& top, PlantScenario& s);
void certify_plant(const PlantModel& m, PlantScenario& s, const std::string& path, bool allow_unsafe);

}  // namespace smcv::analysis
