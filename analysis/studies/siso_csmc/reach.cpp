#include "analysis/studies/siso_csmc/reach.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <functional>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "analysis/common/interrupt.hpp"
#include "analysis/common/parallel_for.hpp"
#include "analysis/common/progress.hpp"
#include "analysis/common/sampled_loop.hpp"
#include "analysis/studies/siso_csmc/falsify.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

using numerics::Interval;
using proofs_check::StateBox;

proofs_check::StateBox Paving::box(std::size_t k) const {
  const auto [i, j] = cells[k];
  return {Interval(static_cast<double>(i) * h_er, static_cast<double>(i + 1) * h_er),
          Interval(static_cast<double>(j) * h_ydot, static_cast<double>(j + 1) * h_ydot)};
}

bool Paving::contains(double er, double ydot) const {
  const double fi = er / h_er, fj = ydot / h_ydot;
  for (const long long i : {static_cast<long long>(std::floor(fi)), static_cast<long long>(std::ceil(fi)) - 1})
    for (const long long j : {static_cast<long long>(std::floor(fj)), static_cast<long long>(std::ceil(fj)) - 1})
      if (std::binary_search(cells.begin(), cells.end(), std::pair{i, j})) return true;
  return false;
}

bool cover(const StateBox& b, double h_er, double h_ydot, std::vector<std::pair<long long, long long>>& out, long long limit) {
  const double fi0 = std::floor(b.er.lower() / h_er), fi1 = std::floor(b.er.upper() / h_er);
  const double fj0 = std::floor(b.ydot.lower() / h_ydot), fj1 = std::floor(b.ydot.upper() / h_ydot);
  constexpr double kIndexRange = 1e15;   // cell indices stay exact and far inside long long
  for (double v : {fi0, fi1, fj0, fj1})
    if (!(std::abs(v) < kIndexRange)) return false;
  if ((fi1 - fi0 + 1) * (fj1 - fj0 + 1) > static_cast<double>(limit)) return false;
  const auto i0 = static_cast<long long>(fi0), i1 = static_cast<long long>(fi1);
  const auto j0 = static_cast<long long>(fj0), j1 = static_cast<long long>(fj1);
  for (long long i = i0; i <= i1; ++i)
    for (long long j = j0; j <= j1; ++j) out.emplace_back(i, j);
  return true;
}

double reach_memory_bound_bytes(const SisoScenario& s, int threads) {
  constexpr double kCell = sizeof(std::pair<long long, long long>);
  return kCell * static_cast<double>(s.max_boxes) * (10.0 + 5.0 * threads) + 1e3 * static_cast<double>(s.reach_steps);
}

PavingStep step_paving(const Paving& p, int split, int steps, const BoxMap& f, const BoxMargin& margin, int threads,
                       long long max_cells) {
  // Chunks of cells, each with its own results, joined in chunk order: the same for any thread count.
  const std::size_t chunks = std::min<std::size_t>(p.cells.size(), 64);
  std::vector<PavingStep> part(chunks);
  // Memory: finished chunks hold at most 8 max_cells cells in all, a running one at most 5 max_cells.
  const auto limit = static_cast<std::size_t>(std::min<long long>(max_cells, 1LL << 40));
  std::atomic<std::size_t> finished_cells{0};
  parallel_for(chunks, threads, [&](std::size_t c) {
    PavingStep& out = part[c];
    auto& cells = out.next.cells;
    auto compact = [&] {
      std::sort(cells.begin(), cells.end());
      cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
      return cells.size() <= limit && finished_cells.load() + cells.size() <= 8 * limit;
    };
    out.margins.assign(steps, std::numeric_limits<double>::infinity());
    out.worst.resize(steps);
    for (std::size_t k = c * p.cells.size() / chunks; k < (c + 1) * p.cells.size() / chunks; ++k) {
      const StateBox cell = p.box(k);
      const double e0 = cell.er.lower(), y0 = cell.ydot.lower();
      const double de = (cell.er.upper() - e0) / split, dy = (cell.ydot.upper() - y0) / split;
      for (int a = 0; a < split; ++a)
        for (int b = 0; b < split; ++b) {
          // Sub-box sides on the cell's own ends where they meet them, so the sub-boxes cover the cell.
          const double elo = a == 0 ? e0 : e0 + a * de, ehi = a == split - 1 ? cell.er.upper() : e0 + (a + 1) * de;
          const double ylo = b == 0 ? y0 : y0 + b * dy, yhi = b == split - 1 ? cell.ydot.upper() : y0 + (b + 1) * dy;
          StateBox x{Interval(elo, ehi), Interval(ylo, yhi)};
          for (int m = 0; m < steps; ++m) {
            x = f(x);
            const double mg = margin(x);
            if (mg < out.margins[m]) out.margins[m] = mg, out.worst[m] = x;
          }
          if (!cover(x, p.h_er, p.h_ydot, cells, max_cells) || (cells.size() > 4 * limit && !compact())) {
            out.overflow = true;
            return;
          }
        }
    }
    if (!compact()) out.overflow = true;
    finished_cells += cells.size();
  });
  PavingStep joined{{p.h_er, p.h_ydot, {}}, std::vector<double>(steps, std::numeric_limits<double>::infinity()), std::vector<StateBox>(steps)};
  for (auto& c : part) {
    joined.overflow |= c.overflow;
    joined.next.cells.insert(joined.next.cells.end(), c.next.cells.begin(), c.next.cells.end());
    for (int m = 0; m < steps; ++m)
      if (c.margins[m] < joined.margins[m]) joined.margins[m] = c.margins[m], joined.worst[m] = c.worst[m];
  }
  auto& cells = joined.next.cells;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return joined;
}

