#pragma once
// The sampled-data loop of one SISO scenario (Section 5.1.2 under Algorithm 2 or 3, Euler at dt,
// w = 0): a disturbance that holds piecewise-constant levels of Psi and Gamma, the property monitors
// of Theorems 8, 12 and 14 with their a priori tolerances, and the run's verdicts.
#include <vector>

#include "analysis/common/monitor.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"
#include "controllers/constrained_smc/csmc.hpp"
#include "core/random.hpp"
#include "core/records.hpp"
#include "core/types.hpp"

namespace smcv::analysis {

// What the runs are checked against, computed from the claimed scenario before any run.
struct SisoChecks {
  proofs_check::JointBounds bounds;        // Theorems 8, 12, 14 and Corollary 15 (theorem14)
  proofs_check::PlantBounds assumed;       // (5.34) as the law assumes it: a run outside verifies nothing
  controllers::QuadraticBound bound;       // the claimed constraint (5.151), which a variant's controller may not enforce
  Tolerance constraint, sigma_domain, er;  // robot_bounds' channel_tolerances, as for a robot joint
};
SisoChecks siso_checks(const SisoScenario& claimed);
// siso_checks, then every check before a run: the claims' hypotheses (Theorems 8-14), the initial box
// inside the domain of attraction (Corollary 15), each tolerance meaningful at dt (else
// core::InvalidParameter naming simulation.dt, unless accept_coarse_dt).
SisoChecks checked_siso(const SisoScenario& claimed, bool accept_coarse_dt);

// Psi and Gamma hold level k on steps [k hold_steps, (k + 1) hold_steps); the last level holds to the end.
struct SisoDisturbance {
  std::vector<double> psi, gamma;
  int hold_steps = 1;
  double psi_at(long long step) const { return psi[level(step)]; }
  double gamma_at(long long step) const { return gamma[level(step)]; }
  std::size_t level(long long step) const {
    return static_cast<std::size_t>(std::min<long long>(step / hold_steps, static_cast<long long>(psi.size()) - 1));
  }
};

// A campaign run's disturbance: levels uniform in the scenario's plant bounds, or (half of the runs)
// at the bounds (Psi = +-Psi_M, Gamma in {Gamma_m, Gamma_M}), one level per hold_steps of the horizon.
SisoDisturbance draw_disturbance(const SisoScenario& s, core::Rng& rng);

// Held over one sampling interval of a SISO run: the controller's u and the plant's Psi and Gamma.
struct SisoHeld {
  double u = 0, psi = 0, gamma = 0;
};
// The loop's field in the state (er, y'): er' = -y' (w constant) and (5.33).
core::Vec2 siso_field(const core::Vec2& x, const SisoHeld& h);
// Algorithm 2 or 3's u at the state (er, y'), on eta_ci = l - eps_ci of the bound (5.151) and its rate (5.166).
double siso_input(controllers::Csmc& ctrl, const SisoScenario& s, const core::Vec2& x);

struct SisoStart {
  double er = 0, ydot = 0;
};

struct SisoRun {
  std::vector<core::Verdict> verdicts;
  bool assumptions_hold = true;
  std::string assumption_detail;
  bool passed = false;                    // every verdict holds (within tolerance) and the assumptions hold
  std::vector<double> er, ydot, sigma_r;  // the states of steps 0 .. steps, if a trace was asked for
};

// One run of `simulated` (the claimed scenario, or a variant of its controller) from `start` under `d`,
// checked against `checks` (of the claimed scenario).
SisoRun simulate_siso(const SisoScenario& simulated, const SisoChecks& checks, const SisoStart& start,
                      const SisoDisturbance& d, bool trace = false);

}  // namespace smcv::analysis
