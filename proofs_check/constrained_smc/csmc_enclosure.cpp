#include "proofs_check/constrained_smc/csmc_enclosure.hpp"

#include "plants/siso_rd2.hpp"

namespace smcv::proofs_check {

namespace {

using boost::numeric::intersect;
using boost::numeric::median;
using Point = IntervalJet<0>;

// One branch on the whole box: sigma <= 0 everywhere or sigma > 0 everywhere.
bool fixed(const Interval& s) { return s.upper() <= 0 || s.lower() > 0; }

}  // namespace

Interval bound_enclosure(const controllers::QuadraticBound& b, const Interval& er) {
  return b.value(Point(er, {})).v;
}

LoopEnclosure::LoopEnclosure(const controllers::CsmcParams& p, bool ideal, const controllers::QuadraticBound& bound,
                             const PlantBounds& plant, double dt, bool held_input)
    : p_(p), bound_(bound), ideal_(ideal), held_input_(held_input), alpha_(controllers::alpha(p)), psi_(-plant.Psi_M, plant.Psi_M),
      gamma_(plant.Gamma_m, plant.Gamma_M), dt_(dt) {}

template <int N>
controllers::CsmcStep<IntervalJet<N>> LoopEnclosure::law(const IntervalJet<N>& er, const IntervalJet<N>& ydot) const {
  const IntervalJet<N> l = bound_.value(er), l_dot = bound_.rate(er, ydot);   // (5.151), (5.166)-(5.167)
  const std::array<IntervalJet<N>, 2> eta{controllers::eta_from_bound(l, p_.eps_c[0]), controllers::eta_from_bound(l, p_.eps_c[1])};
  return controllers::constrained_law(p_, alpha_, ideal_, er, ydot, eta, {l_dot, l_dot});   // (5.165)
}

bool LoopEnclosure::lipschitz_on(const StateBox& x, const controllers::CsmcStep<Point>& natural) const {
  if (x.er.lower() <= 0 && x.er.upper() >= 0) return false;
  if (!ideal_) return true;
  return fixed(natural.sigma_r.v) && fixed(natural.sigma_c[0].v) && fixed(natural.sigma_c[1].v);
}

Interval LoopEnclosure::control(const StateBox& x) const { return law(Point(x.er, {}), Point(x.ydot, {})).u.v; }

StateBox LoopEnclosure::natural_step(const StateBox& x) const {
  const Interval accel = plants::siso_acceleration(psi_, gamma_, control(x));   // (5.33)
  return {next_error(x, accel), x.ydot + dt_ * accel};
}

Interval LoopEnclosure::next_error(const StateBox& x, const Interval& accel) const {
  const Interval euler = x.er - dt_ * x.ydot;
  return held_input_ ? euler - Interval(0.5) * dt_ * dt_ * accel : euler;
}

StateBox LoopEnclosure::step(const StateBox& x) const {
  const auto natural = law(Point(x.er, {}), Point(x.ydot, {}));
  const Interval accel = plants::siso_acceleration(psi_, gamma_, natural.u.v);
  StateBox out{next_error(x, accel), x.ydot + dt_ * accel};
  if (!lipschitz_on(x, natural)) return out;
  // Mean-value form of y'+ around the centre, with the gradient of u over the box.
  const Interval ce(median(x.er)), cy(median(x.ydot));
  const Interval u_c = law(Point(ce, {}), Point(cy, {})).u.v;
  const IntervalJet<2> u = law(IntervalJet<2>::variable(x.er, 0), IntervalJet<2>::variable(x.ydot, 1)).u;
  const Interval centre = cy + dt_ * plants::siso_acceleration(psi_, gamma_, u_c);
  const Interval mean_value = centre + dt_ * gamma_ * u.d[0] * (x.er - ce) + (Interval(1.0) + dt_ * gamma_ * u.d[1]) * (x.ydot - cy);
  out.ydot = intersect(out.ydot, mean_value);
  return out;
}

}  // namespace smcv::proofs_check
