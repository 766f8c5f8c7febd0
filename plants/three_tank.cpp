#include "plants/three_tank.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace smcv::plants {

std::vector<core::Hypothesis> check(const ThreeTankParams& p) {
  std::vector<core::Hypothesis> out;
  const std::pair<const char*, double> fields[] = {{"SA", p.SA},         {"Sn", p.Sn},         {"h_max", p.h_max},
                                                   {"Q_max", p.Q_max},   {"gamma1", p.gamma1}, {"gamma2", p.gamma2},
                                                   {"gamma3", p.gamma3}};
  for (const auto& [name, v] : fields)
    out.push_back({fmt::format("{} > 0", name), "Table 4.1", std::isfinite(v) && v > 0,
                   fmt::format("{} = {}, must be finite and > 0", name, v)});
  return out;
}

namespace {

// gamma Sn sgn(dh) sqrt(2 g |dh|): the flow through one opening, (4.46)-(4.49).
double flow(double gamma, double Sn, double dh) {
  return gamma * Sn * std::copysign(std::sqrt(2 * kWaterGravity * std::abs(dh)), dh);
}

}  // namespace

core::Vec3 three_tank_rates(const ThreeTankParams& p, const core::Vec3& h, const core::Vec2& Q) {
  const double h1 = h(0), h2 = h(1), h3 = h(2);
  const double Q13 = flow(p.gamma1, p.Sn, h1 - h3);   // (4.46)
  const double Q32 = flow(p.gamma3, p.Sn, h3 - h2);   // (4.47)
  const double Q20 = flow(p.gamma2, p.Sn, h2);        // (4.48)
  const double Q10 = flow(p.gamma2, p.Sn, h1);        // (4.49), gamma2 as printed
  return core::Vec3((Q(0) - Q13 - Q10) / p.SA,        // (4.43)
                    (Q(1) + Q32 - Q20) / p.SA,        // (4.45)
                    (Q13 - Q32) / p.SA);              // (4.44)
}

core::Vec2 limit_inflows(const ThreeTankParams& p, const core::Vec2& Q) {
  return core::Vec2(std::clamp(Q(0), 0.0, p.Q_max), std::clamp(Q(1), 0.0, p.Q_max));
}

core::Vec3 three_tank_step(const ThreeTankParams& p, const core::Vec3& h, const core::Vec2& Q, double Ts) {
  return h + Ts * three_tank_rates(p, h, limit_inflows(p, Q));
}

}  // namespace smcv::plants
