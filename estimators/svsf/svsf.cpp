#include "estimators/svsf/svsf.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::estimators {

std::vector<core::Hypothesis> check(const SvsfParams& p) {
  std::vector<core::Hypothesis> h;
  for (int i = 0; i < 2; ++i) {
    h.push_back({fmt::format("svsf.phi{} in [0, 1)", i + 1), "(3.9)", p.phi[i] >= 0 && p.phi[i] < 1,
                 fmt::format("svsf.phi{} = {}, must lie in [0, 1)", i + 1, p.phi[i])});
    h.push_back({fmt::format("svsf.psi{} > 0", i + 1), "(3.17)", p.psi[i] > 0 && std::isfinite(p.psi[i]),
                 fmt::format("svsf.psi{} = {}, must be > 0 and finite", i + 1, p.psi[i])});
  }
  return h;
}

Svsf::Svsf(ModelPtr model, const SvsfParams& params) : model_(require_model(std::move(model))), p_(params) {
  core::require_all(check(params));
}

void Svsf::reset(const core::Vec2& y0) {
  x_ = x_pred_ = y0;
  e_post_.setZero();
}

const core::Vec2& Svsf::step(double u, const core::Vec2& y_next) {
  x_pred_ = model_->predict(x_, u);                                          // (3.13)
  const core::Vec2 e_prior = y_next - x_pred_;                              // (3.14)
  const core::Vec2 phi(p_.phi[0], p_.phi[1]);
  const core::Vec2 gain = (e_prior.cwiseAbs() + phi.cwiseProduct(e_post_.cwiseAbs()))
                              .cwiseProduct(sat_psi(e_prior, p_.psi));      // (3.15)
  x_ = x_pred_ + gain;                                                      // (3.16)
  e_post_ = y_next - x_;                                                    // (3.12) for k + 1
  return x_;
}

ReformulatedSvsf::ReformulatedSvsf(ModelPtr model, const std::array<double, 2>& psi)
    : model_(require_model(std::move(model))), psi_(psi) {
  SvsfParams p;
  p.psi = psi;
  core::require_all(check(p));
}

void ReformulatedSvsf::reset(const core::Vec2& y0) { x_ = x_pred_ = y0; }

const core::Vec2& ReformulatedSvsf::step(double u, const core::Vec2& y_next) {
  x_pred_ = model_->predict(x_, u);                                          // (3.19)
  const core::Vec2 e_prior = y_next - x_pred_;                              // (3.20)
  const core::Vec2 lambda = core::Vec2::Ones() - sat_psi(e_prior, psi_).cwiseAbs();   // (3.22)
  x_ = y_next - lambda.cwiseProduct(e_prior);                               // (3.21)
  return x_;
}

}  // namespace smcv::estimators
