#pragma once
// The bracket of a supremum over a box, as the theorems need it for a user's plant (sup |Psi|, the
// extremes of Gamma over the operating box and the parameter box, (5.34)): a local maximum as the
// lower end (the best of seeded samples, polished by Ipopt: a value the function takes), and an
// interval branch-and-bound as the certified upper end (the largest enclosure upper end over a
// paving of the box). The robot's sup |Psi_j| bracket (constrained_smc/psi_bound.hpp) is the same
// idea with the robot's structure used.
#include <functional>
#include <string>
#include <vector>

#include "numerics/interval.hpp"

namespace smcv::proofs_check {

struct Box {
  std::vector<double> lo, hi;
};

// A function of a point of the box and an enclosure of it over a sub-box.
struct BoxFunction {
  std::function<double(const std::vector<double>& point)> at;
  std::function<numerics::Interval(const std::vector<numerics::Interval>& box)> over;
};

struct BracketOptions {
  double relative_gap = 1e-3;     // stop when certified <= attained + gap max(|attained|, scale)
  double scale = 1e-9;            // the gap's floor
  long long max_boxes = 100000;   // boxes the branch-and-bound may evaluate
  int samples = 256;              // seeded uniform samples before the local search
  unsigned long long seed = 1;
};

struct SupremumBracket {
  double attained = 0;            // the function's value at `argmax`: sup >= attained
  std::vector<double> argmax;
  double certified = 0;           // sup <= certified (interval branch-and-bound)
  long long boxes = 0;            // boxes evaluated
  bool converged = false;         // within the gap (else the box budget ran out)
};

// Throws core::InvalidParameter when the box is empty, not finite or has lo > hi.
SupremumBracket supremum_bracket(const BoxFunction& f, const Box& box, const BracketOptions& o = {});

}  // namespace smcv::proofs_check
