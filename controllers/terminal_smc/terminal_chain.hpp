#pragma once
// The fast terminal chain of Section 2.1.6 (Yu and Zhihong 2002) for any relative degree 2 <= r <= kMaxChainOrder:
//   sigma0 = e' + alpha0 e + beta0 |e|^gamma0 sgn(e)
//   sigma_j = sigma_{j-1}' + alpha_j sigma_{j-1} + beta_j |sigma_{j-1}|^gamma_j sgn(sigma_{j-1}),  j = 1 .. i = r - 2  (2.143)
//   0 < alpha_j, 0 < beta_j, (r - j - 1) / (r - j) < gamma_j < 1                                           (2.144)
// driven by a first-order relay on sigma_i: e^(r) = Psi + Gamma u, u cancels the known part of sigma_i' and adds
// -k sgn(sigma_i). Once sigma_i = 0, sigma_{i-1}, ..., sigma0 and then e reach zero in turn, each within (2.142).
// The derivatives of every sigma_j are carried as truncated Taylor series in time (e's known derivatives e, e',
// ..., e^(r-1), and e^(r) = 0 for the known part); |x|^gamma sgn(x) of a series by the power rule y' x = gamma y x'
// (Taylor coefficients y_k = sum_{l=1..k} (gamma l - (k - l)) x_l y_{k-l} / (k x_0)). Its singular factors
// |x|^(gamma-1) and 1 / x are evaluated at max(|x|, floor), as fast_terminal.hpp.
#include <array>
#include <span>
#include <vector>

#include "core/records.hpp"

namespace smcv::controllers {

inline constexpr int kMaxChainOrder = 6;   // the largest relative degree r the chain's fixed-size series carry

struct TerminalChainParams {
  std::vector<double> alpha, beta, gamma;   // (2.143)-(2.144), j = 0 .. r - 2: r - 1 each, so r = alpha.size() + 1
  double k = 0;                             // relay gain on sigma_{r-2}, > 0
  double floor = 0;                         // > 0, the floor of the singular factors

  int order() const { return static_cast<int>(alpha.size()) + 1; }
};

// 2 <= r <= kMaxChainOrder with as many beta_j and gamma_j as alpha_j, (2.144), k > 0, floor > 0.
std::vector<core::Hypothesis> check(const TerminalChainParams& p);

struct TerminalChainSigmas {
  std::array<double, kMaxChainOrder - 1> sigma{};   // sigma_0 .. sigma_{r-2} (2.143)
  std::array<double, kMaxChainOrder - 1> rate{};    // sigma_j', exact for j < r - 2; for sigma_{r-2} without e^(r)
  double top = 0, top_rate_known = 0;               // sigma_{r-2} and the known part of its rate (sigma_{r-2}' - e^(r))
};

// The chain (2.143) and its rates from e, e', ..., e^(r-1) (`derivatives` holds r values). Does not allocate.
TerminalChainSigmas terminal_chain(const TerminalChainParams& p, std::span<const double> derivatives);

// sigma_{r-2} reaches zero within |sigma_{r-2}(t0)| / eta (k >= Psi_M + eta, Gamma = 1), then sigma_{r-3}, ...,
// sigma_0 and e within (2.142) from a priori bounds: while |sigma_j| <= B_j, |sigma_{j-1}| <= B_{j-1} =
// max(|sigma_{j-1}(t0)|, B_j / alpha_j) (and |e| <= max(|e(t0)|, B_0 / alpha_0)), starting from B_{r-2} = |sigma_{r-2}(t0)|.
double terminal_chain_time_bound(const TerminalChainParams& p, std::span<const double> derivatives, double eta);

}  // namespace smcv::controllers
