#include "analysis/common/method_check.hpp"

#include <algorithm>

namespace smcv::analysis {

void count(MethodCheck& c, double measured, double bound, double tolerance) {
  ++c.runs;
  c.violations += measured > bound + tolerance;
  c.worst_ratio = std::max(c.worst_ratio, measured / bound);
}

nlohmann::json to_json(const MethodCheck& c) {
  return {{"method", c.method}, {"claim", c.claim}, {"equation", c.equation}, {"runs", c.runs},
          {"violations", c.violations}, {"worst_ratio", c.worst_ratio}, {"note", c.note}};
}

}  // namespace smcv::analysis
