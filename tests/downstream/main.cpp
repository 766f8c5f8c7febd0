// Uses the installed libraries as a downstream project would: reads a scenario, computes
// Theorem 14's bounds and runs Algorithm 3 for one step. Exit 0 when the hypotheses hold.
#include <cstdio>

#include "analysis/studies/constrained_smc/robot_bounds.hpp"
#include "analysis/studies/constrained_smc/scenario.hpp"
#include "controllers/constrained_smc/csmc.hpp"
#include "core/records.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: downstream SCENARIO\n");
    return 2;
  }
  const auto s = smcv::analysis::load_scenario(argv[1]);
  const auto b = smcv::analysis::compute_bounds(s);
  smcv::controllers::Csmc csmc(s.joints[0]);
  std::printf("%s: er_M = %.6g rad, tf = %.6g s, %zu hypotheses\n", s.name.c_str(),
              b.segments[0].joints[0].er_M.value, b.segments[0].joints[0].tf.value, b.hypotheses.size());
  return smcv::core::all_hold(b.hypotheses) ? 0 : 1;
}
