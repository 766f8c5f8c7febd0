#include "analysis/studies/siso_csmc/campaign.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/studies/siso_csmc/falsify.hpp"
#include "analysis/studies/siso_csmc/results_json.hpp"

namespace smcv::analysis {

std::string short_horizon(const SisoScenario& s, const SisoChecks& c) {
  const double horizon = static_cast<double>(s.steps) * s.dt;
  if (horizon >= c.bounds.tf.hi) return "";
  return fmt::format("the horizon {:.4g} s (simulation.steps {} x dt {:.4g} s) ends before tf = {:.4g} s (5.121): raise "
                     "simulation.steps to >= {:.0f}, or pass --allow-unchecked", horizon, s.steps, s.dt, c.bounds.tf.hi,
                     std::ceil(c.bounds.tf.hi / s.dt));
}

nlohmann::json run_siso_campaign(const SisoScenario& s, const SisoChecks& c, const CampaignOptions& o) {
  check_campaign_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const SisoSetup x = draw_siso_run(s, o.seed, index);
    nlohmann::json line = siso_run_json(simulate_siso(s, c, x.start, x.disturbance));
    line["index"] = index;
    line["er0"] = x.start.er, line["ydot0"] = x.start.ydot;
    return line;
  });
  nlohmann::json summary = summarize_campaign(s.name, lines, o);
  if (const std::string why = short_horizon(s, c); !why.empty()) explain_unchecked(summary, why);
  return summary;
}

}  // namespace smcv::analysis
