#include "analysis/studies/registry.hpp"

#include "analysis/studies/cm_smc/study.hpp"
#include "analysis/studies/constrained_smc/study.hpp"
#include "analysis/studies/cstr_filters/study.hpp"
#include "analysis/studies/hrc_safety/study.hpp"
#include "analysis/studies/incremona/study.hpp"
#include "analysis/studies/model_free/study.hpp"
#include "analysis/studies/plant/study.hpp"
#include "analysis/studies/siso_csmc/study.hpp"
#include "analysis/studies/sliding_methods/study.hpp"
#include "analysis/studies/sliding_observers/study.hpp"

namespace smcv::analysis {

const Registry& builtin_registry() {
  static const Registry all({
      constrained_smc_study(),   // Section 5.1
      hrc_safety_study(),        // Section 5.2
      cstr_filters_study(),      // Chapter 3
      model_free_study(),        // Chapter 4, Section 4.1
      cm_smc_study(),            // Chapter 4, Section 4.2
      sliding_methods_study(),   // Chapter 2
      sliding_observers_study(), // Chapter 2, Section 2.2
      incremona_study(),         // Section 5.1.1
      siso_csmc_study(),         // Section 5.1.2, falsification and reachability
      plant_file_study(),        // a plant written in the scenario file (Section 5.1 on it)
  });
  return all;
}

}  // namespace smcv::analysis
