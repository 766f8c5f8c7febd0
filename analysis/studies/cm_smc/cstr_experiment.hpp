#pragma once
// The CSTR tracking experiment of Section 4.2.3: the local model (4.5) (r = 2 outputs, m = 1 input,
// ny = 3, nu = 2: 18 weights) is trained for training_min with (4.95), then each controller tracks
// (4.94) for run_min from x0, the model adapting online. Time is in minutes, the CSTR model's unit.
//
// Sampled-data loop (4.62)-(4.63): the predictive input u*_k is computed every Ts and held; the
// sliding-mode part runs on the fine step h = Ts / substeps, where the plant is integrated with RK4
// (the input held over h). sigma = e' + lambda e (4.82) needs e' = z_ref' - x1' without a model: z_ref
// is piecewise constant (its derivative is zero between the steps of (4.94)), and x1' is estimated by
// the backward difference of the measured x1 over h, (x1(t) - x1(t - h)) / h, whose error is at most
// h/2 sup |x1''| (proofs_check: z_dd_M). The identifier sees, every Ts, the mean input over the
// interval and the sampled outputs. Figures of merit of Table 4.3 on the fine grid: int e^2 / Tsim,
// int u^2 / Tsim, and the sign changes of u counted on the fine grid and on the Ts samples.
//
// Theorem 6 is monitored on every excursion of the CM-SMC's sigma out of its layer: the return time
// against return_time_bound() from the state and gain at t1 (restarted at a reference step), the
// gain against its peak bound, and the assumption that x stays in the operating box.
#include <string>
#include <vector>

#include "controllers/adaptive_smc/cm_smc.hpp"
#include "controllers/adaptive_smc/huang_asmc.hpp"
#include "controllers/adaptive_smc/plestan_asmc.hpp"
#include "controllers/model_free/predictive.hpp"
#include "estimators/narx/narx_identifier.hpp"
#include "plants/cstr.hpp"
#include "proofs_check/model_free/cm_smc_bounds.hpp"

namespace smcv::analysis {

// (4.95): u = A cos(omega t*), t* in seconds; the thesis says omega and A "vary" within ranges. Here
// they are drawn once per segment of segment_s, uniformly, from a seeded generator.
struct TrainingSchedule {
  double segment_s = 0;
  double omega_lo = 0, omega_hi = 0;   // [rad/s]
  double A_lo = 0, A_hi = 0;           // [K]
  unsigned long long seed = 0;
};

struct ReferenceStep {
  double until_min = 0;                // z_ref = value for t <= until_min (4.94)
  double value = 0;                    // [mol/l]
};

struct CstrExperiment {
  plants::CstrParams plant;
  core::Vec2 x0;
  plants::NarxShape shape;
  estimators::NarxKalmanParams kalman;
  controllers::PredictiveParams pc;    // np, nc, L = [1 0], Q_cont, R_cont, |u| <= u_max
  int pc_ahead = 0;                    // the reference in (4.36): z_ref,k+pc_ahead (0: z_ref,k as printed)
  controllers::CmSmcParams cm;
  controllers::PlestanAsmcParams asmc;
  controllers::HuangAsmcParams huang;
  double lambda = 0;                   // (4.82) [1/min]
  double Ts_s = 0;                     // [s]
  int substeps = 0;                    // fine steps per Ts
  double training_min = 0;
  double run_min = 0;
  TrainingSchedule training;
  std::vector<ReferenceStep> references;
  // The unit the controllers see the concentration in: 1 for mol/l (the model's), 1000 for mol/m^3.
  // z, z_ref, e, sigma and the identifier's first output are scaled by it; the plant is not.
  double concentration_scale = 0;
  // The controllers' time unit in seconds: 60 (the model's minute) or 1. lambda, kappa, tau1, k1bar
  // and x1' are per that unit, the gains integrate over it.
  double controller_time_unit_s = 0;
  proofs_check::CstrBox box;           // the operating box of (4.87), (4.93) and the run's assumption (mol/l, K)
  int box_cells = 0;                   // n x n sub-boxes of the enclosures
  double excursion_r1 = 0;             // initial radii of an excursion's certificate box [mol/l]
  double excursion_r2 = 0;             // [K]
};

enum class CstrController { kPredictive, kCmSmc, kAsmc, kHuang };
const char* controller_name(CstrController c);   // "PC np=N" is built by the caller; here "PC"

// One excursion of |sigma| out of the CM-SMC's layer.
struct Excursion {
  double t1 = 0, sigma1 = 0, k1 = 0;   // [min], controller's sigma and gain at the start
  double duration = -1;                // t2 - t1 [controller time unit]; -1: still outside at the end
  double bound = 0;                    // return_time_bound().T [controller time unit]
  double max_gain = 0, gain_bound = 0;
  bool in_box = true;                  // x stayed in the certificate's box over the excursion
  bool certified = false;              // certify_excursion() found a bound on a box around x(t1)
  bool invariant = false;              // and proved the box invariant over the bound (no monitoring needed)
  std::string why;                     // when not certified
  bool ended_by_step = false;          // a reference step restarted it (its check ends there)
};

struct CstrRun {
  double mean_e2 = 0;                  // int e^2 dt / Tsim [concentration unit^2]
  double mean_u2 = 0;                  // int u^2 dt / Tsim [K^2]
  int switchings_fine = 0;             // sign changes of u on the fine grid
  int switchings_sampled = 0;          // sign changes of u(k Ts)
  int failed_solves = 0;
  bool identifier_healthy = true;
  double final_weight_change = 0;      // ||Delta Z|| (4.54) of the last update
  bool in_box = true;                  // x stayed in the box for the whole run
  std::vector<double> t, x1, x2, u, z_ref, sigma, gain, eta;   // every sample Ts (for figures)
  std::vector<Excursion> excursions;
};

// The CM-SMC slot of the loop: Algorithm 1 by default; tests put a broken variant in its place.
class SlidingLaw {
 public:
  virtual ~SlidingLaw() = default;
  virtual double step(double sigma, double u_star, double dt) = 0;   // u(t); then the gain advances
  virtual double gain() const = 0;
  virtual double eta() const = 0;
};

// The experiment's quantities of Theorem 6 over its box, in the controllers' units (v, m and z'' scaled
// by concentration_scale, time in controller_time_unit_s).
proofs_check::CstrSlidingBounds sliding_bounds(const CstrExperiment& x);

// z_ref(t) of (4.94) for t [min].
double cstr_reference(const CstrExperiment& x, double t_min);
// (4.95) at t* [s].
double cstr_training_input(const CstrExperiment& x, double t_s);

CstrRun run_cstr(const CstrExperiment& x, CstrController c);
// CM-SMC's loop with another law in place of Algorithm 1 (monitored the same way, layer x.cm.psi).
CstrRun run_cstr_with_law(const CstrExperiment& x, SlidingLaw& law);

}  // namespace smcv::analysis
