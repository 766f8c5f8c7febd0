#pragma once
// Theorem 6 made quantitative. The thesis proves only that |sigma| returns to the boundary layer in
// finite time. Outside the layer Algorithm 1 applies u = -min(k, u_max) sgn(sigma) / sgn(m) (4.71)
// with k' = kappa |sigma| >= kappa psi (4.66), so with |v| <= v_M and |m| >= m_m (4.61), for sigma > 0
//   sigma' <= v_M - m_m min(k(t), u_max),   k(t1 + s) >= k1 + kappa psi s,
// and sigma(t1 + tau) <= S(tau) = sigma1 + int_0^tau (v_M - m_m min(k1 + kappa psi s, u_max)) ds.
// S is a concave parabola until the gain reaches u_max (at tau_sat = (u_max - k1) / (kappa psi)) and
// a line of slope v_M - m_m u_max after it. The return time t2 - t1 is at most the first root T of
// S(tau) = psi: in closed form below; sigma < 0 is the mirror case. It exists when
// m_m u_max > v_M (the limited input can still dominate v: (4.73) with gamma = m_m u_max - v_M > 0).
// Over the excursion the gain stays below k1 + kappa S_max T, S_max = max S on [0, T].
//
// v_M and m_m are enclosed by intervals over a stated operating box of the CSTR (cstr_sliding_box),
// where the sign of m (4.87) and the rank condition (4.93) are checked with the same enclosures.
#include <string>
#include <vector>

#include "core/records.hpp"
#include "plants/cstr.hpp"

namespace smcv::proofs_check {

struct ReturnTimeInput {
  double sigma1 = 0;      // |sigma(t1)| as the controller sees it, > psi
  double psi = 0;         // the boundary layer, > 0
  double k1 = 0;          // gain at t1, > 0
  double kappa = 0;       // (4.66), > 0
  double v_M = 0;         // sup |v|
  double m_m = 0;         // inf |m| > 0
  double u_max = 0;       // input limit
  // The sampled loop: the law is evaluated every h, on an estimate of sigma within delta of the true
  // one (0 and 0: the continuous-time theorem). The true sigma starts below sigma1 + delta, the
  // estimate is inside the layer once the true sigma is below psi - delta (delta < psi), the held
  // gain lags the continuous lower bound by kappa psi h, and the return is seen at most h later.
  double delta = 0;
  double h = 0;
};

struct ReturnTimeBound {
  bool exists = false;    // m_m u_max > v_M and delta < psi (else no finite bound from these quantities)
  double T = 0;           // t2 - t1 <= T
  double sigma_peak = 0;  // |sigma| <= sigma_peak on [t1, t2] (the true sigma)
  double gain_peak = 0;   // k <= gain_peak on [t1, t2]
};

ReturnTimeBound return_time_bound(const ReturnTimeInput& in);

// An operating box of the CSTR: x1 in [x1_lo, x1_hi] mol/l, x2 in [x2_lo, x2_hi] K, x1_lo > 0, x2_lo > 0.
struct CstrBox {
  double x1_lo = 0, x1_hi = 0, x2_lo = 0, x2_hi = 0;
};
std::vector<core::Hypothesis> check(const CstrBox& b);

struct CstrSlidingBounds {
  core::Certified v_M;          // sup |v| over the box: value = grid maximum, [lo, hi] its enclosure
  double v_sup = 0, v_inf = 0;  // enclosure ends of v itself (sup v >= v_sup is certified, inf v >= v_inf)
  core::Certified m_m;          // inf m over the box
  core::Certified m_M;          // sup m
  core::Certified z_dd_M;       // sup |z''| for |u| <= u_max: the derivative estimate's error bound
  double x1_rate_M = 0;         // sup |x1'| over the box for |u| <= u_max [mol/l per minute], enclosure
  double x2_rate_M = 0;         // sup |x2'| [K per minute]
  bool m_positive = false;      // (4.87): m > 0 on the whole box, certified
  bool full_rank = false;       // (4.93): dPhi2/dx2 != 0 on the whole box, certified
  int cells = 0;                // sub-boxes of the enclosure
};

// Enclosures over `box` split into n x n cells (n >= 1), grid maxima at the cells' corners; time in the
// controller's unit (`per_minute` of them per minute, cstr_sliding_dynamics.hpp).
CstrSlidingBounds cstr_sliding_bounds(const plants::CstrParams& p, const CstrBox& box, double lambda, double u_max,
                                      int n, double per_minute);

// One excursion of the CM-SMC, bounded on a box around its start: (4.61)'s quantities are enclosed on
// the box x(t1) +- (r1, r2), halved (up to twice) until m_m u_max > v_M holds there, one-sided (for
// sigma > 0 only sup v pushes sigma out, for sigma < 0 only inf v: v_M = max(sup v, 0) resp.
// max(-inf v, 0), a refinement of |v| <= v_M that keeps the proof's argument). The bound holds while
// x stays in the box: the loop monitors that assumption (an excursion that leaves the box before it
// returns verifies nothing). `invariant` says whether the box is also provably invariant over T
// (sup |x'| T <= r with |u| <= u_max), in which case the assumption needs no monitoring.
// `scale` is the controllers' concentration unit per mol/l, `per_minute` their time units per minute.
struct ExcursionCertificate {
  bool certified = false;       // a finite T on the box, with m > 0 (4.87) and (4.93) on it
  bool invariant = false;
  ReturnTimeBound bound;
  CstrBox box;
  double v_M = 0, m_m = 0;      // on `box`, in the controllers' units
  std::string why;              // when not certified
};
ExcursionCertificate certify_excursion(const plants::CstrParams& p, double x1, double x2, double sigma_sign,
                                       ReturnTimeInput in, double lambda, double scale, double per_minute, double r1,
                                       double r2, int n);

}  // namespace smcv::proofs_check
