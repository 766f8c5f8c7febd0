#include "analysis/common/study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/common/mpi_session.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

void require_steps(const std::string& fields, double steps, long long max_steps) {
  if (!(steps <= static_cast<double>(max_steps)))
    throw core::InvalidParameter(fmt::format("{}: {:.4g} sampling steps per simulated run exceed the limit {} "
                                             "(raise it with --max-steps)", fields, steps, max_steps));
}

void require_in_memory_campaign(const VerifyArgs& o, const std::string& kind, const char* what) {
  if (mpi_size() > 1)
    throw core::InvalidParameter(fmt::format("kind: '{}' runs its campaigns in memory: run it without mpirun", kind));
  if (!o.campaign.out_dir.empty() || o.campaign.shard_count != 1 || o.campaign.resume || o.campaign.force)
    throw core::InvalidParameter(fmt::format("kind: '{}' runs its campaigns in memory: --out, --shard, --resume and "
                                             "--force do not apply", kind));
  if (o.campaign.runs < 1 || o.campaign.runs > 10000)
    throw core::InvalidParameter("--runs", o.campaign.runs, "must be in [1, 10000]", what);
}

int falsify_budget(const FalsifyArgs& o) {
  if (!o.budget || *o.budget < 1 || *o.budget > kMaxFalsifyBudget)
    throw core::InvalidParameter("--budget", o.budget.value_or(0), fmt::format("must be in [1, {}]", kMaxFalsifyBudget),
                                 "simulations of the search");
  return *o.budget;
}

std::vector<std::string> Study::subcommands() const {
  std::vector<std::string> out;
  for (const auto& [name, has] : {std::pair{"bounds", bool(bounds)}, std::pair{"simulate", bool(simulate)},
                                  std::pair{"verify", bool(verify)}, std::pair{"tune", bool(tune)},
                                  std::pair{"compare", bool(compare)}, std::pair{"falsify", bool(falsify)},
                                  std::pair{"reach", bool(reach)}, std::pair{"design", bool(design)},
                                  std::pair{"bench", bool(bench)}})
    if (has) out.emplace_back(name);
  if (report_section) out.emplace_back("report");
  return out;
}

void Study::refuse(const std::string& name) const {
  throw core::InvalidParameter(fmt::format("kind: '{}' does not support `smcverify {}` (it supports: {})", kind, name,
                                           fmt::join(subcommands(), ", ")));
}

}  // namespace smcv::analysis
