#pragma once
// One run of a user's plant under Algorithm 2 or 3: the controller samples y_r = h and y_r' = L_f h
// (5.29) and holds u over dt, the plant x' = f + g u (2.68) is integrated by RK4 over each interval
// with its parameters p, and the run is checked against the claims of Theorems 8, 12 and 14 (the
// same monitors and a priori tolerances as the SISO family, siso_csmc/simulation.hpp). The theorems
// cover the run only while its assumptions hold: x inside the operating box (where the bracket of
// (5.34) was certified), Psi and Gamma within the law's (5.34), |u| within the input limit, the start
// inside the start box; a run that leaves them verifies nothing.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/plant_study/plant_scenario.hpp"
#include "analysis/studies/siso_csmc/simulation.hpp"

namespace smcv::analysis {

struct PlantSetup {
  std::vector<double> x0, p;
};

// Campaign run `index`: x(0) uniform in the start box and p in the parameter box, or (half of the runs)
// p at a vertex of the parameter box, from make_rng(seed, index).
PlantSetup draw_plant_run(const PlantScenario& s, unsigned long long seed, int index);

struct PlantTrace {
  std::vector<double> t, y, ydot, u, sigma_r, l;
};

// What every run on a user's plant assumes, whatever its law: the start inside the start box, the state
// inside the operating box (where the brackets are certified: `where` names them), |u| within the input
// limit. The first failure is the run's detail; a run whose assumptions fail verifies nothing.
class PlantAssumptions {
 public:
  PlantAssumptions(const PlantModel& m, const PlantScenario& s, const PlantSetup& setup, std::string where);
  // At sampling instant t: x, and the input u held after it (`held`: false at the last instant).
  void observe(const Eigen::VectorXd& x, double u, double t, bool held);
  void fail(std::string why);
  // The run's verdicts, its assumptions and whether it passed (no verdict violated, assumptions held).
  void finish(SisoRun& r, std::vector<core::Verdict> verdicts) const;
  bool hold() const { return hold_; }
  const std::string& detail() const { return detail_; }

 private:
  const PlantModel& m_;
  std::string where_;
  bool hold_ = true;
  std::string detail_;
};

// The plant's field x' = f + g u at x for the parameters p (Eigen vectors for the sampled loop).
Eigen::VectorXd plant_field(const PlantModel& m, const double* p, const Eigen::VectorXd& x, double u);

// `simulated`: the claimed scenario, or a variant of its controller; `checks`: of the claimed scenario.
SisoRun simulate_plant(const PlantModel& m, const PlantScenario& simulated, const SisoChecks& checks, const PlantSetup& setup,
                       PlantTrace* trace = nullptr);

}  // namespace smcv::analysis
