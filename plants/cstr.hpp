#pragma once
// Continuous stirred tank reactor of Section 3.5, (3.101)-(3.105), parameters of Table 3.1.
//
// Time unit: the model's rates are per minute (q in l/min, k0 and UA per minute), so the suite
// keeps time in minutes everywhere inside the model. The sampling time Ts = 0.1 s is 1/600 min;
// the training input (3.112) takes t = Ts k in seconds (period 8 * 60 s = 8 min); the training
// span is 60 min = 36 000 samples and each test step response 6 min = 3 600 samples.
//
//   x1' = q/V (CAf - x1) - k0 x1 exp(-E/(R x2))
//   x2' = a(x) + UA/(V rho Cp) (u + Teq,c - x2),
//   a(x) = q/V (Tf - x2) + (-dH) k0 x1 exp(-E/(R x2)) / (rho Cp)                       (3.101)
//   x_{k+1} = x_k + Ts f(x_k, u_k)                                                     (3.102)
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/random.hpp"
#include "core/types.hpp"

namespace smcv::plants {

struct CstrParams {        // Table 3.1, nominal column
  double V = 100;          // tank volume [l]
  double q = 100;          // feed flow rate [l/min]
  double CAf = 1;          // feed concentration [mol/l]
  double Tf = 350;         // feed temperature [K]
  double rho = 1000;       // density [g/l]
  double minus_dH = 5e4;   // -Delta H [J/mol]
  double E_R = 8750;       // E / R [K]
  double k0 = 7.2e10;      // frequency factor [1/min]
  double UA = 5e4;         // heat transfer [J/(min K)]
  double Cp = 0.239;       // specific heat [J/(g K)]
  double Teq_c = 300;      // cooling temperature [K] (not varied by the training models)
};

CstrParams cstr_nominal();   // Table 3.1, "Nominal"
CstrParams cstr_real();      // Table 3.1, "Real": the test system

// The ten varied parameters by name (Teq_c is fixed), for (3.95) and reports.
inline constexpr std::array<std::pair<const char*, double CstrParams::*>, 10> kCstrVaried{{
    {"V", &CstrParams::V},       {"q", &CstrParams::q},         {"CAf", &CstrParams::CAf},
    {"Tf", &CstrParams::Tf},     {"rho", &CstrParams::rho},     {"minus_dH", &CstrParams::minus_dH},
    {"E_R", &CstrParams::E_R},   {"k0", &CstrParams::k0},       {"UA", &CstrParams::UA},
    {"Cp", &CstrParams::Cp}}};

// A training model (3.95): each varied parameter drawn from U((1 - r/100) p, (1 + r/100) p).
CstrParams cstr_training_model(const CstrParams& nominal, double percent, core::Rng& rng);

constexpr double kCstrTsMin = 0.1 / 60.0;   // Ts = 0.1 s in minutes

// f(x, u) of (3.101), per minute: the input-affine form f~(x) + g u of (4.76), one model for both
// chapters. Chapter 3's u is the coolant temperature offset of (3.101); Section 4.2.3's u is the
// change of the coolant stream temperature Delta Tc (|Delta Tc| <= 50 K is the scenario's limit).
core::Vec2 cstr_rates(const CstrParams& p, const core::Vec2& x, double u);
// f~(x) of (4.76): the rates with u = 0.
core::Vec2 cstr_drift(const CstrParams& p, const core::Vec2& x);
// g of (4.76): (0, UA / (V rho Cp)) [K per minute per K].
core::Vec2 cstr_input_gain(const CstrParams& p);
// Its Jacobian df/dx (Appendix A.1, derived here):
//   df1/dx1 = -q/V - k,                 df1/dx2 = -k0 x1 e E/R / x2^2,
//   df2/dx1 = (-dH) k / (rho Cp),       df2/dx2 = -q/V + (-dH) k0 x1 e E/R / (x2^2 rho Cp) - UA/(V rho Cp),
// with e = exp(-E/(R x2)) and k = k0 e.
core::Mat2 cstr_jacobian(const CstrParams& p, const core::Vec2& x);

// (3.102) and its Jacobian (A.3): Jd = I + Ts J.
inline core::Vec2 cstr_step(const CstrParams& p, const core::Vec2& x, double u, double ts_min = kCstrTsMin) {
  return x + ts_min * cstr_rates(p, x, u);
}
inline core::Mat2 cstr_step_jacobian(const CstrParams& p, const core::Vec2& x, double ts_min = kCstrTsMin) {
  return core::Mat2::Identity() + ts_min * cstr_jacobian(p, x);
}

// Initial state (3.105).
inline core::Vec2 cstr_x0() { return {0.875, 325.0}; }

// Training input (3.112) at sample k: 2 sin(2 pi / (8 * 60) Ts k) + 1, Ts k in seconds.
inline double cstr_training_input(long k) {
  return 2.0 * std::sin(2.0 * std::numbers::pi / (8.0 * 60.0) * 0.1 * static_cast<double>(k)) + 1.0;
}

}  // namespace smcv::plants
