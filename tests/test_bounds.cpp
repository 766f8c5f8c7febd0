#include <gtest/gtest.h>
#include <cstdio>
#include "core/math.hpp"
#include "proofs_check/csmc_bounds.hpp"
#include "proofs_check/psi_bound.hpp"
using namespace smcv;
TEST(Bounds, Prop16) {
  proofs_check::JointProblem pr;
  pr.mu_e = pr.params.eta_m * std::sqrt(2.0) / 100;
  pr.initial = {core::deg2rad(168.873-26.511), core::deg2rad(168.873-26.511), 0, 0};
  auto r = proofs_check::theorem14(pr);
  for (auto& h : r.hypotheses) if(!h.holds) printf("%s %s\n", h.id.c_str(), h.detail.c_str());
  printf("sigmaM %g tau1 %g erM %g deg erM* %g deg tau2 %g tf %g ydot %g deg/s eta %g [%g]\n", r.sigma_r_M.value, r.tau1.value,
    core::rad2deg(r.er_M.value), core::rad2deg(r.er_M_star.value), r.tau2.value, r.tf.value, core::rad2deg(r.ydot_bound.value), r.eta_dot_sup.value, r.eta_dot_sup.hi);
  printf("erM [%.17g %.17g]\n", r.er_M.lo, r.er_M.hi);
  proofs_check::OperatingBox box; box.mass_kg = {0, 100}; box.fv = {0, 0.4}; box.fs = {0, 0.8};
  auto b = proofs_check::psi_bracket(plants::TwoLinkParams{}, box);
  printf("psi %g %g | %g %g boxes %d %d\n", b.lower[0], b.upper[0], b.lower[1], b.upper[1], b.boxes[0], b.boxes[1]);
}
