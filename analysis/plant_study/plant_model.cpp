#include "analysis/plant_study/plant_model.hpp"

namespace smcv::analysis {

PlantModel plant_model(std::shared_ptr<const plants::ExpressionPlant> e) {
  PlantModel m;
  m.name = e->name;
  m.states = e->states;
  m.parameters = e->parameters;
  m.output = e->output;
  m.input = e->input;
  const std::size_t n = e->states.size(), np = e->parameters.size();
  m.field = [e, n, np](const double* x, const double* p, double u, double* xdot) {
    const std::vector<double> xs(x, x + n), ps(p, p + np);
    const auto f = e->f(xs, ps), g = e->g(xs, ps);
    for (std::size_t i = 0; i < n; ++i) xdot[i] = f[i] + g[i] * u;
  };
  m.form = [e, n, np](const double* x, const double* p) {
    return plants::relative_degree_form(*e, std::vector<double>(x, x + n), std::vector<double>(p, p + np));
  };
  m.enclosure = [e, n, np](const numerics::Interval* x, const numerics::Interval* p) {
    return plants::relative_degree_form(*e, std::vector<numerics::Interval>(x, x + n), std::vector<numerics::Interval>(p, p + np));
  };
  return m;
}

}  // namespace smcv::analysis
