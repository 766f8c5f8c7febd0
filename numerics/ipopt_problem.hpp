#pragma once
// A small dense NLP solved with Ipopt (limited-memory Hessian, banner off):
//   min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u.
#include <functional>
#include <string>
#include <vector>

namespace smcv::numerics {

struct DenseNlp {
  std::vector<double> x_lower, x_upper, x_start;
  std::vector<double> g_lower, g_upper;   // empty for an unconstrained problem
  std::function<double(const double* x)> objective;
  std::function<void(const double* x, double* grad)> gradient;
  std::function<void(const double* x, double* g)> constraints;
  std::function<void(const double* x, double* jac)> jacobian;   // row-major m x n
};

// Summary of an Ipopt run, as Ceres' TinySolver::Summary: status and iterations, never a bare bool.
struct IpoptSummary {
  int status = -1;              // Ipopt::ApplicationReturnStatus
  bool converged = false;       // Solve_Succeeded or Solved_To_Acceptable_Level
  std::vector<double> x;
  double objective = 0;
  std::string message;
};

IpoptSummary solve_with_ipopt(const DenseNlp& nlp, double tolerance = 1e-12);

}  // namespace smcv::numerics
