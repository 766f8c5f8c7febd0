#include "controllers/constrained_smc/constraint_bounds.hpp"

#include <cmath>

#include <fmt/format.h>

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const QuadraticBound& b) {
  const bool finite = std::isfinite(b.a_c) && std::isfinite(b.b_c) && std::isfinite(b.c_c);
  return {{"bound finite", "(5.151)", finite, fmt::format("a_c = {}, b_c = {}, c_c = {}, must be finite", b.a_c, b.b_c, b.c_c)},
          {"a_c >= 0", "(5.151)", b.a_c >= 0, fmt::format("a_c = {}, must be >= 0", b.a_c)},
          {"b_c > 0", "(5.151)", b.b_c > 0, fmt::format("b_c = {} rad/s, must be > 0", b.b_c)},
          {"b_c <= c_c", "(5.151)", b.b_c <= b.c_c, fmt::format("c_c = {} rad/s, must be >= b_c = {} rad/s", b.c_c, b.b_c)}};
}

}  // namespace smcv::controllers
