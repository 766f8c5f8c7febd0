#include "proofs_check/plant/supremum_bracket.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "numerics/ipopt_problem.hpp"

namespace smcv::proofs_check {

using numerics::Interval;

namespace {

struct Cell {
  std::vector<double> lo, hi;
  double upper = 0;
  bool operator<(const Cell& o) const { return upper < o.upper; }
};

double upper_over(const BoxFunction& f, const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<Interval> b(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) b[i] = Interval(lo[i], hi[i]);
  const double u = f.over(b).upper();
  return std::isnan(u) ? std::numeric_limits<double>::infinity() : u;
}

// Ipopt from `x` over the box, central differences scaled to the box's widths; `x` and `best`
// move only to a point whose value is higher.
void polish(const BoxFunction& f, const Box& box, std::vector<double>& x, double& best) {
  const std::size_t n = x.size();
  numerics::DenseNlp nlp;
  nlp.x_lower = box.lo, nlp.x_upper = box.hi, nlp.x_start = x;
  nlp.objective = [&](const double* z) { return -f.at(std::vector<double>(z, z + n)); };
  nlp.gradient = [&](const double* z, double* g) {
    std::vector<double> a(z, z + n);
    for (std::size_t i = 0; i < n; ++i) {
      const double h = 1e-7 * std::max(box.hi[i] - box.lo[i], 1e-12);
      std::vector<double> lo = a, hi = a;
      lo[i] = std::max(box.lo[i], a[i] - h), hi[i] = std::min(box.hi[i], a[i] + h);
      g[i] = hi[i] > lo[i] ? -(f.at(hi) - f.at(lo)) / (hi[i] - lo[i]) : 0.0;
    }
  };
  const numerics::IpoptSummary s = numerics::solve_with_ipopt(nlp, 1e-10);
  if (s.x.size() != n) return;
  std::vector<double> y = s.x;
  for (std::size_t i = 0; i < n; ++i) y[i] = std::clamp(y[i], box.lo[i], box.hi[i]);
  const double v = f.at(y);
  if (v > best) best = v, x = y;
}

}  // namespace

SupremumBracket supremum_bracket(const BoxFunction& f, const Box& box, const BracketOptions& o) {
  const std::size_t n = box.lo.size();
  if (n == 0 || box.hi.size() != n) throw core::InvalidParameter("supremum_bracket: an empty box");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(box.lo[i]) || !std::isfinite(box.hi[i]) || box.lo[i] > box.hi[i])
      throw core::InvalidParameter(fmt::format("supremum_bracket: coordinate {} = [{}, {}] is not a finite range lo <= hi",
                                               i, box.lo[i], box.hi[i]));
  SupremumBracket r;
  // Samples: the centre, then seeded uniform points; the best is polished by Ipopt.
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = 0.5 * (box.lo[i] + box.hi[i]);
  r.argmax = x, r.attained = f.at(x);
  core::Rng rng = core::make_rng(o.seed, 0);
  for (int k = 0; k < o.samples; ++k) {
    for (std::size_t i = 0; i < n; ++i) x[i] = core::uniform(rng, box.lo[i], box.hi[i]);
    if (const double v = f.at(x); v > r.attained) r.attained = v, r.argmax = x;
  }
  polish(f, box, r.argmax, r.attained);

  std::priority_queue<Cell> queue;
  queue.push({box.lo, box.hi, upper_over(f, box.lo, box.hi)});
  r.boxes = 1;
  auto gap = [&] { return o.relative_gap * std::max(std::abs(r.attained), o.scale); };
  while (queue.top().upper > r.attained + gap() && r.boxes < o.max_boxes) {
    const Cell c = queue.top();
    queue.pop();
    std::size_t split = 0;   // the widest side relative to the box's own
    double widest = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = (c.hi[i] - c.lo[i]) / std::max(box.hi[i] - box.lo[i], 1e-300);
      if (w > widest) widest = w, split = i;
    }
    const double mid = 0.5 * (c.lo[split] + c.hi[split]);
    for (int side = 0; side < 2; ++side) {
      Cell child = c;
      (side == 0 ? child.hi : child.lo)[split] = mid;
      child.upper = upper_over(f, child.lo, child.hi);
      for (std::size_t i = 0; i < n; ++i) x[i] = 0.5 * (child.lo[i] + child.hi[i]);
      if (const double v = f.at(x); v > r.attained) r.attained = v, r.argmax = x;
      queue.push(std::move(child));
      ++r.boxes;
    }
  }
  r.certified = queue.top().upper;
  if (!(r.certified >= r.attained))   // an enclosure holds every value it encloses: never widened to fit
    throw std::logic_error(fmt::format("supremum_bracket: the enclosure's upper end {} is below the value {} the function "
                                       "takes in it", r.certified, r.attained));
  r.converged = r.certified <= r.attained + gap();
  return r;
}

}  // namespace smcv::proofs_check
