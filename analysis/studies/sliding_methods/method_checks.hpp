#pragma once
// Chapter 2's methods, each with the bound its section promises checked by a seeded campaign on
// random test systems (the families below state their bounds, so nothing is guessed):
//   unit vector (2.17)-(2.27): reaching time (2.39), n = 4, m = 2, ||xi|| <= xi_M (adversarial or sinusoidal);
//   integral tracking (2.44)-(2.59): reaching time (2.39) for (2.59), zeta1 following (2.55) within an a priori
//   bound whatever xi is (the invariance (2.10)), y_r -> w_c;
//   boundary layer (2.119)-(2.120): the ultimate bound on ||sigma|| (linear_smc.hpp), and the chattering;
//   integral SMC (2.108)-(2.114): sigma within 2 dt (k_s + ||GB|| xi_M) of zero from t0;
//   unmatched uncertainty (2.63)-(2.67): after reaching, ||z1|| within the envelope of (2.66) for ||f~_u|| <= f_M;
//   MIMO relay (2.89)-(2.97): every channel within (2.84), coupled B = (I + Delta) B~;
//   fast terminal SM (2.138): reaching + (2.142) from an a priori error bound, on double integrators and on
//   Chapter 5's two-link robot (a named example) with the gain from the certified sup |Psi_j|;
//   terminal chain (2.143)-(2.144), r = 3: reaching + (2.142) twice, from a priori bounds;
//   Edwards-Shtessel (2.149)-(2.158): the gain enters |delta| <= eps / 2 and stays, k > ||Psi|| (2.158) and the
//   sliding mode kept, (2.154) monitored (a run where it fails verifies nothing);
//   non-input-affine (2.98)-(2.104): the relay on the augmented state (x, u), reaching within |sigma(t0)| / eta;
//   super-twisting (2.132)-(2.134): the convergence time of its Lyapunov certificate (super_twisting.hpp),
//   Gamma constant in [Gamma_m, Gamma_M], |Psi'| <= psi_dot_M (adversarial Psi' = psi_dot_M sgn(sigma), or a sinusoid).
// `scale` is the uncertainty the plant sees over the one the design assumes: 1 is the theorem's
// setting; the tests also run a broken variant (scale > 1, the coupling ignored, the terminal term's
// sign flipped) that the same check must catch. Tolerances come from dt and the gains before the run.
// A convergence time (fast terminal, terminal chain, super-twisting) is the start of the final stay in
// its band over the run's horizon (3 bound + 1), so a crossing during the reaching phase does not count.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/common/method_check.hpp"
#include "controllers/higher_order_smc/super_twisting.hpp"

