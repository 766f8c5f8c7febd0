#pragma once
// The three-tank water system of Section 4.1.3 (Hou and Jin, 2011), (4.43)-(4.50):
//
//   SA h1' = Q1 - Q13 - Q10,   SA h3' = Q13 - Q32,   SA h2' = Q2 + Q32 - Q20               (4.43)-(4.45)
//   Q13 = g1 Sn sgn(h1 - h3) sqrt(2 g |h1 - h3|),  Q32 = g3 Sn sgn(h3 - h2) sqrt(2 g |h3 - h2|)  (4.46)-(4.47)
//   Q20 = g2 Sn sgn(h2) sqrt(2 g |h2|),             Q10 = g2 Sn sgn(h1) sqrt(2 g |h1|)          (4.48)-(4.49)
//
// (4.49) prints gamma2 for the outflow of tank 1 as for tank 2; Table 4.1 lists gamma1..gamma3 with
// gamma1 on the connection 1-3 (4.46), so nothing in the text shows it is a typo: kept as printed.
// State h = (h1, h2, h3) [m] (the outputs, all measured), input Q = (Q1, Q2) [m^3/s] with
// 0 <= Qi <= Qmax (4.50). Time in seconds; the thesis discretizes with Euler at Ts = 1 s.
#include <vector>

#include "core/records.hpp"
#include "core/types.hpp"

namespace smcv::plants {

// No default is a thesis value (Table 4.1 is in the scenarios and tests): a default set fails check().
struct ThreeTankParams {
  double SA = 0;        // section of the cylinders [m^2]
  double Sn = 0;        // section of the connections [m^2]
  double h_max = 0;     // maximum liquid level [m]
  double Q_max = 0;     // maximum supply flow rate [m^3/s], (4.50)
  double gamma1 = 0;    // outflow coefficient of the connection 1-3, (4.46)
  double gamma2 = 0;    // outflow coefficient of tanks 2 and 1, (4.48)-(4.49)
  double gamma3 = 0;    // outflow coefficient of the connection 3-2, (4.47)
};

// All finite and > 0.
std::vector<core::Hypothesis> check(const ThreeTankParams& p);

constexpr double kWaterGravity = 9.81;   // [m/s^2]

// h' of (4.43)-(4.49) for levels h = (h1, h2, h3) and inflows Q = (Q1, Q2).
core::Vec3 three_tank_rates(const ThreeTankParams& p, const core::Vec3& h, const core::Vec2& Q);

// One Euler step of length Ts (as in the thesis), the inflows first limited to [0, Qmax] (4.50).
core::Vec3 three_tank_step(const ThreeTankParams& p, const core::Vec3& h, const core::Vec2& Q, double Ts);

// (4.50): each inflow clamped to [0, Qmax].
core::Vec2 limit_inflows(const ThreeTankParams& p, const core::Vec2& Q);

}  // namespace smcv::plants
