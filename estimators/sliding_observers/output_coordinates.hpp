#pragma once
// Linear-algebra helpers the linear observers of Section 2.2.1 share: the coordinate change that makes
// the outputs the last p states, T = [N^T; C] with N an orthonormal basis of ker C, so C T^-1 = [0 I_p]
// (Shtessel et al. 2014, Chap. 3.2; Edwards and Spurgeon 1998, Chap. 6.2), the observability test
// and the shape checks every observer's check() starts with.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::estimators {

Eigen::MatrixXd null_space(const Eigen::MatrixXd& C);   // orthonormal columns spanning ker C

struct OutputCoordinates {
  Eigen::MatrixXd T, T_inv;   // x_c = T x, C T^-1 = [0 I_p]
};
OutputCoordinates output_coordinates(const Eigen::MatrixXd& C);   // C of full row rank

// rank of [C; CA; ...; CA^(n-1)] = n, the detail naming the rank found (SVD, relative tolerance 1e-9).
core::Hypothesis observable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
// A n x n, B n x m, C p x n with 0 < p < n, all entries finite, C of full row rank p: the hypotheses,
// named by their matrix. `B_name` is "B" or "M".
std::vector<core::Hypothesis> check_shapes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                           const Eigen::MatrixXd& C, const char* equation, const char* B_name = "B");
int numerical_rank(const Eigen::MatrixXd& X);   // SVD, relative tolerance 1e-9

}  // namespace smcv::estimators
