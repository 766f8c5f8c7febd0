#pragma once
#include <string>

#include "analysis/common/monitor.hpp"
#include "analysis/common/study.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"

namespace smcv::analysis {

// Section 5.1.2: the relative-degree-two SISO family under Algorithm 2 or 3 (bounds, simulate, verify,
// falsify, reach, report).
Study siso_csmc_study();

// `reach` on a channel: the horizon (--steps or reach.steps) and the memory the pavings may take
// checked, the reach run, its JSON (`kind`, `assumptions_hold`) and lines; exit 0 proved, 1 not, 2 when
// the assumptions fail, 130 when interrupted.
int reach_command(const SisoScenario& s, const Tolerance& constraint, bool assumptions_hold, const ReachArgs& o, const std::string& kind);

}  // namespace smcv::analysis
