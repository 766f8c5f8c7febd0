#pragma once
// The Chapter 2 study's scenario (`kind: sliding_methods`, scenarios/sliding_methods.yaml): the campaign
// seed, the runs per method, the terminal families' exponent ranges ((2.138), (2.144)), and the super-twisting family (gains and plant class), whose Lyapunov
// condition is checked at load (exit 2 naming the margin when it fails). Unknown keys are errors.
#include <string>

#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/sliding_methods/method_checks.hpp"

namespace smcv::analysis {

struct SlidingMethodsScenario {
  std::string name, description;
  unsigned long long seed = 0;
  int runs = 0;
  SuperTwistingFamily super_twisting;
  TerminalFamilies terminal;
  LinearFamily linear;
  double relay_dt = 1e-5;
  EdwardsShtesselFamily edwards_shtessel;
  RobotFastTerminal robot_fast_terminal;
  ArbitraryOrderFamily arbitrary_order;
  MultiInputCmSmcFamily multi_input_cm_smc;
};

// The declaration of every key (docs/scenarios/sliding_methods.md is generated from it).
const schema::Section& sliding_methods_schema();

SlidingMethodsScenario load_sliding_methods_scenario(const std::string& path);

}  // namespace smcv::analysis
