#pragma once
// Section 4.2.3's parameters for the tests (the scenario scenarios/cstr_cm_smc.yaml holds the same).
#include "analysis/studies/cm_smc/cstr_experiment.hpp"

namespace smcv_test {

inline smcv::analysis::CstrExperiment section423(double scale, double time_unit_s) {
  using namespace smcv;
  analysis::CstrExperiment x;
  x.plant = plants::cstr_nominal();
  x.x0 = {0.875, 325};
  x.shape = {2, 1, 3, 2};
  x.kalman = {0.01, 0.001, 1e10, 1.0};
  x.pc.np = 20;
  x.pc.nc = 19;
  x.pc.L = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
  x.pc.Q_cont = Eigen::MatrixXd::Identity(1, 1);
  x.pc.R_cont = 0.001 * Eigen::MatrixXd::Identity(1, 1);
  x.pc.u_min = Eigen::VectorXd::Constant(1, -50);
  x.pc.u_max = Eigen::VectorXd::Constant(1, 50);
  x.pc.fallback_u = Eigen::VectorXd::Zero(1);
  x.pc.algorithm = controllers::QpAlgorithm::kBleic;
  x.pc.tolerance = 1e-10;
  x.cm = {0.5, 1, 10, 10, 20, 50};
  x.asmc = {1, 10, 2, 100, 20, 0, 50};
  x.huang = {10, 20, 50};
  x.lambda = 0.05;
  x.Ts_s = 1;
  x.substeps = 100;
  x.training_min = 20;
  x.run_min = 15;
  x.training = {100, 2 * 3.14159265358979323846 / 3000, 2 * 3.14159265358979323846 / 50, 0.5, 2.5, 41};
  x.references = {{4, 0.80}, {8, 0.75}, {12, 0.70}, {15, 0.85}};
  x.concentration_scale = scale;
  x.controller_time_unit_s = time_unit_s;
  x.box = {0.5, 1.0, 300, 370};
  x.box_cells = 16;
  x.excursion_r1 = 0.02;
  x.excursion_r2 = 4;
  return x;
}

}  // namespace smcv_test
