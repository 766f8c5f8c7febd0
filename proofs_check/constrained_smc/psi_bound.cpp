#include "proofs_check/constrained_smc/psi_bound.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/math.hpp"
#include "proofs_check/common/certified.hpp"
#include "numerics/ipopt_problem.hpp"

namespace smcv::proofs_check {

using Point = std::array<double, 7>;

namespace {

// Psi_j with sgn(q') replaced by the given signs (smooth inside an orthant).
double psi_with_signs(const plants::TwoLinkParams& p, int j, const Point& x, double s1, double s2) {
  const core::Vec2 q(x[0], x[1]), qd(x[2], x[3]);
  plants::TwoLinkParams model = p;
  model.fv = x[5];
  const core::Vec2 f = model.fv * qd + x[6] * core::Vec2(s1, s2);
  const core::Vec2 rhs = plants::payload_torque(p, q, x[4] * plants::kGravity) - f;
  const core::Mat2 b = plants::inertia(p, q);
  const double det = b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0);
  return j == 0 ? (b(1, 1) * rhs(0) - b(0, 1) * rhs(1)) / det
                : (-b(1, 0) * rhs(0) + b(0, 0) * rhs(1)) / det;
}

struct Orthant {
  double s1, s2;
};

Interval psi_enc(const plants::TwoLinkParams& p, int j, const Interval& q1, const Interval& q2,
                 const Interval& qd1, const Interval& qd2, const Interval& sg1, const Interval& sg2,
                 double mass, double fv_value, double fs_value) {
  const Interval c2 = cos_enc(q2), c1 = cos_enc(q1), c12 = cos_enc(q1 + q2);
  const Interval b11 = Interval(p.b1) + Interval(p.b2) * c2;
  const Interval b12 = Interval(p.b3) + Interval(p.b4) * c2;
  const Interval b22(p.b5);
  const Interval det = b11 * b22 - boost::numeric::square(b12);
  const Interval fy = Interval(mass) * Interval(plants::kGravity);
  const Interval fv(fv_value), fs(fs_value);
  const Interval v1 = fy * (Interval(p.d1) * c1 + Interval(p.d2) * c12) - (fv * qd1 + fs * sg1);
  const Interval v2 = fy * (Interval(p.d2) * c12) - (fv * qd2 + fs * sg2);
  return j == 0 ? (b22 * v1 - b12 * v2) / det : (b11 * v2 - b12 * v1) / det;
}

// Ipopt polish of the incumbent: maximize sign * Psi_j inside the orthant of the incumbent's q'.
double ipopt_lower(const plants::TwoLinkParams& p, int j, const OperatingBox& box, Point& arg) {
  const Orthant o{arg[2] >= 0 ? 1.0 : -1.0, arg[3] >= 0 ? 1.0 : -1.0};
  const double sign = psi(p, j, arg) >= 0 ? 1.0 : -1.0;
  auto range = [&](double o_sign) {
    return o_sign > 0 ? std::array<double, 2>{0.0, box.qdot_max}
                      : std::array<double, 2>{-box.qdot_max, 0.0};
  };
  const auto r1 = range(o.s1), r2 = range(o.s2);
  numerics::DenseNlp nlp;
  nlp.x_lower = {box.q1[0], box.q2[0], r1[0], r2[0], box.mass_kg[0], box.fv[0], box.fs[0]};
  nlp.x_upper = {box.q1[1], box.q2[1], r1[1], r2[1], box.mass_kg[1], box.fv[1], box.fs[1]};
  nlp.x_start.assign(arg.begin(), arg.end());
  auto f = [&](const double* x) {
    Point pt;
    std::copy(x, x + 7, pt.begin());
    return -sign * psi_with_signs(p, j, pt, o.s1, o.s2);
  };
  nlp.objective = f;
  nlp.gradient = [&](const double* x, double* g) {   // central differences, h = 1e-6
    Point a;
    std::copy(x, x + 7, a.begin());
    for (int i = 0; i < 7; ++i) {
      Point lo = a, hi = a;
      lo[i] -= 1e-6, hi[i] += 1e-6;
      g[i] = (f(hi.data()) - f(lo.data())) / 2e-6;
    }
  };
  const numerics::IpoptSummary s = numerics::solve_with_ipopt(nlp, 1e-10);
  const double incumbent = std::abs(psi(p, j, arg));
  if (s.x.size() != 7) return incumbent;
  Point x;
  std::copy(s.x.begin(), s.x.end(), x.begin());
  // Keep q' off zero inside its orthant so the true sgn equals the one optimized.
  x[2] = o.s1 > 0 ? std::max(x[2], 1e-12) : std::min(x[2], -1e-12);
  x[3] = o.s2 > 0 ? std::max(x[3], 1e-12) : std::min(x[3], -1e-12);
  const double value = std::abs(psi(p, j, x));
  if (value <= incumbent) return incumbent;
  arg = x;
  return value;
}

// Psi_j is linear in (q', m, fv, fs) for fixed q inside an orthant: its extreme over those is at a
// vertex. Returns the best vertex at configuration (q1, q2).
double vertex_max(const plants::TwoLinkParams& p, int j, const OperatingBox& box, double q1,
                  double q2, Point& arg) {
  double best = -1;
  for (int v = 0; v < 32; ++v) {
    const Point x{q1, q2, (v & 1) ? box.qdot_max : -box.qdot_max,
                  (v & 2) ? box.qdot_max : -box.qdot_max, box.mass_kg[(v >> 2) & 1],
                  box.fv[(v >> 3) & 1], box.fs[(v >> 4) & 1]};
    const double value = std::abs(psi(p, j, x));
    if (value > best) best = value, arg = x;
  }
  return best;
}

struct Box2 {
  double a0, a1, b0, b1, upper;
  bool operator<(const Box2& o) const { return upper < o.upper; }
};

}  // namespace

