#include "analysis/plant_study/plant_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smcv::analysis {

using numerics::Interval;

namespace {

using Form = plants::RelativeDegreeForm<double>;
using FormEnclosure = plants::RelativeDegreeForm<Interval>;

proofs_check::SupremumBracket bracket_of(const PlantModel& m, const proofs_check::Box& box, std::size_t n,
                                         double (*point)(const Form&), Interval (*enclosure)(const FormEnclosure&),
                                         unsigned long long seed) {
  proofs_check::BoxFunction f;
  f.at = [&m, n, point](const std::vector<double>& z) { return point(m.form(z.data(), z.data() + n)); };
  f.over = [&m, n, enclosure](const std::vector<Interval>& z) { return enclosure(m.enclosure(z.data(), z.data() + n)); };
  proofs_check::BracketOptions o;
  o.seed = seed;
  return proofs_check::supremum_bracket(f, box, o);
}

Interval magnitude(const Interval& v) { return Interval(0.0, std::max(-v.lower(), v.upper())); }

}  // namespace

PlantBracket plant_bracket(const PlantModel& m, const BoxRanges& states, const BoxRanges& parameters, unsigned long long seed) {
  proofs_check::Box box;
  for (const auto* ranges : {&states, &parameters})
    for (const auto& r : *ranges) box.lo.push_back(r[0]), box.hi.push_back(r[1]);
  const std::size_t n = states.size();
  PlantBracket b;
  b.psi = bracket_of(m, box, n, [](const Form& f) { return std::abs(f.psi); },
                     [](const FormEnclosure& f) { return magnitude(f.psi); }, seed);
  b.gamma_max = bracket_of(m, box, n, [](const Form& f) { return f.gamma; }, [](const FormEnclosure& f) { return f.gamma; }, seed);
  b.gamma_min = bracket_of(m, box, n, [](const Form& f) { return -f.gamma; }, [](const FormEnclosure& f) { return -f.gamma; }, seed);
  b.lg_h = bracket_of(m, box, n, [](const Form& f) { return std::abs(f.Lg_h); },
                      [](const FormEnclosure& f) { return magnitude(f.Lg_h); }, seed);
  return b;
}

proofs_check::InitialSet initial_enclosure(const PlantModel& m, double w, const BoxRanges& start, const BoxRanges& parameters) {
  std::vector<Interval> x, p;
  for (const auto& r : start) x.emplace_back(r[0], r[1]);
  for (const auto& r : parameters) p.emplace_back(r[0], r[1]);
  const FormEnclosure e = m.enclosure(x.data(), p.data());
  const Interval er = Interval(w) - e.y;
  return {er.lower(), er.upper(), e.ydot.lower(), e.ydot.upper()};
}

double input_bound(const SisoScenario& l, double tolerance, double er_lo, double er_hi, int er_cells, int ydot_cells) {
  const proofs_check::LoopEnclosure loop(l.params, l.ideal, l.bound, l.plant, l.dt);
  double worst = 0;
  for (int i = 0; i < er_cells; ++i) {
    const double a = er_lo + (er_hi - er_lo) * i / er_cells, b = er_lo + (er_hi - er_lo) * (i + 1) / er_cells;
    const Interval er(a, b);
    const double top = proofs_check::bound_enclosure(l.bound, er).upper() + tolerance;
    for (int j = 0; j < ydot_cells; ++j) {
      const Interval ydot(-top + 2 * top * j / ydot_cells, -top + 2 * top * (j + 1) / ydot_cells);
      const Interval u = loop.control({er, ydot});
      const double m = std::max(-u.lower(), u.upper());
      if (!std::isfinite(m)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, m);
    }
  }
  return worst;
}

std::array<double, 2> error_range(const PlantModel& m, double w, const BoxRanges& parameters) {
  std::vector<Interval> x, p;
  for (const auto& v : m.states) x.emplace_back(v.lo, v.hi);
  for (const auto& r : parameters) p.emplace_back(r[0], r[1]);
  const Interval er = Interval(w) - m.enclosure(x.data(), p.data()).y;
  return {er.lower(), er.upper()};
}

}  // namespace smcv::analysis
