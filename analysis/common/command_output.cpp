#include "analysis/common/command_output.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

namespace smcv::analysis {

void write_json(const nlohmann::json& j, const std::string& target) {
  if (target == "-") {
    std::cout << j.dump(2) << "\n";
  } else {
    std::ofstream(target) << j.dump(2) << "\n";
  }
}

void require_hypotheses(const std::vector<core::Hypothesis>& hs) {
  for (const auto& h : hs)
    if (!h.holds) std::cerr << fmt::format("hypothesis violated: {} {}: {}\n", h.id, h.equation, h.detail);
  core::require_all(hs);
}

}  // namespace smcv::analysis
