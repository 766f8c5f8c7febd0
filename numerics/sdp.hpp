#pragma once
// Linear matrix inequalities solved by CSDP (Debian libsdp-dev; Borchers 1999, "CSDP, a C library for
// semidefinite programming", Optim. Methods Softw. 11), behind one thin wrapper:
//   minimize c^T y  subject to  F0_b + sum_i y_i F_ib >= 0 for every block b,
// which is CSDP's dual problem with A_i = F_i and C = -F0. A block is a symmetric matrix inequality or,
// with `diagonal`, a set of scalar inequalities (only the diagonals of its matrices are read).
// The result carries CSDP's return code and its meaning; the caller checks what it needs of y (a
// certificate is verified by the caller, never trusted from the code alone). CSDP's easy_sdp prints
// its iterations to stdout: the wrapper silences the process's stdout for the call (not thread-safe;
// designs run at load time) and, as CSDP does, reads an optional param.csdp in the working directory,
// which can change the solver's path but not what the caller verifies.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace smcv::numerics {

struct LmiBlock {
  Eigen::MatrixXd F0;                  // size s x s, symmetric
  std::vector<Eigen::MatrixXd> F;      // one s x s symmetric matrix per variable
  bool diagonal = false;
};

struct SdpResult {
  Eigen::VectorXd y;
  int code = -1;                       // CSDP's return code (0: solved)
  std::string meaning;                 // "solved", "dual infeasible (the LMI has no solution)", ...
  double primal_objective = 0, dual_objective = 0;
  bool solved() const { return code == 0 || code == 3; }   // 3: partial success (tolerance within 1000x)
};

// Throws core::InvalidParameter on inconsistent sizes or non-finite data.
SdpResult solve_lmi(const std::vector<LmiBlock>& blocks, const Eigen::VectorXd& c);

}  // namespace smcv::numerics
