#include "analysis/common/study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/errors.hpp"

namespace smcv::analysis {

void require_steps(const std::string& fields, double steps, long long max_steps) {
  if (!(steps <= static_cast<double>(max_steps)))
    throw core::InvalidParameter(fmt::format("{}: {:.4g} sampling steps per simulated run exceed the limit {} "
                                             "(raise it with --max-steps)", fields, steps, max_steps));
}

std::vector<std::string> Study::subcommands() const {
  std::vector<std::string> out;
  for (const auto& [name, handler] : {std::pair{"bounds", &bounds}, std::pair{"simulate", &simulate},
                                      std::pair{"verify", &verify}, std::pair{"tune", &tune},
                                      std::pair{"compare", &compare}})
    if (*handler) out.emplace_back(name);
  if (report_section) out.emplace_back("report");
  return out;
}

const Study::Command& Study::command(const std::string& name) const {
  const Command* c = name == "bounds" ? &bounds : name == "simulate" ? &simulate
                   : name == "verify" ? &verify : name == "tune" ? &tune : name == "compare" ? &compare : nullptr;
  if (c == nullptr || !*c)
    throw core::InvalidParameter(fmt::format("kind: '{}' does not support `smcverify {}` (it supports: {})", kind,
                                             name, fmt::join(subcommands(), ", ")));
  return *c;
}

}  // namespace smcv::analysis
