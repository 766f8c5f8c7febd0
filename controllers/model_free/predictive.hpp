#pragma once
// The receding-horizon controller of Section 4.1.2, (4.29)-(4.42), on the identified model: the
// state space (4.19)-(4.21) rebuilt from Z every step, augmented with the reference (4.36)-(4.37),
// the error prediction e = Q x~ + T u~ (4.38)-(4.39) with move blocking u~ = M u (4.42), and the QP
//   min 1/2 u^T G u + d^T u,  G = M^T T^T Q~ T M + R~,  d = M^T T^T Q~ Q x~,  u_min <= u_i <= u_max   (4.40)-(4.41)
// solved by ALGLIB minqp or the suite's active-set method (the algorithm is a parameter; bench/ compares them), warm-started from the
// previous solution shifted by one step. The reference is held over the horizon at the value the
// loop passes (z_ref,k+1, as for min-LS). A failed solve keeps the stated fallback input and says why
// in status(); the output is never NaN.
//
// Output constraints F y_{k+i} <= f_max over the predicted outputs i = 0 .. np-1 (4.55) are soft, with
// one slack per constraint row (Appendix B): the variables become [u; nu], G~ = diag(G, w I),
// d~ = [d; 0], [A_c, -I][u; nu] <= b_c (B.5)-(B.7). The slacks are bounded below by 0, which leaves the
// optimum of (B.4) unchanged for w > 0 (nu_i = max(0, (A_c u - b_c)_i) either way) and keeps the QP
// bounded. With w = 0, (B.4) does not depend on the constraint at all: the controller then solves the
// unconstrained QP (4.40) and says so in soft_constraints_active().
//
// Allocation: the controller's own matrices are sized once; ALGLIB allocates inside minqpoptimize, the
// active-set method does not.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"
#include "numerics/box_qp.hpp"
#include "numerics/soft_row_qp.hpp"
#include "plants/narx_model.hpp"

namespace smcv::controllers {

// ALGLIB minqp's four, or the suite's active-set method: box constraints (numerics/box_qp.hpp) and soft
// output constraints with their slacks eliminated (numerics/soft_row_qp.hpp); no polytope (4.35).
enum class QpAlgorithm { kQuickQp, kBleic, kDenseAul, kDenseIpm, kActiveSet };
const char* to_string(QpAlgorithm a);
// The algorithm whose to_string() is `name`, if any.
std::optional<QpAlgorithm> qp_algorithm_named(const std::string& name);

struct PredictiveParams {
  int np = 0;                     // prediction horizon, nc < np (4.29)
  int nc = 0;                     // control horizon, 1 <= nc
  Eigen::MatrixXd L;              // l x r, z = L y (4.33)
  Eigen::MatrixXd Q_cont;         // l x l, symmetric positive semi-definite (4.29)
  Eigen::MatrixXd R_cont;         // m x m, symmetric positive definite (4.29)
  Eigen::VectorXd u_min, u_max;   // hard input limits of (4.35), u_min <= u_max
  Eigen::VectorXd fallback_u;     // applied when a solve fails; inside the limits
  QpAlgorithm algorithm = QpAlgorithm::kDenseIpm;
  double tolerance = 0;           // the solver's stopping tolerance, > 0
  Eigen::MatrixXd F;              // q x r output-constraint rows, F y <= f_max (4.55); 0 rows: none
  Eigen::VectorXd f_max;          // q bounds
  double slack_weight = 0;        // w >= 0 of W = w I (B.4), one slack per row and predicted step
  Eigen::MatrixXd A_c;            // the polytope A_c u_vec <= b_c of (4.35) on the stacked inputs u_vec =
  Eigen::VectorXd b_c;            // (u_k, ..., u_{k+nc-1}): n_const x nc m; 0 rows: none (hard constraints)
};

// Every rule above, each naming its field; np * m <= 10^4 variables.
std::vector<core::Hypothesis> check(const PredictiveParams& p, const plants::NarxShape& shape);

struct QpStatus {
  bool ok = true;
  int termination = 0;            // ALGLIB's terminationtype (> 0 converged); active_set: 1 or -1
  int iterations = 0;
  std::string what;               // why the fallback was used
};

class PredictiveController {
 public:
  PredictiveController(const plants::NarxShape& shape, const PredictiveParams& params);   // throws InvalidParameter
  ~PredictiveController();
  PredictiveController(PredictiveController&&) noexcept;

  // u*_k for the reference z_ref (held over the horizon), the weights Z and the history; no exceptions.
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::MatrixXd>& Z, const plants::NarxRegressor& history,
                              const Eigen::VectorXd& z_ref);
  const QpStatus& status() const { return status_; }
  // The last QP and its solution, for tests and reports.
  const Eigen::MatrixXd& G() const { return G_; }
  const Eigen::VectorXd& d() const { return d_; }
  const Eigen::VectorXd& solution() const { return u_all_; }
  const Eigen::VectorXd& slacks() const { return nu_; }                  // nu of (B.3), 0 entries if none
  bool soft_constraints_active() const { return nu_.size() > 0; }
  // The prediction of (4.38) with move blocking: e = Qx + TM u.
  const Eigen::MatrixXd& prediction_free() const { return Qm_; }
  const Eigen::MatrixXd& prediction_forced() const { return TM_; }
  const Eigen::VectorXd& augmented_state() const { return xt_; }
  // The predicted constrained outputs F y_{k+i} = Qf x~ + TMf u, i = 0 .. np-1, when constraints are active.
  const Eigen::MatrixXd& constraint_free() const { return Qf_; }
  const Eigen::MatrixXd& constraint_forced() const { return TMf_; }

 private:
  struct Solver;
  // Q_out = [C; C A; ...; C A^(np-1)] and the move-blocked T_out M of (4.38)-(4.42) for the output
  // matrix C_out on the augmented state.
  void fill_prediction(const Eigen::MatrixXd& C_out, Eigen::MatrixXd& Q_out, Eigen::MatrixXd& TM_out);
  plants::NarxShape shape_;
  PredictiveParams p_;
  plants::NarxStateSpace ss_;
  // G = M^T T^T Q~ T M + R~ (4.40) from CAB_ and TM_'s last block column.
  void fill_hessian();
  Eigen::MatrixXd At_, Bt_, Ct_, Qm_, TM_, CAB_, QCAB_, QTM_last_, block_, G_;
  Eigen::VectorXd e_free_, Qe_;       // Q x~ and Q~ Q x~ of d (4.40)
  Eigen::MatrixXd Cf_, Qf_, TMf_;     // output constraints (empty when none is active)
  Eigen::VectorXd xt_, d_, u_all_, u_, nu_, bf_;
  QpStatus status_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<numerics::BoxQp> box_;        // active_set without soft rows
  std::unique_ptr<numerics::SoftRowQp> soft_;   // active_set with soft rows (B.4)-(B.7)
  Eigen::VectorXd lo_, hi_, x_;                 // their bounds and iterate
};

}  // namespace smcv::controllers
