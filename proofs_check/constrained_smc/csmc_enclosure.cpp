#include "proofs_check/constrained_smc/csmc_enclosure.hpp"

#include <algorithm>

namespace smcv::proofs_check {

namespace {

using boost::numeric::hull;
using boost::numeric::intersect;
using boost::numeric::median;

// glibc's pow is accurate to < 1 ulp; interval.hpp widens its results by 4 ulps with nextafter. Here,
// in the reachability loop's hot path, by |v| 2^-49 instead: at least 7.5 ulps of a normal number after
// the subtraction's own rounding (ulp(v) <= |v| 2^-52), nextafter below 2^-1000.
double wide_down(double v) { return std::abs(v) > 0x1p-1000 ? v - std::abs(v) * 0x1p-49 : down(v); }
double wide_up(double v) { return std::abs(v) > 0x1p-1000 ? v + std::abs(v) * 0x1p-49 : up(v); }
Interval pow_nonneg_fast(const Interval& x, double p) {   // x >= 0, as interval.hpp's pow_nonneg
  const double a = std::pow(std::max(x.lower(), 0.0), p), b = std::pow(x.upper(), p);
  return p >= 0 ? Interval(wide_down(a), wide_up(b)) : Interval(wide_down(b), wide_up(a));
}
Interval signed_pow_fast(const Interval& x, double p) {   // |x|^p sgn(x), p > 0, as interval.hpp's signed_pow
  auto f = [p](double v) { return v >= 0 ? std::pow(v, p) : -std::pow(-v, p); };
  return Interval(wide_down(f(x.lower())), wide_up(f(x.upper())));
}

// The derivative's enclosure of a monotone piecewise-linear function on an interval: `inside` where
// every point is strictly between the kinks, 0 where none is, their hull otherwise.
Interval kink_slope(bool all_inside, bool none_inside, const Interval& inside) {
  if (all_inside) return inside;
  if (none_inside) return Interval(0.0);
  return hull(inside, Interval(0.0));
}

// ---- The operations the law needs, on intervals (natural extension) and on Dual (value and
// gradient in (er, y')). ----

Interval value(const Interval& x) { return x; }
Interval i_sat(const Interval& x) {   // (5.55), monotone
  return Interval(std::clamp(x.lower(), -1.0, 1.0), std::clamp(x.upper(), -1.0, 1.0));
}
Interval i_sgn(const Interval& x) {   // monotone, sgn(0) = 0
  auto f = [](double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); };
  return Interval(f(x.lower()), f(x.upper()));
}
Interval sat(const Interval& x) { return i_sat(x); }
Interval sgn(const Interval& x) { return i_sgn(x); }
Interval abs_(const Interval& x) { return boost::numeric::abs(x); }
Interval square_(const Interval& x) { return boost::numeric::square(x); }
Interval spow(const Interval& x, double g) { return signed_pow_fast(x, g); }
// max(|x|, floor)^q, q < 0: the terminal gain's factor (csmc_laws.hpp's terminal_gain).
Interval floor_pow(const Interval& x, double floor, double q) {
  const Interval a = boost::numeric::abs(x);
  return pow_nonneg_fast(Interval(std::max(a.lower(), floor), std::max(a.upper(), floor)), q);
}
Interval cap(const Interval& x, double c) { return Interval(std::min(x.lower(), c), std::min(x.upper(), c)); }
Interval nonneg(const Interval& x) { return Interval(std::max(x.lower(), 0.0), std::max(x.upper(), 0.0)); }
Interval join(const Interval& a, const Interval& b) { return hull(a, b); }
Interval constant(const Interval& k, const Interval&) { return k; }

struct Dual {
  Interval v, de, dy;
};
Interval value(const Dual& x) { return x.v; }
Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.de + b.de, a.dy + b.dy}; }
Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.de - b.de, a.dy - b.dy}; }
Dual operator-(const Dual& a) { return {-a.v, -a.de, -a.dy}; }
Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.de * b.v + a.v * b.de, a.dy * b.v + a.v * b.dy}; }
Dual operator/(const Dual& a, const Dual& k) {   // k constant (the laws divide by parameters only)
  return {a.v / k.v, a.de / k.v, a.dy / k.v};
}
Dual constant(const Interval& k, const Dual&) { return {k, Interval(0.0), Interval(0.0)}; }
Dual chain(const Interval& v, const Interval& slope, const Dual& x) { return {v, slope * x.de, slope * x.dy}; }
Dual sat(const Dual& x) {
  return chain(i_sat(x.v), kink_slope(x.v.lower() > -1 && x.v.upper() < 1, x.v.lower() >= 1 || x.v.upper() <= -1, Interval(1.0)), x);
}
// Only on boxes where the sign does not change (the caller's rule): a constant.
Dual sgn(const Dual& x) { return chain(i_sgn(x.v), Interval(0.0), x); }
Dual abs_(const Dual& x) {
  const Interval s = x.v.lower() >= 0 ? Interval(1.0) : x.v.upper() <= 0 ? Interval(-1.0) : Interval(-1.0, 1.0);
  return chain(boost::numeric::abs(x.v), s, x);
}
Dual square_(const Dual& x) { return chain(boost::numeric::square(x.v), Interval(2.0) * x.v, x); }
// Only on boxes that exclude 0 (the caller's rule): d/dx |x|^g sgn(x) = g |x|^(g - 1).
Dual spow(const Dual& x, double g) {
  return chain(signed_pow_fast(x.v, g), Interval(g) * pow_nonneg_fast(boost::numeric::abs(x.v), g - 1.0), x);
}
Dual floor_pow(const Dual& x, double floor, double q) {
  const Interval v = floor_pow(x.v, floor, q);
  const Interval a = boost::numeric::abs(x.v);
  // d/dx |x|^q = q |x|^(q - 1) sgn(x) above the floor, 0 below it; the box excludes 0.
  const Interval s = x.v.lower() >= 0 ? Interval(1.0) : Interval(-1.0);
  const Interval above = Interval(q) * pow_nonneg_fast(Interval(std::max(a.lower(), floor), std::max(a.upper(), floor)), q - 1.0) * s;
  return chain(v, kink_slope(a.lower() > floor, a.upper() <= floor, above), x);
}
Dual cap(const Dual& x, double c) { return chain(cap(x.v, c), kink_slope(x.v.upper() < c, x.v.lower() >= c, Interval(1.0)), x); }
Dual nonneg(const Dual& x) { return {nonneg(x.v), x.de, x.dy}; }   // on the branch where x > 0
Dual join(const Dual& a, const Dual& b) { return {hull(a.v, b.v), hull(a.de, b.de), hull(a.dy, b.dy)}; }

