#include "controllers/model_free/predictive.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <Eigen/Eigenvalues>

#include <fmt/format.h>
#include <libalglib/optimization.h>

#include "core/errors.hpp"
#include "numerics/box_qp.hpp"
#include "numerics/soft_row_qp.hpp"

namespace smcv::controllers {

const char* to_string(QpAlgorithm a) {
  switch (a) {
    case QpAlgorithm::kQuickQp: return "quickqp";
    case QpAlgorithm::kBleic: return "bleic";
    case QpAlgorithm::kDenseAul: return "denseaul";
    case QpAlgorithm::kDenseIpm: return "denseipm";
    case QpAlgorithm::kActiveSet: return "active_set";
  }
  return "?";
}

std::optional<QpAlgorithm> qp_algorithm_named(const std::string& name) {
  for (auto a : {QpAlgorithm::kQuickQp, QpAlgorithm::kBleic, QpAlgorithm::kDenseAul, QpAlgorithm::kDenseIpm, QpAlgorithm::kActiveSet})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

std::vector<core::Hypothesis> check(const PredictiveParams& p, const plants::NarxShape& s) {
  const long l = p.L.rows();
  auto symmetric = [](const Eigen::MatrixXd& M) {
    return M.rows() == M.cols() && M.allFinite() && (M - M.transpose()).norm() <= 1e-12 * (1 + M.norm());
  };
  auto min_eig = [&](const Eigen::MatrixXd& M) {
    return symmetric(M) && M.rows() > 0 ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff()
                                        : -1.0;
  };
  const long q = p.F.rows();
  const bool soft = q > 0 && p.slack_weight > 0;
  const bool box_only = p.algorithm == QpAlgorithm::kQuickQp || p.algorithm == QpAlgorithm::kActiveSet;
  const bool limits_sized = p.u_min.size() == s.m && p.u_max.size() == s.m && p.fallback_u.size() == s.m;
  const bool limits_ok = limits_sized && p.u_min.allFinite() && p.u_max.allFinite() &&
                         (p.u_min.array() <= p.u_max.array()).all();
  const bool fallback_ok = limits_ok && p.fallback_u.allFinite() && (p.fallback_u.array() >= p.u_min.array()).all() &&
                           (p.fallback_u.array() <= p.u_max.array()).all();
  return {{"1 <= nc < np", "(4.29)", p.nc >= 1 && p.nc < p.np, fmt::format("np = {}, nc = {}", p.np, p.nc)},
          {"L is l x r", "(4.33)", l >= 1 && p.L.cols() == s.r && p.L.allFinite(),
           fmt::format("L is {}x{}, the model has r = {}", l, p.L.cols(), s.r)},
          {"Q_cont symmetric positive semi-definite", "(4.29)", p.Q_cont.rows() == l && min_eig(p.Q_cont) >= 0,
           fmt::format("Q_cont is {}x{}, must be l x l = {}x{}, symmetric, eigenvalues >= 0", p.Q_cont.rows(),
                       p.Q_cont.cols(), l, l)},
          {"R_cont symmetric positive definite", "(4.29)", p.R_cont.rows() == s.m && min_eig(p.R_cont) > 0,
           fmt::format("R_cont is {}x{}, must be m x m = {}x{}, symmetric, eigenvalues > 0", p.R_cont.rows(),
                       p.R_cont.cols(), s.m, s.m)},
          {"u_min <= u_max", "(4.35)", limits_ok, "input limits: m entries each, finite, low <= high"},
          {"u_min <= fallback_u <= u_max", "(4.35)", fallback_ok, "the fallback input must satisfy the limits"},
          {"tolerance > 0", "(4.40)", std::isfinite(p.tolerance) && p.tolerance > 0,
           fmt::format("tolerance = {}", p.tolerance)},
          {"F is q x r, f_max has q finite entries", "(4.55)",
           q == 0 || (p.F.cols() == s.r && p.F.allFinite() && p.f_max.size() == q && p.f_max.allFinite()),
           fmt::format("F is {}x{}, f_max has {} entries, the model has r = {}", q, p.F.cols(), p.f_max.size(), s.r)},
          {"slack_weight >= 0", "(B.4)", std::isfinite(p.slack_weight) && p.slack_weight >= 0,
           fmt::format("slack_weight = {}", p.slack_weight)},
          {"output constraints need a solver of general linear constraints", "(B.6)", !(soft && p.algorithm == QpAlgorithm::kQuickQp),
           "solver quickqp takes box constraints only: use bleic, denseaul, denseipm or active_set"},
          {"A_c is n_const x nc m, b_c has n_const finite entries", "(4.35)",
           p.A_c.rows() == 0 || (p.A_c.cols() == static_cast<long>(p.nc) * s.m && p.A_c.allFinite() && p.b_c.size() == p.A_c.rows() &&
                                 p.b_c.allFinite()),
           fmt::format("A_c is {}x{}, b_c has {} entries, nc m = {}", p.A_c.rows(), p.A_c.cols(), p.b_c.size(),
                       static_cast<long>(p.nc) * s.m)},
          {"a polytope (4.35) needs a solver of general linear constraints", "(4.35)", !(p.A_c.rows() > 0 && box_only),
           fmt::format("solver {} takes box constraints only: use bleic, denseaul or denseipm", to_string(p.algorithm))},
          {"np (m + q) <= 10000", "(B.5)", p.np >= 1 && static_cast<long>(p.np) * (s.m + (soft ? q : 0)) <= 10000,
           fmt::format("np = {} with m = {} inputs and q = {} soft constraints", p.np, s.m, q)}};
}

struct PredictiveController::Solver {
  alglib::minqpstate state;
  alglib::minqpreport report;
  alglib::real_2d_array a, c;       // quadratic term; linear constraints [A_c, -I, b_c] (B.6)
  alglib::real_1d_array b, x, lo, hi;
  alglib::integer_1d_array ct;      // -1: <=
};

PredictiveController::~PredictiveController() = default;
PredictiveController::PredictiveController(PredictiveController&&) noexcept = default;

PredictiveController::PredictiveController(const plants::NarxShape& shape, const PredictiveParams& params)
    : shape_(shape), p_(params), solver_(std::make_unique<Solver>()) {
  core::require_all(plants::check(shape));
  core::require_all(check(params, shape));
  const int nx = shape.state(), l = static_cast<int>(params.L.rows()), nt = nx + l, m = shape.m;
  const int np = params.np, nc = params.nc, nv = m * nc;
  const int q = params.slack_weight > 0 ? static_cast<int>(params.F.rows()) : 0, ns = np * q, n = nv + ns;
  const int nh = static_cast<int>(params.A_c.rows());   // the polytope's rows (4.35)
  ss_ = {Eigen::MatrixXd(nx, nx), Eigen::MatrixXd(nx, m), Eigen::MatrixXd(shape.r, nx)};
  At_ = Eigen::MatrixXd::Zero(nt, nt);
  At_.bottomRightCorner(l, l).setIdentity();
  Bt_ = Eigen::MatrixXd::Zero(nt, m);
  Ct_ = Eigen::MatrixXd::Zero(l, nt);
  Ct_.rightCols(l) = -Eigen::MatrixXd::Identity(l, l);
  Qm_.resize(np * l, nt);
  CAB_.resize(std::max(l, q), m * std::max(1, np - 1));
  TM_.resize(np * l, nv);
  QCAB_.resize(l, m * std::max(1, np - 1));
  QTM_last_.resize(np * l, m);
  block_.resize(m, m);
  e_free_.resize(np * l);
  Qe_.resize(np * l);
  G_.resize(nv, nv);
  Cf_ = Eigen::MatrixXd::Zero(q, nt);
  Qf_.resize(ns, nt);
  TMf_.resize(ns, nv);
  bf_.resize(ns);
  nu_ = Eigen::VectorXd::Zero(ns);
  xt_.resize(nt);
  d_.resize(nv);
  u_all_ = Eigen::VectorXd::Zero(nv);
  for (int c = 0; c < nc; ++c) u_all_.segment(c * m, m) = params.fallback_u;
  u_ = params.fallback_u;
  if (params.algorithm == QpAlgorithm::kActiveSet) {
    if (ns > 0) soft_ = std::make_unique<numerics::SoftRowQp>(nv, ns);
    else box_ = std::make_unique<numerics::BoxQp>(nv);
    lo_ = params.u_min.replicate(nc, 1);
    hi_ = params.u_max.replicate(nc, 1);
    x_ = u_all_;
    return;
  }
  Solver& s = *solver_;
  s.a.setlength(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.a[i][j] = i == j && i >= nv ? params.slack_weight : 0.0;   // W = w I (B.7)
  s.b.setlength(n);
  for (int i = 0; i < n; ++i) s.b[i] = 0;
  s.x.setlength(n);
  s.lo.setlength(n);
  s.hi.setlength(n);
  for (int i = 0; i < nv; ++i) s.lo[i] = params.u_min(i % m), s.hi[i] = params.u_max(i % m);
  for (int i = nv; i < n; ++i) s.lo[i] = 0, s.hi[i] = alglib::fp_posinf;
  alglib::minqpcreate(n, s.state);
  alglib::minqpsetbc(s.state, s.lo, s.hi);
  if (ns + nh > 0) {   // rows [TMf, -I, b] of (B.6), filled each step, then [A_c, 0, b_c] of (4.35)
    s.c.setlength(ns + nh, n + 1);
    s.ct.setlength(ns + nh);
    for (int i = 0; i < ns + nh; ++i) {
      s.ct[i] = -1;
      for (int j = 0; j <= n; ++j) s.c[i][j] = i < ns && j == nv + i ? -1.0 : 0.0;   // -nu_i on the soft rows
    }
    for (int i = 0; i < nh; ++i) {
      for (int j = 0; j < nv; ++j) s.c[ns + i][j] = params.A_c(i, j);
      s.c[ns + i][n] = params.b_c(i);
    }
  }
  const double eps = params.tolerance;
  switch (params.algorithm) {
    case QpAlgorithm::kQuickQp: alglib::minqpsetalgoquickqp(s.state, eps, 0.0, 0.0, 0, true); break;
    case QpAlgorithm::kBleic: alglib::minqpsetalgobleic(s.state, eps, 0.0, 0.0, 0); break;
    case QpAlgorithm::kDenseAul: alglib::minqpsetalgodenseaul(s.state, eps, 1e4, 0); break;
    case QpAlgorithm::kDenseIpm: alglib::minqpsetalgodenseipm(s.state, eps); break;
    case QpAlgorithm::kActiveSet: break;
  }
}

void PredictiveController::fill_prediction(const Eigen::MatrixXd& C_out, Eigen::MatrixXd& Q_out,
                                           Eigen::MatrixXd& TM_out) {
  const int rows = static_cast<int>(C_out.rows()), m = shape_.m, np = p_.np, nc = p_.nc;
  Q_out.topRows(rows) = C_out;
  // A~ = diag(A, I) and B~ = [B; 0] (4.36)-(4.37): only the model's columns of C A~^i move. Products of a
  // few rows: coefficient-based (lazyProduct), as a blocked GEMM's packing costs more here.
  const int nx = shape_.state(), l = static_cast<int>(At_.rows()) - nx;
  const auto A = At_.topLeftCorner(nx, nx);
  const auto B = Bt_.topRows(nx);
  for (int i = 1; i < np; ++i) {
    Q_out.block(i * rows, 0, rows, nx).noalias() = Q_out.block((i - 1) * rows, 0, rows, nx).lazyProduct(A);
    Q_out.block(i * rows, nx, rows, l) = Q_out.block((i - 1) * rows, nx, rows, l);
  }
  for (int k = 0; k + 1 < np; ++k)
    CAB_.block(0, k * m, rows, m).noalias() = Q_out.block(k * rows, 0, rows, nx).lazyProduct(B);
  // T M: block (i, c) = C A^(i-1-c) B for c < nc - 1; the last block sums the held input (4.42).
  TM_out.setZero();
  for (int i = 1; i < np; ++i)
    for (int j = 0; j <= i - 1 && j <= np - 2; ++j) {
      const int c = std::min(j, nc - 1);
      TM_out.block(i * rows, c * m, rows, m) += CAB_.block(0, (i - 1 - j) * m, rows, m);
    }
}

// G = M^T T^T Q~ T M + R~ (4.40) from the block-Toeplitz structure of T M (4.39), (4.42): its block (i, c)
// is CAB_(i-1-c) = C A^(i-1-c) B for c < nc - 1 (0 above the diagonal), so for nc - 1 > c1 >= c2, with
// delta = c1 - c2,
//   G(c1, c2) = sum_(j=0)^(np-2-c1) CAB_j^T Q CAB_(j+delta) = G(c1 + 1, c2 + 1) + CAB_J^T Q CAB_(J+delta),  J = np - 2 - c1:
// one m x m product per block instead of a column of T M per block. The last block column (the input
// held from nc - 1 on, a sum of CAB_j) is T M's own product.
void PredictiveController::fill_hessian() {
  const int l = static_cast<int>(p_.L.rows()), m = shape_.m, np = p_.np, nc = p_.nc, nv = m * nc;
  for (int k = 0; k + 1 < np; ++k) QCAB_.middleCols(k * m, m).noalias() = p_.Q_cont * CAB_.block(0, k * m, l, m);
  auto add_term = [&](int j, int k) {   // block_ += CAB_j^T Q CAB_k, m x m from l rows
    for (int b = 0; b < m; ++b)
      for (int a = 0; a < m; ++a) {
        double s = 0;
        for (int r = 0; r < l; ++r) s += CAB_(r, j * m + a) * QCAB_(r, k * m + b);
        block_(a, b) += s;
      }
  };
  for (int delta = 0; delta + 1 < nc; ++delta) {
    block_.setZero();
    for (int j = 0; j <= np - nc; ++j) add_term(j, j + delta);
    for (int c1 = nc - 2;; --c1) {
      G_.block(c1 * m, (c1 - delta) * m, m, m) = block_;
      if (c1 == delta) break;
      const int J = np - 1 - c1;   // the term of row block c1 - 1
      add_term(J, J + delta);
    }
  }
  for (int i = 0; i < np; ++i) QTM_last_.middleRows(i * l, l).noalias() = p_.Q_cont * TM_.block(i * l, nv - m, l, m);
  G_.rightCols(m).noalias() = TM_.transpose() * QTM_last_;
  G_.bottomLeftCorner(m, nv - m) = G_.topRightCorner(nv - m, m).transpose();
  for (int c = 0; c < nc; ++c) G_.block(c * m, c * m, m, m) += p_.R_cont;
  // Exactly symmetric: (a, b) and (b, a) of a diagonal block round apart; the lower triangle is kept.
  G_.triangularView<Eigen::StrictlyUpper>() = G_.transpose();
}

const Eigen::VectorXd& PredictiveController::step(const Eigen::Ref<const Eigen::MatrixXd>& Z,
                                                  const plants::NarxRegressor& history,
                                                  const Eigen::VectorXd& z_ref) {
  const int nx = shape_.state(), l = static_cast<int>(p_.L.rows()), m = shape_.m;
  const int np = p_.np, nc = p_.nc, nv = m * nc;
  // (4.20)-(4.21) from Z, augmented with the reference (4.36)-(4.37).
  plants::fill_narx_state_space(shape_, Z, ss_);
  At_.topLeftCorner(nx, nx) = ss_.A;
  Bt_.topRows(nx) = ss_.B;
  Ct_.leftCols(nx).noalias() = p_.L * ss_.C;
  plants::fill_narx_state(history, Z.col(shape_.n() - 1), xt_.head(nx));
  xt_.tail(l) = z_ref;
  // Q = [C~; C~ A~; ...; C~ A~^(np-1)] and T M (4.38)-(4.39), (4.42).
  fill_prediction(Ct_, Qm_, TM_);
  // G = M^T T^T Q~ T M + R~, d = M^T T^T Q~ Q x~ (4.40).
  fill_hessian();
  e_free_.noalias() = Qm_ * xt_;
  for (int i = 0; i < np; ++i) Qe_.segment(i * l, l).noalias() = p_.Q_cont * e_free_.segment(i * l, l);
  d_.noalias() = TM_.transpose() * Qe_;
  // The predicted constrained outputs F y = Qf x~ + TMf u (4.55): the rows TMf u - nu <= f_max - Qf x~ (B.6).
  const int ns = static_cast<int>(nu_.size());
  if (ns > 0) {
    Cf_.leftCols(nx).noalias() = p_.F * ss_.C;
    fill_prediction(Cf_, Qf_, TMf_);
    const int q = static_cast<int>(p_.F.rows());
    for (int i = 0; i < ns; ++i) bf_(i) = p_.f_max(i % q);
    bf_.noalias() -= Qf_ * xt_;
  }
  // Warm start: the previous solution shifted by one step, the last block repeated.
  if (box_ || soft_) {
    for (int i = 0; i < nv; ++i) x_(i) = u_all_(std::min(i + m, nv - m + i % m));
    if (soft_) {   // the slacks eliminated, nu = max(0, TMf u - b) (numerics/soft_row_qp.hpp)
      const numerics::SoftRowQpStatus b = soft_->solve(G_, d_, TMf_, bf_, p_.slack_weight, lo_, hi_, x_);
      status_ = {b.ok, b.ok ? 1 : -1, b.factorizations, b.ok ? "" : "active-set QP with soft rows: not converged"};
    } else {
      const numerics::BoxQpStatus b = box_->solve(G_, d_, lo_, hi_, x_);
      status_ = {b.ok, b.ok ? 1 : -1, b.iterations, b.ok ? "" : "active-set QP: not converged"};
    }
    if (status_.ok) u_all_ = x_;
    if (status_.ok && !u_all_.allFinite()) status_ = {false, -1, status_.iterations, "non-finite QP solution"};
    if (status_.ok && ns > 0) {
      nu_.noalias() = TMf_ * u_all_;
      nu_ = (nu_ - bf_).cwiseMax(0.0);
    }
    if (!status_.ok) {
      for (int c = 0; c < nc; ++c) u_all_.segment(c * m, m) = p_.fallback_u;
      nu_.setZero();
    }
    u_ = u_all_.head(m);
    return u_;
  }
  Solver& s = *solver_;
  for (int i = 0; i < nv; ++i) {
    const int from = std::min(i + m, nv - m + i % m);
    s.x[i] = std::clamp(u_all_(from), s.lo[i], s.hi[i]);
    s.b[i] = d_(i);
    for (int j = 0; j < nv; ++j) s.a[i][j] = G_(i, j);
  }
  // Soft output constraints (B.5)-(B.7): TMf u - nu <= f_max - Qf x~, the slacks started feasible.
  if (ns > 0) {
    for (int i = 0; i < ns; ++i) {
      double start = -bf_(i);
      for (int j = 0; j < nv; ++j) {
        s.c[i][j] = TMf_(i, j);
        start += TMf_(i, j) * s.x[j];
      }
      s.c[i][nv + ns] = bf_(i);
      s.x[nv + i] = std::max(0.0, start);
    }
  }
  status_ = {};
  try {
    alglib::minqpsetquadraticterm(s.state, s.a, true);
    alglib::minqpsetlinearterm(s.state, s.b);
    if (ns + static_cast<int>(p_.A_c.rows()) > 0) alglib::minqpsetlc(s.state, s.c, s.ct);
    alglib::minqpsetstartingpoint(s.state, s.x);
    alglib::minqpoptimize(s.state);
    alglib::minqpresults(s.state, s.x, s.report);
    status_.termination = static_cast<int>(s.report.terminationtype);
    status_.iterations = static_cast<int>(s.report.inneriterationscount + s.report.outeriterationscount);
    status_.ok = status_.termination > 0;
    if (!status_.ok) status_.what = fmt::format("ALGLIB minqp terminationtype {}", status_.termination);
  } catch (const alglib::ap_error& e) {
    status_.ok = false;
    status_.what = "ALGLIB error: " + e.msg;
  } catch (const std::exception& e) {
    status_.ok = false;
    status_.what = e.what();
  }
  if (status_.ok) {
    for (int i = 0; i < nv; ++i) u_all_(i) = s.x[i];
    for (int i = 0; i < ns; ++i) nu_(i) = s.x[nv + i];
    if (!u_all_.allFinite() || !nu_.allFinite())
      status_ = {false, status_.termination, status_.iterations, "non-finite QP solution"};
  }
  if (!status_.ok) {
    for (int c = 0; c < nc; ++c) u_all_.segment(c * m, m) = p_.fallback_u;
    nu_.setZero();
  }
  u_ = u_all_.head(m);
  return u_;
}

}  // namespace smcv::controllers
