#pragma once
// Bracket of sup |Psi_j| for the robot under computed torque (5.152)-(5.156):
//   Psi = B(q)^-1 (xi(q, Fy) - fv q' - fs sgn(q')),
// over an operating box (joint angles, |q'_j| <= the largest constraint bound, payload and
// friction ranges). Ipopt finds a local maximum (a lower bound, with its maximizer); interval
// branch-and-bound over (q1, q2) proves an upper bound.
#include <array>

#include "plants/two_link_robot.hpp"

namespace smcv::proofs_check {

struct OperatingBox {
  std::array<double, 2> q1{-3.141592653589793, 3.141592653589793};   // [rad]
  std::array<double, 2> q2{-3.141592653589793, 3.141592653589793};   // [rad]
  double qdot_max = 1.2217304763960306;                              // |q'_j| <= [rad/s]
  std::array<double, 2> mass_kg{0, 0};
  std::array<double, 2> fv{0.2, 0.2};
  std::array<double, 2> fs{0.4, 0.4};
};

struct PsiBracket {
  std::array<double, 2> lower{};                      // attained values (Ipopt local maxima)
  std::array<std::array<double, 7>, 2> maximizer{};   // (q1, q2, q1', q2', m, fv, fs)
  std::array<double, 2> upper{};                      // certified upper bounds
  std::array<int, 2> boxes{};                         // boxes the branch-and-bound evaluated
};

// Psi_j at one point of the operating box (true sgn, sgn(0) = 0).
double psi(const plants::TwoLinkParams& p, int j, const std::array<double, 7>& x);

// `relative_gap`: branch-and-bound stops when upper <= lower (1 + relative_gap).
PsiBracket psi_bracket(const plants::TwoLinkParams& p, const OperatingBox& box,
                       double relative_gap = 1e-3);

}  // namespace smcv::proofs_check
