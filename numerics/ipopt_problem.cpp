#include "numerics/ipopt_problem.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <fmt/format.h>

namespace smcv::numerics {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class DenseTnlp : public Ipopt::TNLP {
 public:
  DenseTnlp(const DenseNlp& nlp, IpoptSummary& out) : nlp_(nlp), out_(out) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Index>(nlp_.x_start.size());
    m = static_cast<Index>(nlp_.g_lower.size());
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) xl[i] = nlp_.x_lower[i], xu[i] = nlp_.x_upper[i];
    for (Index i = 0; i < m; ++i) gl[i] = nlp_.g_lower[i], gu[i] = nlp_.g_upper[i];
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = nlp_.x_start[i];
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    nlp_.gradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    if (m > 0) nlp_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* row, Index* col,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j) row[i * n + j] = i, col[i * n + j] = j;
    } else if (m > 0) {
      nlp_.jacobian(x, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number f,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_.x.assign(x, x + n);
    out_.objective = f;
  }

 private:
  const DenseNlp& nlp_;
  IpoptSummary& out_;
};

}  // namespace

IpoptSummary solve_with_ipopt(const DenseNlp& nlp, double tolerance) {
  IpoptSummary summary;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    summary.message = "Ipopt failed to initialize";
    return summary;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> problem = new DenseTnlp(nlp, summary);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
  summary.status = static_cast<int>(status);
  summary.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  summary.message = fmt::format("Ipopt status {}", summary.status);
  return summary;
}

}  // namespace smcv::numerics