using Constants = LoopEnclosure::Constants;

// u_r of (5.46) (switching = sgn(sigma_r)) or (5.56) (switching = sat(sigma_r / eps_r)), both cases of
// y' sgn(sigma_r) that the box allows.
template <class T>
T reaching_r(const Constants& c, const T& switching, const T& sigma, const T& ydot, const T& gain) {
  const Interval s = value(sigma), y = value(ydot);
  const bool toward = !((y.lower() > 0 && s.upper() < 0) || (y.upper() < 0 && s.lower() > 0));
  const bool away = (y.upper() > 0 && s.lower() < 0) || (y.lower() < 0 && s.upper() > 0);
  const T speed = abs_(ydot);
  const T k = constant(c.k_r, ydot);
  if (toward && away)
    return join(-(switching * (k + gain * constant(c.inv_Gamma_m, ydot) * speed)),
                -(switching * (k - gain * constant(c.inv_Gamma_M, ydot) * speed)));
  return toward ? -(switching * (k + gain * constant(c.inv_Gamma_m, ydot) * speed))
                : -(switching * (k - gain * constant(c.inv_Gamma_M, ydot) * speed));
}

// The law on a box, by cases (see the header). `e`, `y` are er and y'.
template <class T>
T law(const Constants& c, const T& e, const T& y) {
  const auto& p = c.p;
  auto k = [&](const Interval& v) { return constant(v, y); };
  const T sigma_r = y - k(c.alpha) * e - k(Interval(p.beta)) * spow(e, p.gamma);   // (5.39)
  const T gain = k(c.alpha) + k(Interval(p.beta * p.gamma)) * floor_pow(e, p.er_floor, p.gamma - 1.0);
  const T switching = c.ideal ? sgn(sigma_r) : sat(sigma_r / k(c.eps_r));
  const T u_r = reaching_r(c, switching, sigma_r, y, gain);
  const T phi = k(Interval(c.bound.a_c)) * square_(e) + k(Interval(c.bound.b_c));
  const T l = cap(phi, c.bound.c_c);                                                  // (5.151)
  // l' = -2 a_c e y' where phi <= c_c, 0 beyond (5.166)-(5.167).
  const Interval ph = value(phi);
  const T inside = k(Interval(-2.0 * c.bound.a_c)) * e * y;
  const T l_dot = ph.upper() <= c.bound.c_c ? inside : ph.lower() > c.bound.c_c ? k(Interval(0.0)) : join(inside, k(Interval(0.0)));
  const T speed_term = gain * k(c.inv_Gamma_m) * abs_(y);
  constexpr double s_c[2] = {+1.0, -1.0};
  bool any = false, tracking = true;
  T u = u_r;
  auto add = [&](const T& v) { u = any ? join(u, v) : v, any = true; };
  for (int i = 0; i < 2; ++i) {
    const T sigma_c = k(Interval(s_c[i])) * y - (l - k(Interval(p.eps_c[i])));      // (5.35), (5.165)
    const Interval sc = value(sigma_c);
    if (sc.lower() > 0) tracking = false;
    if (sc.upper() <= 0) continue;   // the branch of constraint i is never taken on the box
    const T common = k(c.k_c[i]) + abs_(l_dot) * k(c.inv_Gamma_m) + speed_term;
    if (c.ideal) {
      add(k(Interval(-s_c[i])) * common);   // (5.54) with sgn(sigma_ci) = 1 on the branch
    } else {
      // (5.57): u_r - s S (K + s S u_r + ...) = u_r (1 - S^2) - s S (K + ...), S = sat(sigma_ci / eps_ci) in [0, 1]
      const T S = sat(nonneg(sigma_c) / k(c.eps_c[i]));
      add(u_r * (k(Interval(1.0)) - square_(S)) - k(Interval(s_c[i])) * S * common);
    }
  }
  if (tracking) add(u_r);
  return u;
}

