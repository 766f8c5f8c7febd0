#pragma once
// Parameters of the constrained SMC of Section 5.1.3 (Algorithms 2 and 3), Table 5.3 names.
#include <array>
#include <utility>
#include <vector>

#include "core/records.hpp"

namespace smcv::controllers {

// No default is a thesis example (Table 5.3 is in scenarios/prop16_A_to_B.yaml and
// tests/thesis_params.hpp): a default-constructed set fails check().
struct CsmcParams {
  double mu_r = 0;           // reaching rate of sigma_r, (5.44)
  double mu_c = 0;           // reaching rate of sigma_ci (both constraints), (5.49)
  double mu_alpha = 0;       // mu_alpha of alpha = eta_dot_M / eta_m + mu_alpha, (5.41)
  double beta = 0;           // terminal manifold gain, (5.39)
  double gamma = 0;          // terminal manifold exponent, 0 < gamma < 1, (5.39)
  double eps_r = 0;          // boundary layer width around sigma_r = 0, (5.56)
  double eps_c = 0;          // boundary layer width around sigma_ci = 0 (both), (5.57)
  double eta_dot_M = 0;      // bound of |d eta_ci / dt|, (5.38)
  double eta_m = 0;          // lower bound of eta_ci, (5.37)
  double Psi_M = 0;          // uncertainty bound |Psi| <= Psi_M, (5.34)
  double Gamma_m = 0;        // 0 < Gamma_m <= Gamma, (5.34)
  double Gamma_M = 0;        // Gamma <= Gamma_M, (5.34)
  // |er|^(gamma-1) in the gain of (5.46)-(5.57) is singular at er = 0; the gain is evaluated at
  // max(|er|, er_floor). With gamma = 0.8 and er_floor = 1e-12 rad the factor is at most 251.
  double er_floor = 1e-12;
};

// The user-set fields by their Table 5.3 names: scenario keys, finiteness checks and messages
// all read this one list.
inline constexpr std::array<std::pair<const char*, double CsmcParams::*>, 12> kCsmcFields{{
    {"mu_r", &CsmcParams::mu_r},           {"mu_c", &CsmcParams::mu_c},
    {"mu_alpha", &CsmcParams::mu_alpha},   {"beta", &CsmcParams::beta},
    {"gamma", &CsmcParams::gamma},         {"eps_r", &CsmcParams::eps_r},
    {"eps_c", &CsmcParams::eps_c},         {"eta_dot_M", &CsmcParams::eta_dot_M},
    {"eta_m", &CsmcParams::eta_m},         {"Psi_M", &CsmcParams::Psi_M},
    {"Gamma_m", &CsmcParams::Gamma_m},     {"Gamma_M", &CsmcParams::Gamma_M}}};

// alpha of (5.41).
inline double alpha(const CsmcParams& p) { return p.eta_dot_M / p.eta_m + p.mu_alpha; }

// Every assumption on the parameters alone, with its equation: (5.34), (5.37), (5.38), (5.39),
// (5.41), (5.44), (5.49), (5.56), (5.57), and mu_c >= mu_r of Theorem 12.
std::vector<core::Hypothesis> check(const CsmcParams& p);

}  // namespace smcv::controllers
