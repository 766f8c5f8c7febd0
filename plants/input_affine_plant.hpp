#pragma once
// A plant the user brings, in the class of Section 2.1.2 and 5.1.2: the input-affine single-input
// system x' = f(x, p) + g(x, p) u (2.68), (5.28) with control variable y_r = h(x, p) (2.69), (5.29),
// parameters p known only by a box. The dynamics are written once, as templates on the scalar type,
// so the suite evaluates them on double (runs), on the certified interval type (bounds over boxes)
// and on Dual numbers (the Lie derivatives of relative_degree.hpp). In the dynamics, use + - * /,
// and sin, cos, exp, log, sqrt, square after `using namespace smcv::plant_math;` (core/dual.hpp); the
// dynamics must be smooth on the operating box (a branch or |.| has no Lie derivative).
//
//   struct MyPlant {
//     static constexpr int kStates = 2, kParameters = 1;
//     static std::string name();
//     static std::array<plants::Variable, kStates> states();        // names, units, the operating box
//     static std::array<plants::Variable, kParameters> parameters(); // names, units, nominal, uncertainty box
//     static plants::Variable output();                             // y_r's name and unit
//     static plants::Variable input();                              // u's name, unit and |u| limit
//     template <class T> static std::array<T, kStates> f(const std::array<T, kStates>& x, const std::array<T, kParameters>& p);
//     template <class T> static std::array<T, kStates> g(const std::array<T, kStates>& x, const std::array<T, kParameters>& p);
//     template <class T> static T h(const std::array<T, kStates>& x, const std::array<T, kParameters>& p);
//   };
//
// examples/gantry_crane/ is one, walked through in docs/own-plant.md.
#include <array>
#include <concepts>
#include <string>

namespace smcv::plants {

// A state, parameter, output or input: its name (an identifier: it is a scenario key), unit, meaning
// and range: a state's operating box (where the bounds are computed and a run must stay), a
// parameter's uncertainty box and nominal value, the input's limit |u| <= hi (lo = -hi).
struct Variable {
  std::string name, unit, meaning;
  double lo = 0, hi = 0;
  double nominal = 0;   // parameters: the value of the nominal model
};

template <class P>
concept InputAffinePlant =
    requires {
      { P::kStates } -> std::convertible_to<int>;
      { P::kParameters } -> std::convertible_to<int>;
      { P::name() } -> std::convertible_to<std::string>;
      { P::states() } -> std::same_as<std::array<Variable, P::kStates>>;
      { P::parameters() } -> std::same_as<std::array<Variable, P::kParameters>>;
      { P::output() } -> std::same_as<Variable>;
      { P::input() } -> std::same_as<Variable>;
    } &&
    requires(const std::array<double, P::kStates>& x, const std::array<double, P::kParameters>& p) {
      { P::f(x, p) } -> std::same_as<std::array<double, P::kStates>>;
      { P::g(x, p) } -> std::same_as<std::array<double, P::kStates>>;
      { P::h(x, p) } -> std::same_as<double>;
    };

}  // namespace smcv::plants
