#pragma once
// A user's plant (plants/input_affine_plant.hpp) as the plant study runs it: its declarations, its
// field x' = f + g u on double, and its relative-degree form (plants/relative_degree.hpp) on double
// and on the interval type, each instantiated once here from the dynamics the user wrote once.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "numerics/interval.hpp"
#include "plants/expression_plant.hpp"
#include "plants/input_affine_plant.hpp"
#include "plants/relative_degree.hpp"

namespace smcv::analysis {

struct PlantModel {
  std::string name;
  std::vector<plants::Variable> states, parameters;
  plants::Variable output, input;
  // x' = f(x, p) + g(x, p) u (2.68); xdot has states.size() entries.
  std::function<void(const double* x, const double* p, double u, double* xdot)> field;
  std::function<plants::RelativeDegreeForm<double>(const double* x, const double* p)> form;
  std::function<plants::RelativeDegreeForm<numerics::Interval>(const numerics::Interval* x, const numerics::Interval* p)> enclosure;
};

template <plants::InputAffinePlant P>
PlantModel plant_model() {
  constexpr int n = P::kStates, np = P::kParameters;
  PlantModel m;
  m.name = P::name();
  for (const auto& v : P::states()) m.states.push_back(v);
  for (const auto& v : P::parameters()) m.parameters.push_back(v);
  m.output = P::output();
  m.input = P::input();
  m.field = [](const double* x, const double* p, double u, double* xdot) {
    std::array<double, n> xs;
    std::array<double, np> ps;
    std::copy(x, x + n, xs.begin());
    std::copy(p, p + np, ps.begin());
    const auto f = P::f(xs, ps), g = P::g(xs, ps);
    for (int i = 0; i < n; ++i) xdot[i] = f[i] + g[i] * u;
  };
  m.form = [](const double* x, const double* p) {
    std::array<double, n> xs;
    std::array<double, np> ps;
    std::copy(x, x + n, xs.begin());
    std::copy(p, p + np, ps.begin());
    return plants::relative_degree_form<P>(xs, ps);
  };
  m.enclosure = [](const numerics::Interval* x, const numerics::Interval* p) {
    std::array<numerics::Interval, n> xs;
    std::array<numerics::Interval, np> ps;
    std::copy(x, x + n, xs.begin());
    std::copy(p, p + np, ps.begin());
    return plants::relative_degree_form<P>(xs, ps);
  };
  return m;
}

// A plant written as expressions in a scenario file; the model's callables share it.
PlantModel plant_model(std::shared_ptr<const plants::ExpressionPlant> plant);

}  // namespace smcv::analysis
