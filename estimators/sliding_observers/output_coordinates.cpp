#include "estimators/sliding_observers/output_coordinates.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

namespace smcv::estimators {

using Eigen::MatrixXd;

MatrixXd null_space(const MatrixXd& C) {
  const Eigen::JacobiSVD<MatrixXd> svd(C, Eigen::ComputeFullV);
  const int r = numerical_rank(C);
  return svd.matrixV().rightCols(C.cols() - r);
}

OutputCoordinates output_coordinates(const MatrixXd& C) {
  const long n = C.cols(), p = C.rows();
  OutputCoordinates oc{MatrixXd(n, n), MatrixXd(n, n)};
  const MatrixXd N = null_space(C);
  oc.T << N.transpose(), C;
  oc.T_inv << N, C.transpose() * (C * C.transpose()).inverse();
  (void)p;
  return oc;
}

int numerical_rank(const MatrixXd& X) {
  if (X.size() == 0) return 0;
  const Eigen::JacobiSVD<MatrixXd> svd(X);
  const auto& s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i) r += s(i) > 1e-9 * std::max(1.0, s(0));
  return r;
}

core::Hypothesis observable(const MatrixXd& A, const MatrixXd& C) {
  const long n = A.rows(), p = C.rows();
  MatrixXd O(n * p, n);
  MatrixXd CAk = C;
  for (long k = 0; k < n; ++k) {
    O.middleRows(k * p, p) = CAk;
    CAk = CAk * A;
  }
  const int r = numerical_rank(O);
  return {"(A, C) observable", "(2.159)-(2.160)", r == n,
          fmt::format("rank [C; CA; ...; CA^{}] = {}, must be n = {}", n - 1, r, n)};
}

std::vector<core::Hypothesis> check_shapes(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C,
                                           const char* equation, const char* B_name) {
  const long n = A.rows();
  std::vector<core::Hypothesis> h;
  h.push_back({"A", equation, A.cols() == n && n > 0 && A.allFinite(),
               fmt::format("A is {} x {}, must be square, non-empty and finite", A.rows(), A.cols())});
  h.push_back({B_name, equation, B.rows() == n && B.cols() > 0 && B.allFinite(),
               fmt::format("{} is {} x {}, must have n = {} rows, at least one column, finite entries", B_name, B.rows(),
                           B.cols(), n)});
  h.push_back({"C", equation, C.cols() == n && C.rows() > 0 && C.rows() < n && C.allFinite(),
               fmt::format("C is {} x {}, must have n = {} columns and 0 < p < n rows, finite entries", C.rows(), C.cols(), n)});
  if (!core::all_hold(h)) return h;
  h.push_back({"C full row rank", equation, numerical_rank(C) == C.rows(),
               fmt::format("rank C = {}, must be p = {}", numerical_rank(C), C.rows())});
  return h;
}

}  // namespace smcv::estimators
