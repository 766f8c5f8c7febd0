#include "analysis/studies/cm_smc/cstr_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "analysis/common/sampled_loop.hpp"
#include "core/math.hpp"
#include "core/random.hpp"

namespace smcv::analysis {

const char* controller_name(CstrController c) {
  switch (c) {
    case CstrController::kPredictive: return "PC";
    case CstrController::kCmSmc: return "CM-SMC";
    case CstrController::kAsmc: return "A-SMC";
    case CstrController::kHuang: return "Huang-ASMC";
  }
  return "?";
}

proofs_check::CstrSlidingBounds sliding_bounds(const CstrExperiment& x) {
  auto b = proofs_check::cstr_sliding_bounds(x.plant, x.box, x.lambda, x.cm.u_max, x.box_cells,
                                             60.0 / x.controller_time_unit_s);
  for (core::Certified* c : {&b.v_M, &b.m_m, &b.m_M, &b.z_dd_M})
    *c = {c->value * x.concentration_scale, c->lo * x.concentration_scale, c->hi * x.concentration_scale};
  return b;
}

double cstr_reference(const CstrExperiment& x, double t_min) {
  for (const auto& r : x.references)
    if (t_min <= r.until_min) return r.value;
  return x.references.back().value;
}

double cstr_training_input(const CstrExperiment& x, double t_s) {
  const long segment = static_cast<long>(std::floor(t_s / x.training.segment_s));
  core::Rng rng = core::make_rng(x.training.seed, static_cast<std::uint64_t>(segment));
  const double omega = core::uniform(rng, x.training.omega_lo, x.training.omega_hi);
  const double A = core::uniform(rng, x.training.A_lo, x.training.A_hi);
  return A * std::cos(omega * t_s);   // (4.95)
}

namespace {

// One fine step h of the CSTR (3.102) with u held: RK4 (sampled_loop.hpp).
core::Vec2 cstr_rk4_step(const plants::CstrParams& p, const core::Vec2& x, double u, double h) {
  auto field = [&](const core::Vec2& y) -> core::Vec2 { return plants::cstr_rates(p, y, u); };
  return rk4_step(x, field(x), h, field);
}

bool in_box(const proofs_check::CstrBox& b, const core::Vec2& x) {
  return b.x1_lo <= x(0) && x(0) <= b.x1_hi && b.x2_lo <= x(1) && x(1) <= b.x2_hi;
}

class Algorithm1 final : public SlidingLaw {
 public:
  explicit Algorithm1(const controllers::CmSmcParams& p) : c_(p) {}
  double step(double sigma, double u_star, double dt) override { return c_.step(sigma, u_star, +1.0, dt); }   // sgn m = +1 (4.87)
  double gain() const override { return c_.gain(); }
  double eta() const override { return c_.eta(); }

