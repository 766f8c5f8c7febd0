#include "analysis/studies/plant/study.hpp"

#include "analysis/studies/plant/scenario.hpp"

namespace smcv::analysis {

Study plant_file_study() {
  const std::shared_ptr<const schema::Section> schema(std::shared_ptr<const schema::Section>{}, &plant_file_schema());
  Study st = plant_study("plant", "a plant written in the scenario file: its dynamics as expressions, under Algorithm 2 or 3", schema,
                         load_plant_file);
  st.builtin_scenarios = {"plant_crane.yaml"};
  return st;
}

}  // namespace smcv::analysis
