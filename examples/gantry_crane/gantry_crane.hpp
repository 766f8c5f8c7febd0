#pragma once
// A gantry crane: a trolley of mass M on a rail, driven by a force F, with a load of mass m hanging
// from it on a rope of length l (a point mass, rigid massless rope, viscous rail friction b).
// States x = (p, v, theta, omega): the trolley's position and velocity, the rope's angle from the
// vertical and its rate. From the Lagrange equations
//   (M + m) p'' + m l (theta'' cos theta - omega^2 sin theta) = F - b v
//   l theta'' + p'' cos theta + g sin theta = 0
// eliminating theta'':
//   p''     = (F - b v + m sin theta (g cos theta + l omega^2)) / (M + m sin^2 theta)
//   theta'' = -(p'' cos theta + g sin theta) / l
// so x' = f(x) + g(x) F with g = (0, 1/D, 0, -cos theta / (l D)), D = M + m sin^2 theta. The output is
// the trolley's position y_r = p: relative degree two, Psi = f_v, Gamma = 1/D (the load's swing is
// the internal dynamics). No example of the thesis covers it.
#include <array>
#include <string>

#include "core/dual.hpp"
#include "plants/input_affine_plant.hpp"

struct GantryCrane {
  static constexpr int kStates = 4, kParameters = 4;
  static constexpr double kGravity = 9.81;   // [m/s^2]

  static std::string name() { return "gantry crane (trolley position)"; }

  // The operating box: a run that leaves it verifies nothing (the bounds hold inside it).
  static std::array<smcv::plants::Variable, kStates> states() {
    return {{{"p", "m", "trolley position", -1.0, 3.0},
             {"v", "m/s", "trolley velocity", -0.6, 0.6},
             {"theta", "rad", "rope angle from the vertical", -0.35, 0.35},
             {"omega", "rad/s", "rope angular rate", -1.0, 1.0}}};
  }
  // Nominal values and the uncertainty box: the load is not known to the controller.
  static std::array<smcv::plants::Variable, kParameters> parameters() {
    return {{{"M", "kg", "trolley mass", 9.0, 11.0, 10.0},
             {"m", "kg", "load mass", 0.5, 4.0, 2.0},
             {"l", "m", "rope length", 0.8, 1.2, 1.0},
             {"b", "kg/s", "viscous rail friction", 0.5, 2.0, 1.0}}};
  }
  static smcv::plants::Variable output() { return {"p", "m", "trolley position"}; }
  static smcv::plants::Variable input() { return {"F", "N", "force on the trolley", -80.0, 80.0}; }

  template <class T>
  static T denominator(const std::array<T, kStates>& x, const std::array<T, kParameters>& q) {
    using namespace smcv::plant_math;
    return q[0] + q[1] * square(sin(x[2]));
  }
  template <class T>
  static std::array<T, kStates> f(const std::array<T, kStates>& x, const std::array<T, kParameters>& q) {
    using namespace smcv::plant_math;
    const T s = sin(x[2]), c = cos(x[2]);
    const T a = (q[1] * s * (kGravity * c + q[2] * square(x[3])) - q[3] * x[1]) / denominator(x, q);
    return {x[1], a, x[3], -(a * c + kGravity * s) / q[2]};
  }
  template <class T>
  static std::array<T, kStates> g(const std::array<T, kStates>& x, const std::array<T, kParameters>& q) {
    using namespace smcv::plant_math;
    const T d = denominator(x, q);
    return {T(0.0), 1.0 / d, T(0.0), -cos(x[2]) / (q[2] * d)};
  }
  template <class T>
  static T h(const std::array<T, kStates>& x, const std::array<T, kParameters>&) {
    return x[0];
  }
};