namespace smcv::analysis {

// The design parameters of the linear methods (unit vector, integral tracking, boundary layer, integral
// SMC) on their random test systems: the disturbance bound the gain is sized for, the reaching margin,
// the boundary layer's width and the sampling time.
struct LinearFamily {
  double xi_M = 0.5;      // ||xi|| <= xi_M, the matched disturbance bound (2.26), (2.57), (2.113)
  double gamma = 0.2;     // the reaching margin of the gain k_s = ||SB|| xi_M + gamma (2.25), (2.57)
  double delta = 0.05;    // the boundary layer's width (2.119)
  double dt = 2e-4;       // the sampling time [s]
  double f_M = 0.3;       // the unmatched disturbance bound ||f~_u|| <= f_M (2.63)-(2.66)
};
MethodCheck check_unit_vector(unsigned long long seed, int runs, double scale, const LinearFamily& f = {});
// Integral tracking (2.44)-(2.59): the reaching time and the invariance of the sliding dynamics (2.55).
// `unmatched`: the broken variant, the disturbance entering outside the range of B.
std::vector<MethodCheck> check_integral_tracking(unsigned long long seed, int runs, double scale, bool unmatched,
                                                 const LinearFamily& f = {});
MethodCheck check_boundary_layer(unsigned long long seed, int runs, double scale, const LinearFamily& f = {});
// Output feedback (2.60)-(2.62): the reaching time (2.39) of sigma = F y and the sliding motion of S = F C inside the
// envelope of (2.10), on random (A, B, C), n = 4, m = 2, p = 3. `undesigned`: the broken variant, the surface without
// its design step (K = 0) against the designed surface's claim.
std::vector<MethodCheck> check_output_feedback(unsigned long long seed, int runs, bool undesigned, const LinearFamily& f = {});
MethodCheck check_integral_smc(unsigned long long seed, int runs, double scale, const LinearFamily& f = {});
// Unmatched uncertainty (2.63)-(2.67): the unit-vector law with the matched xi and an unmatched f~_u of
// norm f_M; after reaching, ||z1|| within the envelope of the reduced-order dynamics (2.66) (unmatched.hpp).
// `ignore_unmatched`: the broken variant, the envelope without f~_u (as if sliding rejected it).
MethodCheck check_unmatched(unsigned long long seed, int runs, bool ignore_unmatched, const LinearFamily& f = {});
MethodCheck check_mimo_relay(unsigned long long seed, int runs, bool ignore_coupling, double dt = 1e-5);
// The terminal families' exponent ranges (drawn uniformly per run): inside (0, 1) for (2.138) and
// inside (2.144)'s intervals (2/3, 1) and (1/2, 1) for the chain.
// The relay gain is k = sup |Psi| + eta with the reaching margin `eta` ((2.84) for (2.141)); `dt` the sampling time.
struct TerminalFamilies {
  std::array<double, 2> ftsm_gamma{0.5, 0.9}, chain_gamma0{0.7, 0.95}, chain_gamma1{0.55, 0.95};
  std::array<double, 2> chain_gamma_fraction{0.1, 0.85};   // r > 3: gamma_j = lo_j + f (1 - lo_j), lo_j of (2.144)
  int chain_max_order = 4;                                 // the chain is checked for r = 3 .. chain_max_order
  double eta = 1;
  double dt = 1e-5;
};
MethodCheck check_fast_terminal(unsigned long long seed, int runs, bool flip_terminal_term, const TerminalFamilies& f = {});
// A named example: the fast terminal SM per joint of Chapter 5's two-link robot under computed torque, the
// relay gain k = sup |Psi_j| + eta from the certified sup |Psi_j| (proofs_check/constrained_smc/psi_bound.hpp).
struct RobotFastTerminal {
  double alpha = 2, beta = 1, gamma = 0.7;   // the manifold (2.138)
  double eta = 0.5;                          // the reaching margin (2.141)
  double dt = 1e-4;                          // the sampling time [s]
};
MethodCheck check_robot_fast_terminal(unsigned long long seed, int runs, bool flip_terminal_term,
                                      const RobotFastTerminal& f = {});
// The chain of relative degree r on e^(r) = u + d. `gain_scale` multiplies the relay gain on sigma_{r-2} (1: k = Psi_M +
// eta; below Psi_M / (Psi_M + eta) it is undersized).
MethodCheck check_terminal_chain(unsigned long long seed, int runs, double gain_scale, const TerminalFamilies& f = {}, int r = 3);

// Algorithm 1 with m inputs (4.59)-(4.64) on seeded random systems sigma' = v + M u, M diagonal with known signs:
// every excursion of every channel returns within Theorem 6's bound and its gain stays below the gain peak
// (proofs_check/model_free/cm_smc_bounds.hpp, the sampled loop's lag included). `permuted_signs`: the broken variant,
// channel i told sgn(m_{i+1}).
struct MultiInputCmSmcFamily {
  int channels = 3;                 // m (4.60)
  double psi = 0.1, p = 1, xi = 10, kappa = 20, u_max = 8;   // Algorithm 1, (4.66), (4.69)-(4.70), k(t0) = xi psi
  double Ts = 0.05;                 // u* held over Ts (4.62)-(4.63) [s]
  double dt = 1e-3, t_end = 20;     // the law's step and the horizon [s]
};
std::vector<MethodCheck> check_multi_input_cm_smc(unsigned long long seed, int runs, bool permuted_signs,
                                                  const MultiInputCmSmcFamily& f = {});

// Edwards-Shtessel's design on its test family: rho = rho_factor ||Psi'||_M / alpha.
struct EdwardsShtesselFamily {
  double eta = 0.2;          // (2.152)
  double tau = 0.02;         // the filter's time constant (2.153)
  double alpha = 0.7;        // (2.154), in (0, 1)
  double eps = 0.2;          // (2.154)
  double rho_factor = 3;     // above the rate of ||u_eq|| / alpha, the filter's lag included (2.156)
  double dt = 5e-5, t_end = 10;   // the sampling time and the horizon [s]
};
// `rho_scale` multiplies rho (1: the setting; 0.02: too slow to follow ||u_eq|| / alpha).
MethodCheck check_edwards_shtessel(unsigned long long seed, int runs, double rho_scale, const EdwardsShtesselFamily& f = {});

// Levant (2003)'s r-sliding controllers (2.128) on chains of integrators sigma^(r - l) = Psi(t) + Gamma(t) u with
// |Psi| <= psi_M and Gamma in [gamma_m, gamma_M] (sinusoids of seeded frequency and phase), from |sigma^(j)(t0)| <= 1,
// sampled at each step of `taus` (RK4 under the held input): the sup of |sigma| over the second half of t_end
// and its fitted order of accuracy, which must be r (Levant 2003, Theorem 3) within tolerance r. l = 1 is the
// chattering attenuation (2.129)-(2.131): the law of order r on u' = v, u held between samples.
struct ArbitraryOrderFamily {
  double psi_M = 1, gamma_m = 1, gamma_M = 2;       // (2.127)
  std::array<double, 4> alpha{2, 8, 20, 60};        // per order r = 1 ... 4: "large enough" (no formula)
  std::vector<double> taus{8e-3, 4e-3, 2e-3, 1e-3, 5e-4};    // the sampling steps of the fit [s], distinct
  double t_end = 20;                                // each run's horizon [s]; the tail is its second half
  double tolerance = 0.2;                           // |fitted - r| <= tolerance r
};
// `weak_gain`: the broken variant, alpha = 0.8 psi_M / gamma_m with the plant opposing the input
// (Psi = -psi_M sgn(u), Gamma = gamma_m), so no alpha-independent design could converge.
MethodCheck check_arbitrary_order(unsigned long long seed, int runs, int r, int l, bool weak_gain,
                                  const ArbitraryOrderFamily& f = {});

// A non-input-affine plant made input-affine by the augmented state (2.98)-(2.103): x' = -a x + b (u + c sin u)
// + d(t), y_r = x (2.98)-(2.99), tracking a constant w; x_a = (x, u), v = u' (2.100)-(2.101). With e = x - w and
// sigma = e' + lambda e, sigma' = Psi + Gamma v with Gamma = b (1 + c cos u) in [b (1 - c), b (1 + c)] and
// Psi = -a x' + d' + lambda x' (derived in the .cpp), bounded on the box |x| <= X, |u| <= U the runs monitor; the
// relay v = -k sgn(sigma) of (2.104), k = (Psi_M + eta) / Gamma_m, reaches sigma = 0 within |sigma(t0)| / eta
// (2.84)'s scalar form, and u = integral of v (2.103) is continuous. `gain_scale` multiplies k (1: the design;
// 0.05: the broken variant, too weak for the plant's Psi).
MethodCheck check_non_affine(unsigned long long seed, int runs, double gain_scale);

// The super-twisting family: the gains and the plant class the certificate is computed for.
struct SuperTwistingFamily {
  controllers::SuperTwistingParams params;
  controllers::SuperTwistingPlantBounds bounds;
  double dt = 1e-5;          // the sampling time [s]
};
// `scale` multiplies the slope of Psi the plant sees (1: the certificate's setting).
MethodCheck check_super_twisting(unsigned long long seed, int runs, const SuperTwistingFamily& f, double scale);

}  // namespace smcv::analysis
