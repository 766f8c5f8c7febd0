#include "controllers/terminal_smc/terminal_chain.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "controllers/terminal_smc/fast_terminal.hpp"
#include "core/math.hpp"

namespace smcv::controllers {

std::vector<core::Hypothesis> check(const TerminalChainParams& p) {
  std::vector<core::Hypothesis> h;
  const int r = p.order();
  const bool sized = r >= 2 && r <= kMaxChainOrder && p.beta.size() == p.alpha.size() && p.gamma.size() == p.alpha.size();
  h.push_back({fmt::format("2 <= r <= {}, r - 1 of each of alpha, beta, gamma", kMaxChainOrder), "(2.143)", sized,
               fmt::format("{} alpha, {} beta, {} gamma: r = alpha.size() + 1 = {}, must be in [2, {}] with as many of each",
                           p.alpha.size(), p.beta.size(), p.gamma.size(), r, kMaxChainOrder)});
  if (!sized) return h;
  for (int j = 0; j <= r - 2; ++j) {
    const double lo = static_cast<double>(r - j - 1) / (r - j);
    h.push_back({fmt::format("alpha{} > 0, beta{} > 0", j, j), "(2.144)",
                 std::isfinite(p.alpha[j]) && p.alpha[j] > 0 && std::isfinite(p.beta[j]) && p.beta[j] > 0,
                 fmt::format("alpha{} = {}, beta{} = {}, both must be finite and > 0", j, p.alpha[j], j, p.beta[j])});
    h.push_back({fmt::format("{:.4g} < gamma{} < 1", lo, j), "(2.144)",
                 std::isfinite(p.gamma[j]) && p.gamma[j] > lo && p.gamma[j] < 1,
                 fmt::format("gamma{} = {}, must be in ((r - j - 1) / (r - j), 1) = ({:.4g}, 1) for r = {}", j, p.gamma[j], lo, r)});
  }
  h.push_back({"k > 0", "(2.143)", std::isfinite(p.k) && p.k > 0, fmt::format("k = {}, must be finite and > 0", p.k)});
  h.push_back({"floor > 0", "(2.143)", std::isfinite(p.floor) && p.floor > 0, fmt::format("floor = {}, must be > 0", p.floor)});
  return h;
}

namespace {

using Series = std::array<double, kMaxChainOrder + 1>;   // Taylor coefficients x_k = x^(k) / k!

// next = x' + alpha x + beta |x|^gamma sgn(x) (2.143) to order n - 1, from x known to order n.
Series chain_level(const Series& x, int n, double alpha, double beta, double gamma, double floor) {
  const double ax = std::abs(x[0]), fx = std::max(ax, floor);
  const double ratio = std::pow(fx, gamma - 1);                      // |x0|^(gamma - 1), floored
  const double inv = core::sgn(x[0]) / fx;                           // 1 / x0, floored
  Series y{};                                                        // |x|^gamma sgn(x)
  y[0] = ax >= floor ? x[0] * ratio : core::sgn(x[0]) * std::pow(ax, gamma);
  for (int k = 1; k < n; ++k) {
    double acc = gamma * k * x[k] * ratio;                           // l = k: x_k y_0 / x_0
    for (int l = 1; l < k; ++l) acc += (gamma * l - (k - l)) * x[l] * y[k - l] * inv;
    y[k] = acc / k;
  }
  Series out{};
  for (int k = 0; k < n; ++k) out[k] = (k + 1) * x[k + 1] + alpha * x[k] + beta * y[k];
  return out;
}

}  // namespace

TerminalChainSigmas terminal_chain(const TerminalChainParams& p, std::span<const double> derivatives) {
  const int r = p.order();
  Series x{};                                         // e to order r, e^(r) = 0 for the known part
  double factorial = 1;
  for (int k = 0; k < r; ++k) {
    if (k > 0) factorial *= k;
    x[k] = derivatives[k] / factorial;
  }
  TerminalChainSigmas s;
  int n = r;                                          // the order to which x is known
  for (int j = 0; j <= r - 2; ++j, --n) {
    x = chain_level(x, n, p.alpha[j], p.beta[j], p.gamma[j], p.floor);
    s.sigma[j] = x[0];
    s.rate[j] = x[1];
  }
  s.top = s.sigma[r - 2];
  s.top_rate_known = s.rate[r - 2];
  return s;
}

double terminal_chain_time_bound(const TerminalChainParams& p, std::span<const double> derivatives, double eta) {
  const int r = p.order();
  const auto s = terminal_chain(p, derivatives);
  double time = relay_reaching_time(s.top, eta), B = std::abs(s.top);
  for (int j = r - 2; j >= 0; --j) {                  // sigma_j = 0 drives sigma_{j-1} (e for j = 0) to zero (2.142)
    const double start = j > 0 ? std::abs(s.sigma[j - 1]) : std::abs(derivatives[0]);
    B = std::max(start, B / p.alpha[j]);
    time += ftsm_convergence_time({p.alpha[j], p.beta[j], p.gamma[j], p.k, p.floor}, B);
  }
  return time;
}

}  // namespace smcv::controllers