double psi(const plants::TwoLinkParams& p, int j, const Point& x) {
  return psi_with_signs(p, j, x, core::sgn(x[2]), core::sgn(x[3]));
}

PsiBracket psi_bracket(const plants::TwoLinkParams& p, const OperatingBox& box, double gap) {
  PsiBracket out;
  const Interval pos(0.0, box.qdot_max), neg(-box.qdot_max, 0.0);
  for (int j = 0; j < 2; ++j) {
    auto upper_of = [&](double a0, double a1, double b0, double b1) {
      // Psi_j is multilinear in (m, fv, fs) for fixed (q, q', sgn q'): its extremes lie at their
      // vertices, so these enter as points (no interval dependency) and q', sgn q' as intervals.
      double u = 0;
      for (int v = 0; v < 32; ++v) {
        const bool o1 = v & 1, o2 = v & 2;
        const Interval e = psi_enc(p, j, Interval(a0, a1), Interval(b0, b1), o1 ? pos : neg,
                                   o2 ? pos : neg, o1 ? Interval(0, 1) : Interval(-1, 0),
                                   o2 ? Interval(0, 1) : Interval(-1, 0), box.mass_kg[(v >> 2) & 1],
                                   box.fv[(v >> 3) & 1], box.fs[(v >> 4) & 1]);
        u = std::max({u, -e.lower(), e.upper()});
      }
      return u;
    };
    double incumbent = vertex_max(p, j, box, 0.5 * (box.q1[0] + box.q1[1]),
                                  0.5 * (box.q2[0] + box.q2[1]), out.maximizer[j]);
    std::priority_queue<Box2> queue;
    queue.push({box.q1[0], box.q1[1], box.q2[0], box.q2[1],
                upper_of(box.q1[0], box.q1[1], box.q2[0], box.q2[1])});
    int evaluated = 1;
    constexpr int kMaxBoxes = 200000;
    while (!queue.empty() && queue.top().upper > incumbent * (1 + gap) && evaluated < kMaxBoxes) {
      const Box2 b = queue.top();
      queue.pop();
      const double am = 0.5 * (b.a0 + b.a1), bm = 0.5 * (b.b0 + b.b1);
      for (auto [a0, a1] : {std::pair{b.a0, am}, std::pair{am, b.a1}})
        for (auto [b0, b1] : {std::pair{b.b0, bm}, std::pair{bm, b.b1}}) {
          Point x;
          const double v = vertex_max(p, j, box, 0.5 * (a0 + a1), 0.5 * (b0 + b1), x);
          if (v > incumbent) incumbent = v, out.maximizer[j] = x;
          queue.push({a0, a1, b0, b1, upper_of(a0, a1, b0, b1)});
          ++evaluated;
        }
    }
    out.lower[j] = ipopt_lower(p, j, box, out.maximizer[j]);
    out.upper[j] = queue.empty() ? out.lower[j] : std::max(out.lower[j], queue.top().upper);
    out.boxes[j] = evaluated;
  }
  return out;
}

}  // namespace smcv::proofs_check
