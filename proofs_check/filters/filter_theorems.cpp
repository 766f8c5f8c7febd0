#include "proofs_check/filters/filter_theorems.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/random.hpp"
#include "estimators/svsf/svsf.hpp"
#include "plants/cstr_filter_model.hpp"

namespace smcv::proofs_check {

using core::Mat2;
using core::Vec2;

namespace {

TheoremCheck row(const char* theorem, const std::string& check, const std::string& measured, bool holds) {
  return {theorem, check, measured, holds};
}

}  // namespace

std::vector<TheoremCheck> filter_theorem_checks(const FilterTheoremSetting& st) {
  const Mat2& R = st.R;
  const auto model = std::make_shared<const plants::CstrFilterModel>(st.nominal);
  const plants::CstrDataset& d = st.data;
  std::vector<TheoremCheck> rows;

  {  // Theorem 1: SVSF with Phi = 0 and its reformulation, same data.
    estimators::SvsfParams p;
    p.psi = st.rf_psi;
    estimators::Svsf svsf(model, p);
    estimators::ReformulatedSvsf rf(model, p.psi);
    svsf.reset(d.y[0]);
    rf.reset(d.y[0]);
    double worst = 0;
    for (std::size_t k = 0; k + 1 < d.u.size(); ++k)
      worst = std::max(worst, (svsf.step(d.u[k], d.y[k + 1]) - rf.step(d.u[k], d.y[k + 1])).cwiseAbs().maxCoeff());
    rows.push_back(row("1", "max |x^_SVSF - x^_RF| over the run (3.16) vs (3.21)", fmt::format("{:.3g}", worst), worst <= 1e-9));
  }
  {  // Theorem 2 at every 50th step: tr P (3.43) at K_opt against 20 random gains.
    estimators::OptimalGainSvsf og(model, st.ekf, R, R);
    og.reset(d.y[0], R);
    core::Rng krng = core::make_rng(st.seed, 4242);
    int worse = 0, tried = 0;
    double min_gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < d.u.size(); ++k) {
      og.step(d.u[k], d.y[k + 1]);
      if (k % 50) continue;
      const Mat2 S = og.prior() + R;
      auto trace_P = [&](const Mat2& K) { return (K * S * K.transpose() + R - R * K.transpose() - K * R).trace(); };
      const double best = trace_P(og.gain());
      for (int t = 0; t < 20; ++t) {
        Mat2 K = og.gain();
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) K(i, j) += core::uniform(krng, -0.1, 0.1);
        const double gap = trace_P(K) - best;
        min_gap = std::min(min_gap, gap);
        worse += gap < -1e-15 * std::abs(best);
        ++tried;
      }
    }
    rows.push_back(row("2", fmt::format("tr P(K_opt) <= tr P(K) for {} random gains (3.45)-(3.46)", tried),
                       fmt::format("{} smaller, min gap {:.3g}", worse, min_gap), worse == 0));
  }
  {  // Theorem 3: the optimal-gain SVSF and the EKF, same Q and data.
    const auto q = st.ekf;
    estimators::Ekf ekf(model, q, R, R);
    estimators::OptimalGainSvsf og(model, q, R, R);
    ekf.reset(d.y[0], R);
    og.reset(d.y[0], R);
    double worst = 0;
    for (std::size_t k = 0; k + 1 < d.u.size(); ++k)
      worst = std::max(worst, (ekf.step(d.u[k], d.y[k + 1]) - og.step(d.u[k], d.y[k + 1])).cwiseAbs().maxCoeff());
    rows.push_back(row("3", "max |x^_EKF - x^_optimal-gain SVSF| over the run (3.49)-(3.51)", fmt::format("{:.3g}", worst),
                       worst <= 1e-9));
  }
  {  // Theorem 4: bounded noise (uniform, same variance), the tuned CA and a narrow-layer CA.
    const Vec2 b(std::sqrt(3 * R(0, 0)), std::sqrt(3 * R(1, 1)));
    core::Rng urng = core::make_rng(st.seed, 4343);
    plants::CstrDataset db = d;
    for (std::size_t k = 0; k < db.y.size(); ++k)
      db.y[k] = db.x[k] + Vec2(core::uniform(urng, -b(0), b(0)), core::uniform(urng, -b(1), b(1)));
    for (bool narrow : {false, true}) {
      estimators::CombinedParams p = st.ca;
      if (narrow) p.psi = {0.5 * b(0), 0.5 * b(1)};
      estimators::CombinedFilter ca(model, p, R, R);
      ca.reset(db.y[0], R);
      int v387 = 0, v388 = 0, outside = 0;
      for (std::size_t k = 0; k + 1 < db.u.size(); ++k) {
        const Vec2 prior = model->predict(ca.estimate(), db.u[k]);
        const Vec2& xh = ca.step(db.u[k], db.y[k + 1]);
        const Vec2 e = db.y[k + 1] - prior, x = db.x[k + 1];
        v387 += (x - xh).norm() > (db.y[k + 1] - xh).norm() + b.norm();
        for (int i = 0; i < 2; ++i)
          if (std::abs(e(i)) > p.psi[i]) {
            ++outside;
            v388 += std::abs(x(i) - xh(i)) > b(i);
          }
      }
      rows.push_back(row("4", fmt::format("(3.87) and, where |y~_i| > psi_i, (3.88); {} CA, |r_i| < sqrt3 sigma_i",
                                          narrow ? "narrow-layer (psi = b / 2)" : "tuned"),
                         fmt::format("{} and {} violations; {} samples outside the layer", v387, v388, outside),
                         v387 == 0 && v388 == 0));
    }
  }
  return rows;
}

}  // namespace smcv::proofs_check