// Whether the mean-value form applies on the box (see the header).
bool lipschitz_on(const Constants& c, const StateBox& x) {
  if (x.er.lower() <= 0 && x.er.upper() >= 0) return false;
  if (!c.ideal) return true;
  const auto& p = c.p;
  const Interval sigma_r = x.ydot - c.alpha * x.er - Interval(p.beta) * spow(x.er, p.gamma);
  const Interval l = bound_enclosure(c.bound, x.er);
  const bool r_fixed = sigma_r.lower() > 0 || sigma_r.upper() < 0;
  // One branch on the whole box: sigma_ci <= 0 (tracking side, continuous up to 0) or sigma_ci > 0.
  auto fixed = [](const Interval& s) { return s.upper() <= 0 || s.lower() > 0; };
  const bool c1_fixed = fixed(x.ydot - (l - Interval(p.eps_c[0])));
  const bool c2_fixed = fixed(-x.ydot - (l - Interval(p.eps_c[1])));
  return r_fixed && c1_fixed && c2_fixed;
}

}  // namespace

Interval bound_enclosure(const controllers::QuadraticBound& b, const Interval& er) {
  return cap(Interval(b.a_c) * boost::numeric::square(er) + Interval(b.b_c), b.c_c);
}

LoopEnclosure::LoopEnclosure(const controllers::CsmcParams& p, bool ideal, const controllers::QuadraticBound& bound,
                             const PlantBounds& plant, double dt) {
  c_.p = p, c_.bound = bound, c_.ideal = ideal;
  const Interval s2 = sqrt2_enc();
  auto reaching_constant = [&](double mu) { return (Interval(mu) + Interval(p.Psi_M) * s2) / (Interval(p.Gamma_m) * s2); };
  c_.alpha = Interval(p.eta_dot_M) / Interval(p.eta_m) + Interval(p.mu_alpha);   // (5.41)
  c_.k_r = reaching_constant(p.mu_r);
  for (int i = 0; i < 2; ++i) c_.k_c[i] = reaching_constant(p.mu_c[i]), c_.eps_c[i] = Interval(p.eps_c[i]);
  c_.inv_Gamma_m = Interval(1.0) / Interval(p.Gamma_m);
  c_.inv_Gamma_M = Interval(1.0) / Interval(p.Gamma_M);
  c_.eps_r = Interval(p.eps_r);
  c_.psi = Interval(-plant.Psi_M, plant.Psi_M);
  c_.gamma = Interval(plant.Gamma_m, plant.Gamma_M);
  c_.dt = Interval(dt);
}

Interval LoopEnclosure::control(const StateBox& x) const { return law(c_, x.er, x.ydot); }

StateBox LoopEnclosure::natural_step(const StateBox& x) const {
  const Interval accel = c_.psi + c_.gamma * control(x);   // (5.33)
  return {x.er - c_.dt * x.ydot, x.ydot + c_.dt * accel};
}

StateBox LoopEnclosure::step(const StateBox& x) const {
  StateBox out = natural_step(x);
  if (!lipschitz_on(c_, x)) return out;
  // Mean-value form of y'+ around the centre, with the gradient of u over the box.
  const Interval ce(median(x.er)), cy(median(x.ydot));
  const Interval u_c = law(c_, ce, cy);
  const Dual u = law(c_, Dual{x.er, Interval(1.0), Interval(0.0)}, Dual{x.ydot, Interval(0.0), Interval(1.0)});
  const Interval centre = cy + c_.dt * (c_.psi + c_.gamma * u_c);
  const Interval mean_value = centre + c_.dt * c_.gamma * u.de * (x.er - ce) + (Interval(1.0) + c_.dt * c_.gamma * u.dy) * (x.ydot - cy);
  out.ydot = intersect(out.ydot, mean_value);
  return out;
}

}  // namespace smcv::proofs_check
