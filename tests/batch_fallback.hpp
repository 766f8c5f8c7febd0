#pragma once
// The batched tests on a machine without AVX2: instead of a skip (which passes silently), they check the
// path such a machine takes: the batched engine refused with its reason, a campaign run by the scalar
// engine and named so in its summary.
#include <gtest/gtest.h>

#include "analysis/studies/constrained_smc/batched_simulation.hpp"
#include "analysis/studies/constrained_smc/campaign.hpp"
#include "core/errors.hpp"

namespace smcv_test {

// True (and the fallback checked) when this machine runs no batched kernel; false otherwise.
inline bool checked_scalar_fallback(const smcv::analysis::Scenario& robot_task) {
  if (!smcv::analysis::available_batch_isas().empty()) return false;
  EXPECT_FALSE(smcv::analysis::batch_supports(robot_task));
  EXPECT_THROW(smcv::analysis::require_batch_support(robot_task), smcv::core::InvalidParameter);
  smcv::analysis::Scenario s = robot_task;
  s.run_to_tf = false;
  smcv::analysis::CampaignOptions o;
  o.runs = 2, o.threads = 1, o.seed = 1, o.progress = false;
  EXPECT_EQ(smcv::analysis::run_campaign(s, o)["engine"], "scalar");
  return true;
}

}  // namespace smcv_test
