#include "analysis/studies/siso_csmc/siso_campaign.hpp"

#include "analysis/studies/siso_csmc/siso_falsify.hpp"
#include "analysis/studies/siso_csmc/siso_json.hpp"

namespace smcv::analysis {

nlohmann::json run_siso_campaign(const SisoScenario& s, const SisoChecks& c, const CampaignOptions& o) {
  check_campaign_options(o);
  const auto lines = run_lines(o, [&](int index) {
    const SisoSetup x = draw_siso_run(s, o.seed, index);
    nlohmann::json line = siso_run_json(simulate_siso(s, c, x.start, x.disturbance));
    line["index"] = index;
    line["er0"] = x.start.er, line["ydot0"] = x.start.ydot;
    return line;
  });
  return summarize_campaign(s.name, lines, o);
}

}  // namespace smcv::analysis
