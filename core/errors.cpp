#include "core/errors.hpp"

#include <cmath>

#include <fmt/format.h>

namespace smcv::core {

InvalidParameter::InvalidParameter(const std::string& field, double value, const std::string& rule,
                                   const std::string& equation)
    : std::invalid_argument(
          fmt::format("{} = {}. Violated rule: {} ({})", field, value, rule, equation)) {}

void require_finite(const std::string& field, double value, const std::string& equation) {
  if (!std::isfinite(value)) throw InvalidParameter(field, value, "must be finite", equation);
}

}  // namespace smcv::core
