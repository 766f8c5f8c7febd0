#pragma once
// Interval reachability of the sampled-data loop of a SISO scenario: the states
// reachable at every step for *every* admissible Psi_k in [-Psi_M, Psi_M] and Gamma_k in
// [Gamma_m, Gamma_M] (5.34), from a box of initial states, over-approximated by a paving of grid cells.
//
// Every cell of the paving is cut into split x split sub-boxes, each is mapped snap_every times by the
// interval enclosure of the Euler step (proofs_check/constrained_smc/csmc_enclosure.hpp), and the
// cells the images meet form the next paving. Cutting reduces the dependency effect (y' and u(y')
// are enclosed independently), the grid bounds the number of boxes. The constraint (5.31)-(5.32)
// is checked on every image box: inf l(er) - sup |y'| >= -tolerance, the a priori discretization
// tolerance of the campaigns.
//
// No packaged C++ reachability library exists in Debian (CORA is MATLAB, Flow* and JuliaReach are
// not packaged): this is small, Boost.Interval based, and tested against exact images of linear maps.
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "analysis/common/monitor.hpp"
#include "analysis/studies/siso_csmc/simulation.hpp"
#include "proofs_check/constrained_smc/csmc_enclosure.hpp"

namespace smcv::analysis {

// Grid cells [i h_er, (i + 1) h_er] x [j h_ydot, (j + 1) h_ydot], sorted and unique.
struct Paving {
  double h_er = 0, h_ydot = 0;
  std::vector<std::pair<long long, long long>> cells;
  proofs_check::StateBox box(std::size_t k) const;
  // Whether (er, ydot) lies in a cell (a point on a cell's side counts for both cells).
  bool contains(double er, double ydot) const;
};

// The one-step map of the paving, an interval enclosure of a set map (the loop's, or a linear map in
// the tests), and a certified lower bound of the checked property's margin on a box.
using BoxMap = std::function<proofs_check::StateBox(const proofs_check::StateBox&)>;
using BoxMargin = std::function<double(const proofs_check::StateBox&)>;

// Appends the cells of the grid that meet `b` and returns true; adds nothing and returns false when they
// are more than `limit` (or `b` is not finite): a blown-up image never allocates its cover.
bool cover(const proofs_check::StateBox& b, double h_er, double h_ydot, std::vector<std::pair<long long, long long>>& out,
           long long limit = std::numeric_limits<long long>::max());

// `steps` steps of the paving: every cell cut into split x split sub-boxes, each mapped `steps` times
// as a box, and the cells the last images meet form the next paving (snapping to the grid only every
// `steps` steps keeps the grid's rounding from adding a cell per step). margins[m] and worst[m]: the
// least margin over the images of step m + 1 and the image box where it is.
// `overflow`: the next paving would hold more than `max_cells` cells (the step stops there, its memory
// bounded by a few times max_cells per thread).
struct PavingStep {
  Paving next;
  std::vector<double> margins;
  std::vector<proofs_check::StateBox> worst;
  bool overflow = false;
};
PavingStep step_paving(const Paving& p, int split, int steps, const BoxMap& f, const BoxMargin& margin, int threads = 1,
                       long long max_cells = std::numeric_limits<long long>::max());

// The most memory a reach of `s` can hold, from the scenario alone: the current and the next paving at
// reach.max_boxes cells and each thread's cover buffer (at most 4 max_boxes cells before it is compacted).
double reach_memory_bound_bytes(const SisoScenario& s, int threads);

struct ReachOptions {
  long long steps = 0;                                   // horizon N >= 1
  int threads = 2;                                       // the result does not depend on it
  bool progress = false;
  std::function<void(long long step, const Paving&)> on_step;   // the paving at step 0 and every snap_every steps (containment tests)
};

struct ReachResult {
  bool proved = false;            // the constraint holds (within the tolerance) at every step 0 .. N
  long long steps = 0;            // N
  long long steps_proved = 0;     // the last step up to which it holds
  long long boxes = 0;            // the most cells of one step's paving
  long long box_maps = 0;         // sub-box steps mapped in all (cells x split^2 x snap_every)
  double lower_bound_margin = 0;  // certified lower bound of l(er) - |y'| over the steps proved
  double tolerance = 0;           // the constraint's a priori tolerance
  std::vector<double> step_margins;   // the certified lower bound of l(er) - |y'| at each step 0 .. steps_proved
  double seconds = 0;
  std::string failure;            // empty if proved: "constraint", "max_boxes" or "interrupted" (SIGINT / SIGTERM)
  long long failed_step = -1;     // the step whose image box broke the constraint (0: the initial box)
  proofs_check::StateBox failed_box{};   // the image box at the failed step whose margin is below -tolerance
  double failed_margin = 0;
  // A concrete trajectory from the initial box under an admissible disturbance that violates the
  // constraint, if one is found: the outward-steering adversary (Psi = Psi_M sgn(y'), Gamma the end that
  // makes Gamma u outward) from 9 points of the box, or one of the campaign's first 64 runs. Not sought
  // with held_input (a trajectory of the family is not one of the user's plant).
  bool counterexample = false;
  std::string counterexample_source;   // which of the two
  SisoStart counterexample_start;
  SisoDisturbance counterexample_disturbance;   // its Psi and Gamma, one level per step
  long long counterexample_step = -1;   // its first step beyond the constraint and its tolerance
  double counterexample_margin = 0;
};

// The reachable sets of `s`'s loop (its controller, its plant bounds, its dt and initial box) up to
// opts.steps, checked against the constraint with `constraint_tolerance`.
ReachResult reach(const SisoScenario& s, const Tolerance& constraint_tolerance, const ReachOptions& opts);

}  // namespace smcv::analysis