namespace {

constexpr int kCounterexampleDraws = 64;

// inf l(er) - sup |y'| over a box: a certified lower bound of the constraint's margin there.
double margin_lower_bound(const controllers::QuadraticBound& b, const StateBox& x) {
  const double speed = std::max(-x.ydot.lower(), x.ydot.upper());
  return numerics::OutwardRounding().sub_down(proofs_check::bound_enclosure(b, x.er).lower(), speed);
}

// A run from `start` whose Psi and Gamma at step k are plant(k, y', u): its first step beyond the
// constraint and its tolerance (-1: none), with the margin there.
using PlantChoice = std::function<std::pair<double, double>(long long k, double ydot, double u)>;
long long first_excess(const SisoScenario& s, long long steps, double tol, const SisoStart& start, const PlantChoice& plant,
                       double& margin) {
  controllers::Csmc ctrl(s.params, s.ideal ? controllers::CsmcVariant::kIdeal : controllers::CsmcVariant::kPractical);
  auto excess = [&](const core::Vec2& x) {   // the constraint's margin at x beyond its tolerance
    margin = s.bound.value(x(0)) - std::abs(x(1));
    return margin < -tol;
  };
  core::Vec2 x{start.er, start.ydot};
  if (excess(x)) return 0;
  if (steps == 0) return -1;
  auto control = [&](long k, double, const core::Vec2& y) -> Sample<SisoHeld, core::Vec2> {
    const double u = siso_input(ctrl, s, y);
    const auto [psi, gamma] = plant(k, y(1), u);
    const SisoHeld h{u, psi, gamma};
    return {h, siso_field(y, h)};
  };
  long long at = -1;
  auto event = [&](long k, double, const core::Vec2& y) {
    if (excess(y)) at = k;
    return at >= 0 || k == steps;
  };
  double t = 0;
  run_sampled(x, t, {s.dt}, control, siso_field, no_monitor, event);
  return at;
}

}  // namespace