 private:
  controllers::CmSmc c_;
};

CstrRun run_loop(const CstrExperiment& x, CstrController c, SlidingLaw* law) {
  estimators::NarxIdentifier id(x.shape, x.kalman);
  plants::NarxRegressor history(x.shape);
  Eigen::VectorXd p(x.shape.n()), y(2), u(1);
  const double Ts = x.Ts_s / 60.0, h = Ts / x.substeps;   // [min]
  // One sampling interval: `substep(j, x)` applies its input over h, advances x and returns the input;
  // then the identifier sees {y_k+1, p_k} with the interval's mean input (4.16).
  auto advance = [&](core::Vec2& xs, const auto& substep) {
    double sum = 0;
    for (int j = 0; j < x.substeps; ++j) sum += substep(j, xs);
    u << sum / x.substeps;
    history.regressor(u, p);
    y << x.concentration_scale * xs(0), xs(1);
    id.update(p, y);
    history.advance(y, u);
  };
  core::Vec2 xs = x.x0;
  const double c_scale = x.concentration_scale;
  y << c_scale * xs(0), xs(1);
  history.reset(y, Eigen::VectorXd::Zero(1));
  const long n_train = std::lround(x.training_min / Ts);
  for (long k = 0; k < n_train; ++k) {
    const double ut = cstr_training_input(x, k * x.Ts_s);
    advance(xs, [&](int, core::Vec2& s) {
      s = cstr_rk4_step(x.plant, s, ut, h);
      return ut;
    });
  }
  // The run from x0 again, the model still adapting.
  CstrRun r;
  xs = x.x0;
  y << c_scale * xs(0), xs(1);
  history.reset(y, Eigen::VectorXd::Zero(1));
  std::unique_ptr<controllers::PredictiveController> pc;
  if (c == CstrController::kPredictive || c == CstrController::kCmSmc) pc = std::make_unique<controllers::PredictiveController>(x.shape, x.pc);
  std::optional<controllers::PlestanAsmc> asmc;
  std::optional<controllers::HuangAsmc> huang;
  if (c == CstrController::kAsmc) asmc.emplace(x.asmc);
  if (c == CstrController::kHuang) huang.emplace(x.huang);
  std::unique_ptr<Algorithm1> alg1;
  if (c == CstrController::kCmSmc && !law) law = (alg1 = std::make_unique<Algorithm1>(x.cm)).get();
  const double per_minute = 60.0 / x.controller_time_unit_s;
  const double hc = h * per_minute;   // the fine step in the controllers' time
  proofs_check::ExcursionCertificate cert;
  const long n_run = std::lround(x.run_min / Ts);
  double prev_x1 = xs(0), prev_u = 0, prev_sample_u = 0, z_prev = cstr_reference(x, 0), se = 0, su = 0;
  bool active = false;
  Excursion ex;
  for (long k = 0; k < n_run; ++k) {
    const double t_k = k * Ts;
    double u_star = 0;
    if (pc) {
      const Eigen::VectorXd z_ref = Eigen::VectorXd::Constant(1, c_scale * cstr_reference(x, t_k + x.pc_ahead * Ts));   // (4.36)
      u_star = pc->step(id.Z(), history, z_ref)(0);
      r.failed_solves += !pc->status().ok;
    }
    advance(xs, [&](int j, core::Vec2& s) {
      const double t = t_k + j * h, zr = cstr_reference(x, t), e = c_scale * (zr - s(0));
      const double x1_dot = (k == 0 && j == 0) ? 0.0 : c_scale * (s(0) - prev_x1) / hc;
      const double sigma = -x1_dot + x.lambda * e;                                  // (4.82), z_ref' = 0
      if (law) {   // Theorem 6's monitor, on the controller's sigma and gain before this step's update
        const bool outside = std::abs(sigma) > x.cm.psi, step = zr != z_prev;
        if (active && (step || !outside)) {
          ex.duration = (t - ex.t1) * per_minute;
          ex.ended_by_step = step;
          r.excursions.push_back(ex);
          active = false;
        }
        if (!active && outside && !(k == 0 && j == 0)) {
          active = true;
          ex = {t, std::abs(sigma), law->gain(), -1, 0, law->gain(), 0, true, false, false, "", false};
          cert = proofs_check::certify_excursion(x.plant, s(0), s(1), core::sgn(sigma),
                                                 {std::abs(sigma), x.cm.psi, law->gain(), x.cm.kappa, 0, 0,
                                                  x.cm.u_max, 0, hc},
                                                 x.lambda, c_scale, per_minute, x.excursion_r1, x.excursion_r2, x.box_cells);
          ex.certified = cert.certified;
          ex.invariant = cert.invariant;
          ex.why = cert.why;
          ex.bound = cert.bound.T;
          ex.gain_bound = cert.bound.gain_peak;
        }
        if (active) ex.in_box &= in_box(cert.box, s);
      }
      double ui = u_star;
      switch (c) {
        case CstrController::kPredictive: break;
        case CstrController::kCmSmc: ui = law->step(sigma, u_star, hc); break;
        case CstrController::kAsmc: ui = asmc->step(sigma, hc); break;
        case CstrController::kHuang: ui = huang->step(sigma, +1.0, hc); break;
      }
      if (active) ex.max_gain = std::max(ex.max_gain, law->gain());
      r.in_box &= in_box(x.box, s);
      se += e * e * h;
      su += ui * ui * h;
      r.switchings_fine += ui * prev_u < 0;
      if (ui != 0) prev_u = ui;
      if (j == 0) {
        r.switchings_sampled += ui * prev_sample_u < 0;
        if (ui != 0) prev_sample_u = ui;
        r.t.push_back(t);
        r.x1.push_back(s(0));
        r.x2.push_back(s(1));
        r.u.push_back(ui);
        r.z_ref.push_back(zr);
        r.sigma.push_back(sigma);
        r.gain.push_back(law ? law->gain() : asmc ? asmc->gain() : huang ? huang->gain() : 0.0);
        r.eta.push_back(c == CstrController::kCmSmc ? law->eta() : c == CstrController::kPredictive ? 1.0 : 0.0);
      }
      z_prev = zr;
      prev_x1 = s(0);
      s = cstr_rk4_step(x.plant, s, ui, h);
      return ui;
    });
  }
  if (active) {
    ex.duration = -1;
    r.excursions.push_back(ex);
  }
  r.mean_e2 = se / x.run_min;
  r.mean_u2 = su / x.run_min;
  r.identifier_healthy = id.health().ok;
  r.final_weight_change = id.weight_change();
  return r;
}

}  // namespace

CstrRun run_cstr(const CstrExperiment& x, CstrController c) { return run_loop(x, c, nullptr); }
CstrRun run_cstr_with_law(const CstrExperiment& x, SlidingLaw& law) { return run_loop(x, CstrController::kCmSmc, &law); }

}  // namespace smcv::analysis
