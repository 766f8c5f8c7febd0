#include "analysis/studies/cstr_filters/filter_setting.hpp"

namespace smcv::analysis {

const char* to_string(FilterKind kind) {
  switch (kind) {
    case FilterKind::kEkf: return "EKF";
    case FilterKind::kSvsf: return "SVSF";
    case FilterKind::kRf: return "RF";
    case FilterKind::kCa: return "CA";
  }
  return "?";
}

std::vector<core::Hypothesis> check(const FilterSetting& f) {
  switch (f.kind) {
    case FilterKind::kEkf: return estimators::check(f.ekf);
    case FilterKind::kSvsf: return estimators::check(f.svsf);
    case FilterKind::kRf: {
      estimators::SvsfParams p;
      p.psi = f.svsf.psi;
      return estimators::check(p);
    }
    case FilterKind::kCa: return estimators::check(f.ca);
  }
  return {};
}

nlohmann::json parameters_json(const FilterSetting& f) {
  switch (f.kind) {
    case FilterKind::kEkf: return {{"q11", f.ekf.q11}, {"q12", f.ekf.q12}, {"q22", f.ekf.q22}};
    case FilterKind::kSvsf:
      return {{"phi1", f.svsf.phi[0]}, {"phi2", f.svsf.phi[1]}, {"psi1", f.svsf.psi[0]}, {"psi2", f.svsf.psi[1]}};
    case FilterKind::kRf: return {{"psi1", f.svsf.psi[0]}, {"psi2", f.svsf.psi[1]}};
    case FilterKind::kCa:
      return {{"alpha_bar", f.ca.alpha_bar}, {"beta_bar", f.ca.beta_bar}, {"iota_bar", f.ca.iota_bar},
              {"eta", f.ca.eta}, {"zeta", f.ca.zeta}, {"psi1", f.ca.psi[0]}, {"psi2", f.ca.psi[1]},
              {"N", f.ca.N}};
  }
  return {};
}

}  // namespace smcv::analysis
