#pragma once
// The local linear model of Section 4.1.1, (4.1)-(4.8), (4.18)-(4.21): y_{k+1} = Z_k p_k with
// p_k = [y_k .. y_{k-ny+1}, u_k .. u_{k-nu+1}, 1] and Z_k = [A_k N_k B_k b_k].
//
// Dimensions follow the thesis's examples, not its prose (a known ambiguity of 4.1.1): n = r ny + m nu + 1
// regressor entries and zeta = vec(Z) in R^{r n} (33 for the three-tank system, r = 3, m = 2,
// ny = nu = 2; 18 for the CSTR, r = 2, m = 1, ny = 3, nu = 2). The prose's n = r(ny + 1) + m(nu + 1) + 1
// counts one more delay of each; the examples' vectors do not fit it.
#include <vector>

#include <Eigen/Core>

#include "core/records.hpp"

namespace smcv::plants {

struct NarxShape {
  int r = 0;    // outputs
  int m = 0;    // inputs
  int ny = 0;   // delayed outputs, >= 1 (4.1)
  int nu = 0;   // delayed inputs, >= 2 (4.1)
  int n() const { return r * ny + m * nu + 1; }   // regressor entries (4.5)
  int weights() const { return r * n(); }        // dim zeta (4.8)
  int state() const { return r * ny + m * (nu - 1) + r; }   // dim x of (4.19)
};

// r, m >= 1, ny >= 1, nu >= 2 (4.1), and at most 10^4 weights (absurd work otherwise).
std::vector<core::Hypothesis> check(const NarxShape& s);
// "p = [y_k .. y_k-1; u_k .. u_k-1; 1], 11 entries (r = 3, m = 2, ny = 2, nu = 2)" for the reports.
std::string describe(const NarxShape& s);

// The data of (4.16): the last ny outputs and the last nu - 1 inputs, newest first. regressor()
// writes p_k for the input u_k; advance() records (y_{k+1}, u_k). No allocation after construction.
class NarxRegressor {
 public:
  explicit NarxRegressor(const NarxShape& shape);   // throws core::InvalidParameter (check())
  void reset(const Eigen::VectorXd& y0, const Eigen::VectorXd& u_prev);   // all delays equal
  void regressor(const Eigen::VectorXd& u_k, Eigen::VectorXd& p) const;   // p_k (4.5)
  void advance(const Eigen::VectorXd& y_next, const Eigen::VectorXd& u_k);
  const Eigen::VectorXd& outputs() const { return ybar_; }        // y_k .. y_{k-ny+1}
  const Eigen::VectorXd& past_inputs() const { return ubar_; }    // u_{k-1} .. u_{k-nu+1}
  const NarxShape& shape() const { return shape_; }

 private:
  NarxShape shape_;
  Eigen::VectorXd ybar_, ubar_;
};

// The state-space form (4.19)-(4.21) of Z: x = [y_k .. y_{k-ny+1}; u_{k-1} .. u_{k-nu+1}; b],
// x_{k+1} = A x_k + B u_k, y_k = C x_k.
struct NarxStateSpace {
  Eigen::MatrixXd A, B, C;
};
NarxStateSpace narx_state_space(const NarxShape& shape, const Eigen::MatrixXd& Z);
// The same into `out`, whose matrices already have their sizes (no allocation): the loop's form.
void fill_narx_state_space(const NarxShape& shape, const Eigen::Ref<const Eigen::MatrixXd>& Z, NarxStateSpace& out);
// The state of (4.19) into `x` (size shape.state()), no allocation.
void fill_narx_state(const NarxRegressor& h, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x);

// The state of (4.19) for a regressor's history and bias b.
Eigen::VectorXd narx_state(const NarxRegressor& h, const Eigen::VectorXd& b);

}  // namespace smcv::plants
