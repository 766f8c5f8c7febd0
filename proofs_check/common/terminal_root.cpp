#include "proofs_check/common/terminal_root.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "numerics/ipopt_problem.hpp"

namespace smcv::proofs_check {

core::Certified solve_terminal_equation(const Interval& alpha_enc, double beta, double gamma,
                                        const Interval& c, bool certify) {
  const double rhs = boost::numeric::median(c);
  const double alpha = boost::numeric::median(alpha_enc);
  if (!(c.lower() > 0)) throw std::runtime_error(fmt::format("bound equation: c = {} must be > 0", rhs));
  // Feasibility problem: one variable, one equality; objective 0. The root lies in (0, c/alpha].
  numerics::DenseNlp nlp;
  nlp.x_lower = {0.0};
  nlp.x_upper = {rhs / alpha};
  nlp.x_start = {0.5 * rhs / alpha};
  nlp.g_lower = {rhs};
  nlp.g_upper = {rhs};
  nlp.objective = [](const double*) { return 0.0; };
  nlp.gradient = [](const double*, double* g) { g[0] = 0.0; };
  nlp.constraints = [=](const double* x, double* g) {
    g[0] = alpha * x[0] + beta * std::pow(x[0], gamma);
  };
  nlp.jacobian = [=](const double* x, double* j) {
    j[0] = alpha + beta * gamma * std::pow(std::max(x[0], 1e-300), gamma - 1.0);
  };
  const numerics::IpoptSummary s = numerics::solve_with_ipopt(nlp, 1e-14);
  if (!s.converged || s.x.empty())
    throw std::runtime_error(fmt::format("bound equation {} e + {} e^{} = {}: {}", alpha, beta,
                                         gamma, rhs, s.message));
  const double root = s.x[0];
  if (!certify) return {root, root, root};
  // Certification: step outward from the Ipopt root until the interval signs are proven.
  auto below = [&](double e) { return terminal_lhs(alpha_enc, beta, gamma, Interval(e)).upper() < c.lower(); };
  auto above = [&](double e) { return terminal_lhs(alpha_enc, beta, gamma, Interval(e)).lower() > c.upper(); };
  double step = std::max(std::abs(root), 1e-300) * 1e-15;
  double lo = root, hi = root;
  for (int i = 0; i < 200 && !below(lo); ++i, step *= 2) lo = std::max(0.0, root - step);
  step = std::max(std::abs(root), 1e-300) * 1e-15;
  for (int i = 0; i < 200 && !above(hi); ++i, step *= 2) hi = root + step;
  if (!below(lo) || !above(hi))
    throw std::runtime_error(fmt::format("bound equation: root {} not certified", root));
  return {root, lo, hi};
}

}  // namespace smcv::proofs_check
