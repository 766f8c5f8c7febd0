#pragma once
// User-input errors. The message always names field, value, violated rule and equation.
#include <stdexcept>
#include <string>

namespace smcv::core {

class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(const std::string& field, double value, const std::string& rule,
                   const std::string& equation);
  explicit InvalidParameter(const std::string& message) : std::invalid_argument(message) {}
};

// Throws InvalidParameter unless `value` is finite.
void require_finite(const std::string& field, double value, const std::string& equation);

}  // namespace smcv::core
