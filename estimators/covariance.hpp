#pragma once
// Covariance checks and the positive-semidefinite repair (3.65)-(3.67) of the combined filter.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"
#include "core/types.hpp"

namespace smcv::estimators {

// R symmetric positive definite (3.30); `field` names it in the message.
std::vector<core::Hypothesis> check_positive_definite(const core::Mat2& R, const char* field, const char* eq);
// Q symmetric positive semidefinite ((3.110)-(3.111)).
std::vector<core::Hypothesis> check_positive_semidefinite(const core::Mat2& Q, const char* field, const char* eq);

// (3.65)-(3.67) for n = 2 in closed form: L^T P* L = D*, eigenvalues d*_ii <= 0 replaced by
// eta r~_ii with R~ = L^T R L, P† = L D L^T. No allocation.
core::Mat2 psd_repair(const core::Mat2& p_star, const core::Mat2& R, double eta);

// The same for any n (Eigen's symmetric eigen-solver); the closed form is tested against it.
Eigen::MatrixXd psd_repair_general(const Eigen::MatrixXd& p_star, const Eigen::MatrixXd& R, double eta);

}  // namespace smcv::estimators
