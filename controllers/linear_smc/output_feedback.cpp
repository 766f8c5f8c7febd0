#include "controllers/linear_smc/output_feedback.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <libalglib/optimization.h>

#include "core/errors.hpp"
#include "numerics/slicot.hpp"

namespace smcv::controllers {
namespace {

struct Constraint {            // M = M0 + K Pi^T: the surfaces [M I] T in the row space of C
  Eigen::MatrixXd M0, Pi;
};

Constraint row_space_constraint(const RegularForm& rf, const Eigen::MatrixXd& C) {
  const long n = rf.T.rows(), m = rf.B_bar.cols(), k = n - m;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
  const Eigen::MatrixXd TN = rf.T * lu.kernel();   // T N, N a basis of ker C (n - p columns)
  const Eigen::MatrixXd N1 = TN.topRows(k), N2 = TN.bottomRows(m);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(N1, Eigen::ComputeFullU | Eigen::ComputeThinV);
  const long rank = svd.rank();
  Constraint c;
  c.M0 = -N2 * svd.solve(Eigen::MatrixXd::Identity(k, k));     // -N2 N1^+
  c.Pi = svd.matrixU().rightCols(k - rank);                    // range(N1)'s complement
  return c;
}

double abscissa(const Eigen::MatrixXd& A) { return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().real().maxCoeff(); }

}  // namespace

std::vector<core::Hypothesis> output_feedback_conditions(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                         const Eigen::MatrixXd& C) {
  const long n = A.rows(), m = B.cols(), p = C.rows();
  const bool shapes = A.cols() == n && B.rows() == n && C.cols() == n && m >= 1 && p >= m && p < n;
  std::vector<core::Hypothesis> h{{"m <= p < n, A n x n, B n x m, C p x n", "(2.60)", shapes,
                                   fmt::format("A {}x{}, B {}x{}, C {}x{}", A.rows(), A.cols(), B.rows(), B.cols(), C.rows(), C.cols())}};
  if (!shapes) return h;
  const long rank_cb = Eigen::FullPivLU<Eigen::MatrixXd>(C * B).rank();
  h.push_back({"rank(C B) = m", "(2.62)", rank_cb == m,
               fmt::format("rank(C B) = {}, must be m = {} for S B = F C B to be invertible", rank_cb, m)});
  h.push_back({"m + p + 1 >= n", "(2.61)", m + p + 1 >= n, fmt::format("m + p + 1 = {} with n = {}", m + p + 1, n)});
  return h;
}

OutputSurface output_surface(const RegularForm& rf, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K) {
  const long n = rf.T.rows(), m = rf.B_bar.cols(), k = n - m;
  const Constraint c = row_space_constraint(rf, C);
  OutputSurface s;
  s.M = c.M0 + K * c.Pi.transpose();
  Eigen::MatrixXd MI(m, n);
  MI << s.M, Eigen::MatrixXd::Identity(m, m);
  s.S = MI * rf.T;                                             // (2.8), S2 = I
  s.F = C.transpose().completeOrthogonalDecomposition().solve(s.S.transpose()).transpose();   // S = F C (2.62)
  s.A_s = rf.A_bar.topLeftCorner(k, k) - rf.A_bar.topRightCorner(k, m) * s.M;                  // (2.10)
  s.spectral_abscissa = abscissa(s.A_s);
  return s;
}

OutputSurface design_output_surface(const RegularForm& rf, const Eigen::MatrixXd& C, double margin) {
  const long n = rf.T.rows(), m = rf.B_bar.cols();
  const Eigen::MatrixXd A = rf.T.transpose() * rf.A_bar * rf.T, B = rf.T.transpose() * rf.B_bar;
  core::require_all(output_feedback_conditions(A, B, C));
  if (!(std::isfinite(margin) && margin > 0)) throw core::InvalidParameter(fmt::format("margin = {}, must be > 0", margin));
  const Constraint c = row_space_constraint(rf, C);
  const long free = c.Pi.cols();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m, free);
  if (free > 0) {
    // min over K of max(Re eig(A11 - A12 M0 - A12 K Pi^T), -2 margin): nonsmooth, ALGLIB's AGS from K = 0.
    struct Problem {
      Eigen::MatrixXd Af, A12, Pi;   // A11 - A12 M0, A12, Pi
      double floor;
    } pb{rf.A_bar.topLeftCorner(n - m, n - m) - rf.A_bar.topRightCorner(n - m, m) * c.M0,
         rf.A_bar.topRightCorner(n - m, m), c.Pi, -2 * margin};
    auto objective = [](const alglib::real_1d_array& x, alglib::real_1d_array& fi, void* ptr) {
      const auto& q = *static_cast<const Problem*>(ptr);
      const Eigen::Map<const Eigen::MatrixXd> Kx(x.getcontent(), q.A12.cols(), q.Pi.cols());
      fi[0] = std::max(abscissa(q.Af - q.A12 * Kx * q.Pi.transpose()), q.floor);
    };
    alglib::real_1d_array x, lo, hi;
    x.setlength(m * free), lo.setlength(m * free), hi.setlength(m * free);
    for (long i = 0; i < m * free; ++i) x[i] = 0, lo[i] = -1e3, hi[i] = 1e3;
    alglib::minnsstate state;
    alglib::minnsreport report;
    alglib::minnscreatef(m * free, x, 1e-6, state);
    alglib::minnssetbc(state, lo, hi);
    alglib::minnssetalgoags(state, 0.1, 0.0);
    alglib::minnssetcond(state, 1e-7, 2000);
    alglib::minnsoptimize(state, objective, nullptr, &pb);
    alglib::minnsresults(state, x, report);
    K = Eigen::Map<const Eigen::MatrixXd>(x.getcontent(), m, free);
  }
  OutputSurface s = output_surface(rf, C, K);
  if (!(s.spectral_abscissa <= -margin))
    throw core::InvalidParameter(fmt::format(
        "(2.62): no sigma = F y found whose sliding motion (2.10) is stable with margin {}: the best abscissa is {:.4g} "
        "over {} free parameters ({})", margin, s.spectral_abscissa, m * free,
        free == 0 ? "p = m: the sliding motion is fixed by the invariant zeros" : "the reduced static output feedback problem"));
  return s;
}

