#pragma once
// Interval enclosures of one constrained-SMC channel (Section 5.1.2-5.1.3) over a box of states, for
// the reachability analysis of the sampled-data loop: the control u of Algorithm 2
// or 3 for every (er, y') in the box, and the Euler step of y'' = Psi + Gamma u (5.33) for every
// admissible Psi in [-Psi_M, Psi_M] and Gamma in [Gamma_m, Gamma_M] (5.34).
//
// With `held_input`, the step encloses the continuous plant between two samples instead: u held over
// dt and y'' = Psi(t) + Gamma(t) u with Psi(t), Gamma(t) anywhere in (5.34) at every instant (a user's
// plant in relative-degree form, whose Psi and Gamma vary with its state). Taylor's formula with the
// integral remainder gives y'(t + dt) = y' + dt a and y(t + dt) = y + dt y' + dt^2/2 a' for some a,
// a' in the hull of Psi + Gamma u, so er+ = er - dt y' - dt^2/2 [Psi + Gamma u] and y'+ as the Euler
// step's.
//
// The law is the controller's own (controllers/constrained_smc/csmc_laws.hpp, constrained_law),
// evaluated on IntervalJet (numerics/interval_jet.hpp): every branch that some state of the
// box takes (tracking, constraint c1 (5.31), constraint c2 (5.32); the two cases of (5.46)/(5.56) by
// y' sgn(sigma_r)) is evaluated on the box and the results are joined. Its constants are the doubles the
// controller computes, so the enclosure is that of the controller as implemented.
//
// The Euler step is enclosed twice and the two are intersected: by the natural interval extension, and
// by the mean-value form y'+(x) in y'+(c) + grad y'+(X) (x - c) around the box's centre c, with the
// gradient enclosed by forward-mode differentiation in interval arithmetic. The natural extension
// counts y' and u(y') as independent, so a box inside a boundary layer grows by 1 + dt Gamma |du/dy'|
// per step where the loop contracts it by 1 - dt Gamma |du/dy'|; the mean-value form keeps the
// contraction. It needs u Lipschitz on the box: Algorithm 3's law is continuous across its branches
// (sat(0) = 0) and piecewise smooth; Algorithm 2's sgn is not, so a box where a switching function
// changes sign, and a box around er = 0 (|er|^gamma has no bounded derivative there), use the natural
// extension alone.
#include "controllers/constrained_smc/constraint_bounds.hpp"
#include "controllers/constrained_smc/csmc_laws.hpp"
#include "numerics/interval_jet.hpp"
#include "proofs_check/common/certified.hpp"

namespace smcv::proofs_check {

using numerics::IntervalJet;

// A box of states of one channel: er = w - y_r (5.40) and y_r'.
struct StateBox {
  Interval er, ydot;
};

// The admissible plant of (5.34): |Psi| <= Psi_M, Gamma_m <= Gamma <= Gamma_M.
struct PlantBounds {
  double Psi_M = 0, Gamma_m = 0, Gamma_M = 0;
};

// l(e) = min(a_c e^2 + b_c, c_c) of (5.151) over an interval of errors.
Interval bound_enclosure(const controllers::QuadraticBound& b, const Interval& er);

// The loop of one channel: Algorithm 3 (ideal = false) or Algorithm 2 (ideal = true) with the
// constraint bounds l_c1 = l_c2 = `bound`, eta_ci = l - eps_ci (5.165), eta_ci' = l' (5.166), on a
// plant of `plant`, sampled at dt.
class LoopEnclosure {
 public:
  LoopEnclosure(const controllers::CsmcParams& p, bool ideal, const controllers::QuadraticBound& bound,
                const PlantBounds& plant, double dt, bool held_input = false);

  // Every u the law can output on the box.
  Interval control(const StateBox& x) const;
  // The Euler step: er+ = er - dt y', y'+ = y' + dt (Psi + Gamma u), every admissible Psi, Gamma
  // (with held_input, er+ also - dt^2/2 (Psi + Gamma u)).
  StateBox step(const StateBox& x) const;
  // The natural interval extension of step() alone (no mean-value form).
  StateBox natural_step(const StateBox& x) const;


 private:
  // constrained_law with eta_ci = l - eps_ci, eta_ci' = l', on the box.
  template <int N>
  controllers::CsmcStep<IntervalJet<N>> law(const IntervalJet<N>& er, const IntervalJet<N>& ydot) const;
  // er+ from the box and an enclosure of its acceleration.
  Interval next_error(const StateBox& x, const Interval& accel) const;
  // Whether the mean-value form applies on the box (see above), from the natural extension's step.
  bool lipschitz_on(const StateBox& x, const controllers::CsmcStep<IntervalJet<0>>& natural) const;

  controllers::CsmcParams p_;
  controllers::QuadraticBound bound_;
  bool ideal_ = false;
  bool held_input_ = false;
  double alpha_ = 0;                 // (5.41), as the controller computes it
  Interval psi_, gamma_, dt_;        // (5.34) and the sampling period
};

}  // namespace smcv::proofs_check
