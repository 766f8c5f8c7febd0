#pragma once
// The theorem calculators' enclosures (numerics/interval.hpp) and certified(): a bound's double value
// with the enclosure of its interval formulation.
#include <stdexcept>

#include <fmt/format.h>

#include "core/records.hpp"
#include "numerics/interval.hpp"

namespace smcv::proofs_check {

// The vocabulary the calculators are written in.
using numerics::down;
using numerics::Interval;
using numerics::OutwardRounding;
using numerics::sqrt2_enc;
using numerics::up;

// The bound `name` (with its equation) as a double value with its enclosure, computed by two
// formulations (the double one and the interval one). A value outside its enclosure means they
// disagree: that is an internal error (exit 3) naming the bound, never widened over, so a wrong
// formula cannot hide inside its own enclosure.
inline core::Certified certified(const char* name, double value, const Interval& enc) {
  if (!(enc.lower() <= value && value <= enc.upper()))
    throw std::logic_error(fmt::format("{}: the value {} lies outside its certified enclosure [{}, {}]: its double and interval "
                                       "formulations disagree (an internal error)", name, value, enc.lower(), enc.upper()));
  return {value, enc.lower(), enc.upper()};
}

}  // namespace smcv::proofs_check