std::vector<core::Hypothesis> check(const OutputFeedbackParams& p) {
  auto h = output_feedback_conditions(p.A, p.B, p.C);
  if (!core::all_hold(h)) return h;
  const long m = p.B.cols();
  const bool F_ok = p.F.rows() == m && p.F.cols() == p.C.rows() && p.F.allFinite();
  h.push_back({"F is m x p", "(2.62)", F_ok, fmt::format("F {}x{}, must be {}x{}", p.F.rows(), p.F.cols(), m, p.C.rows())});
  if (F_ok) {
    const long rank = Eigen::FullPivLU<Eigen::MatrixXd>(p.F * p.C * p.B).rank();
    h.push_back({"F C B invertible", "(2.62)", rank == m, fmt::format("rank(F C B) = {}, must be {}", rank, m)});
  }
  const bool U_ok = p.Upsilon.rows() == m && p.Upsilon.cols() == m && p.Upsilon.allFinite() &&
                    Eigen::EigenSolver<Eigen::MatrixXd>(p.Upsilon, false).eigenvalues().real().maxCoeff() < 0;
  h.push_back({"Upsilon m x m, Hurwitz", "(2.18)", U_ok, "Upsilon must be m x m with every eigenvalue in the left half-plane"});
  h.push_back({"x_M > 0", "(2.39)", std::isfinite(p.x_M) && p.x_M > 0, fmt::format("x_M = {}", p.x_M)});
  h.push_back({"xi_M >= 0", "(2.26)", std::isfinite(p.xi_M) && p.xi_M >= 0, fmt::format("xi_M = {}", p.xi_M)});
  h.push_back({"gamma > 0", "(2.25)", std::isfinite(p.gamma) && p.gamma > 0, fmt::format("gamma = {}", p.gamma)});
  return h;
}

OutputFeedbackSmc::OutputFeedbackSmc(const OutputFeedbackParams& p) : p_(p) {
  core::require_all(check(p));
  const long m = p.B.cols();
  const Eigen::MatrixXd S = p.F * p.C, SB = S * p.B;
  SB_inv_ = SB.inverse();
  const auto lyap = numerics::solve_lyapunov(p.Upsilon.transpose(), Eigen::MatrixXd::Identity(m, m));   // as (2.27)
  if (!lyap.status.ok) throw core::InvalidParameter("(2.27): " + lyap.status.what);
  P2_ = 0.5 * (lyap.X + lyap.X.transpose());
  lambda_min_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P2_).eigenvalues().minCoeff();
  rho_ = (S * p.A).operatorNorm() * p.x_M + SB.operatorNorm() * p.xi_M + p.gamma;
  sigma_ = Psigma_ = u_ = Eigen::VectorXd::Zero(m);
}

const Eigen::VectorXd& OutputFeedbackSmc::step(const Eigen::VectorXd& y) {
  sigma_.noalias() = p_.F * y;                                 // (2.62)
  Psigma_.noalias() = P2_ * sigma_;
  const double r = Psigma_.norm();
  Psigma_ = -p_.Upsilon * sigma_ + (r > 0 ? rho_ / r : 0.0) * Psigma_;
  u_.noalias() = -SB_inv_ * Psigma_;
  return u_;
}

double OutputFeedbackSmc::lyapunov(const Eigen::VectorXd& sigma) const { return sigma.dot(P2_ * sigma); }

double OutputFeedbackSmc::reaching_time_bound(const Eigen::VectorXd& x0) const {
  return std::sqrt(lyapunov(p_.F * (p_.C * x0))) / (p_.gamma * std::sqrt(lambda_min_));   // (2.39)
}

}  // namespace smcv::controllers