ReachResult reach(const SisoScenario& s, const Tolerance& tol, const ReachOptions& o) {
  if (o.steps < 1) throw core::InvalidParameter("--steps", static_cast<double>(o.steps), "must be >= 1", "reach horizon");
  const auto start_time = std::chrono::steady_clock::now();
  ReachResult r;
  r.steps = o.steps;
  r.tolerance = tol.value;
  const proofs_check::LoopEnclosure loop(s.params, s.ideal, s.bound, s.plant, s.dt, s.held_input);
  const BoxMap f = [&](const StateBox& x) { return loop.step(x); };
  Paving p{s.cell_er, s.cell_ydot, {}};
  const StateBox initial{Interval(s.initial.er_lo, s.initial.er_hi), Interval(s.initial.ydot_lo, s.initial.ydot_hi)};
  const bool covered = cover(initial, s.cell_er, s.cell_ydot, p.cells, s.max_boxes);   // else: more than max_boxes cells
  std::sort(p.cells.begin(), p.cells.end());
  r.lower_bound_margin = margin_lower_bound(s.bound, initial);
  r.boxes = static_cast<long long>(p.cells.size());
  r.step_margins.push_back(r.lower_bound_margin);
  if (o.on_step) o.on_step(0, p);
  const bool start_ok = r.lower_bound_margin >= -tol.value;
  if (!start_ok) r.failure = "constraint", r.failed_step = 0, r.failed_box = initial, r.failed_margin = r.lower_bound_margin;
  if (start_ok && !covered) r.failure = "max_boxes";
  const BoxMargin margin = [&](const StateBox& x) { return margin_lower_bound(s.bound, x); };
  Progress progress(o.progress);
  for (long long k = 0; start_ok && k < o.steps && r.failure.empty();) {
    const int m = static_cast<int>(std::min<long long>(s.snap_every, o.steps - k));
    r.box_maps += static_cast<long long>(p.cells.size()) * s.split * s.split * m;
    PavingStep next = step_paving(p, s.split, m, f, margin, o.threads, s.max_boxes);
    if (next.overflow) {   // its images are not all mapped: none of its steps is proved
      r.failure = "max_boxes";
      break;
    }
    for (int i = 0; i < m; ++i) {
      if (next.margins[i] < -tol.value) {
        r.failure = "constraint", r.failed_step = k + i + 1, r.failed_box = next.worst[i], r.failed_margin = next.margins[i];
        break;
      }
      r.lower_bound_margin = std::min(r.lower_bound_margin, next.margins[i]);
      r.step_margins.push_back(next.margins[i]);
      r.steps_proved = k + i + 1;
    }
    if (!r.failure.empty()) break;
    k += m;
    p = std::move(next.next);
    r.boxes = std::max(r.boxes, static_cast<long long>(p.cells.size()));
    if (o.on_step) o.on_step(k, p);
    if (static_cast<long long>(p.cells.size()) > s.max_boxes) {
      r.failure = "max_boxes";
      break;
    }
    if (interrupted()) {   // SIGINT / SIGTERM: stop at this step boundary, proved up to step k
      r.failure = "interrupted";
      break;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    const double rate = static_cast<double>(k) / std::max(secs, 1e-9);
    progress.update([&] {
      return fmt::format("reach: step {}/{}, {} boxes, margin >= {:.4g}, {:.0f} steps/s, ETA {:.0f} s", k, o.steps,
                         p.cells.size(), r.lower_bound_margin, rate, static_cast<double>(o.steps - k) / std::max(rate, 1e-9));
    });
  }
  progress.done(fmt::format("reach: {} of {} steps proved{}", r.steps_proved, o.steps,
                            r.failure.empty() ? "" : " (" + r.failure + ")"));
  r.proved = r.failure.empty() && r.steps_proved == o.steps;
  if (!r.proved && r.failure == "constraint" && !s.held_input) {
    // Concrete trajectories from the initial box: the outward-steering adversary from 9 points, and
    // the campaign's first kCounterexampleDraws draws; the earliest violation is kept.
    auto keep = [&](const SisoStart& st, SisoDisturbance d, long long at, double m, std::string source) {
      if (at >= 0 && (!r.counterexample || at < r.counterexample_step))
        r.counterexample = true, r.counterexample_start = st, r.counterexample_step = at, r.counterexample_margin = m,
        r.counterexample_disturbance = std::move(d), r.counterexample_source = std::move(source);
    };
    const auto& b = s.initial;
    for (double a : {0.0, 0.5, 1.0})
      for (double c : {0.0, 0.5, 1.0}) {
        const SisoStart st{b.er_lo + a * (b.er_hi - b.er_lo), b.ydot_lo + c * (b.ydot_hi - b.ydot_lo)};
        SisoDisturbance d{{}, {}, 1};
        auto outward = [&](long long, double yd, double u) {   // recorded, one level per step
          const double out = yd >= 0 ? 1.0 : -1.0;
          d.psi.push_back(out * s.plant.Psi_M), d.gamma.push_back(out * u > 0 ? s.plant.Gamma_M : s.plant.Gamma_m);
          return std::pair{d.psi.back(), d.gamma.back()};
        };
        double m = 0;
        const long long at = first_excess(s, o.steps, tol.value, st, outward, m);
        keep(st, std::move(d), at, m, "Psi = Psi_M sgn(y'), Gamma the end that makes Gamma u outward");
      }
    for (int k = 0; k < kCounterexampleDraws; ++k) {
      const SisoSetup x = draw_siso_run(s, s.seed, k);
      double m = 0;
      const auto drawn = [&](long long k, double, double) { return std::pair{x.disturbance.psi_at(k), x.disturbance.gamma_at(k)}; };
      const long long at = first_excess(s, o.steps, tol.value, x.start, drawn, m);
      keep(x.start, x.disturbance, at, m, fmt::format("campaign run {} (seed {})", k, s.seed));
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return r;
}

}  // namespace smcv::analysis
