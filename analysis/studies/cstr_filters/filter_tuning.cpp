#include "analysis/studies/cstr_filters/filter_tuning.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "analysis/common/distributed_jobs.hpp"
#include "analysis/common/mpi_session.hpp"
#include "analysis/common/parallel_errors.hpp"
#include "analysis/common/progress.hpp"
#include "core/random.hpp"
#include "plants/cstr_filter_model.hpp"

namespace smcv::analysis {

using core::Mat2;
using core::Vec2;

namespace {

// Runs any filter type with reset(y0[, P0]) / step(u, y) over the data.
template <class Filter, class Reset>
double run(Filter& f, Reset&& reset, const plants::CstrDataset& d, bool include_k0, std::vector<Vec2>* est) {
  reset(f, d.y[0]);
  double sum = include_k0 ? (d.x[0] - d.y[0]).squaredNorm() : 0.0;
  if (est) est->assign(1, d.y[0]);
  for (std::size_t k = 0; k + 1 < d.u.size(); ++k) {
    const Vec2& xh = f.step(d.u[k], d.y[k + 1]);
    sum += (d.x[k + 1] - xh).squaredNorm();
    if (est) est->push_back(xh);
  }
  return sum / static_cast<double>(d.u.size() - (include_k0 ? 0 : 1));
}

}  // namespace

double filter_cost(const FilterSetting& f, const plants::CstrDataset& d, const plants::CstrParams& nominal, const Mat2& R,
                   bool include_k0, std::vector<Vec2>* est) {
  const auto model = std::make_shared<const plants::CstrFilterModel>(nominal);
  double J = 0;
  switch (f.kind) {
    case FilterKind::kEkf: {
      estimators::Ekf ekf(model, f.ekf, R, R);   // P0 = R (3.107)
      J = run(ekf, [&](auto& x, const Vec2& y0) { x.reset(y0, R); }, d, include_k0, est);
      if (!ekf.health().ok) return std::numeric_limits<double>::infinity();
      break;
    }
    case FilterKind::kSvsf: {
      estimators::Svsf s(model, f.svsf);
      J = run(s, [&](auto& x, const Vec2& y0) { x.reset(y0); }, d, include_k0, est);
      break;
    }
    case FilterKind::kRf: {
      estimators::ReformulatedSvsf s(model, f.svsf.psi);
      J = run(s, [&](auto& x, const Vec2& y0) { x.reset(y0); }, d, include_k0, est);
      break;
    }
    case FilterKind::kCa: {
      estimators::CombinedFilter ca(model, f.ca, R, R);   // P†0 = R (3.107)
      J = run(ca, [&](auto& x, const Vec2& y0) { x.reset(y0, R); }, d, include_k0, est);
      if (!ca.health().ok) return std::numeric_limits<double>::infinity();
      break;
    }
  }
  return std::isfinite(J) ? J : std::numeric_limits<double>::infinity();
}

double measurement_cost(const plants::CstrDataset& d, bool include_k0) {
  double sum = 0;
  for (std::size_t k = include_k0 ? 0 : 1; k < d.u.size(); ++k) sum += (d.x[k] - d.y[k]).squaredNorm();
  return sum / static_cast<double>(d.u.size() - (include_k0 ? 0 : 1));
}

namespace {

// The search spaces of Section 3.5.1 in coordinates with plain box bounds: widths and Q diagonals
// in log10, q12 = rho sqrt(q11 q22) with |rho| <= 1 (Q PSD by construction, (3.111)),
// beta_bar = s (1 - alpha_bar) with s in (0, 1) ((3.64) by construction), N rounded down.
struct Space {
  std::vector<double> lo, hi;
  FilterSetting decode(FilterKind kind, const double* x) const {
    FilterSetting f;
    f.kind = kind;
    switch (kind) {
      case FilterKind::kEkf: {
        const double q11 = std::pow(10.0, x[0]), q22 = std::pow(10.0, x[1]);
        f.ekf = {q11, x[2] * std::sqrt(q11 * q22), q22};
        break;
      }
      case FilterKind::kSvsf:
        f.svsf.phi = {x[0], x[1]};
        f.svsf.psi = {std::pow(10.0, x[2]), std::pow(10.0, x[3])};
        break;
      case FilterKind::kRf:
        f.svsf.psi = {std::pow(10.0, x[0]), std::pow(10.0, x[1])};
        break;
      case FilterKind::kCa:
        f.ca.alpha_bar = x[0];
        f.ca.beta_bar = x[1] * (1 - x[0]);
        f.ca.iota_bar = x[2];
        f.ca.eta = x[3];
        f.ca.zeta = x[4];
        f.ca.psi = {std::pow(10.0, x[5]), std::pow(10.0, x[6])};
        f.ca.N = static_cast<int>(std::floor(x[7]));
        break;
    }
    return f;
  }
};

Space space(FilterKind kind) {
  constexpr double e = 1e-6;
  switch (kind) {
    case FilterKind::kEkf: return {{-10, -10, -1}, {4, 4, 1}};
    case FilterKind::kSvsf: return {{0, 0, -5, -5}, {1 - e, 1 - e, 6, 6}};
    case FilterKind::kRf: return {{-5, -5}, {6, 6}};
    case FilterKind::kCa: return {{e, e, 0, e, 0, -5, -5, 1}, {1 - e, 1 - e, 1, 1, 1, 6, 6, 400.999}};
  }
  return {};
}

struct Job {
  int training;
  FilterKind kind;
};

// A training result as one JSON line (run_jobs) and back: the best point travels as the optimizer's x
// and is decoded again (Space::decode), a cost that never became finite as null.
std::string text_of(const TrainingResult& r) {
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return nlohmann::json{{"training", r.training}, {"kind", static_cast<int>(r.kind)}, {"J", finite(r.J)},
                        {"evaluations", r.evaluations}, {"seconds", r.seconds}, {"exceedings", r.exceedings},
                        {"exceedings_possible", r.exceedings_possible}, {"x", r.best_x}, {"start_J", finite(r.start_J)}}
      .dump();
}
TrainingResult result_of_text(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  auto number = [](const nlohmann::json& v) { return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>(); };
  TrainingResult r;
  r.training = j["training"].get<int>();
  r.kind = static_cast<FilterKind>(j["kind"].get<int>());
  r.J = number(j["J"]);
  r.evaluations = j["evaluations"].get<int>();
  r.seconds = j["seconds"].get<double>();
  r.exceedings = j["exceedings"].get<long>();
  r.exceedings_possible = j["exceedings_possible"].get<long>();
  r.best_x = j["x"].get<std::vector<double>>();
  r.best = space(r.kind).decode(r.kind, r.best_x.data());
  r.start_J = number(j["start_J"]);
  return r;
}

}  // namespace

StudyResult run_study(const CstrStudy& st, int budget, int threads, bool progress) {
  StudyResult out;
  const plants::CstrParams nominal = plants::cstr_nominal();
  const Mat2 R = st.R();
  const long train_steps = std::lround(st.training_span_min * 60 / 0.1);   // Ts = 0.1 s
  std::vector<double> u_train(static_cast<std::size_t>(train_steps) + 1);
  for (long k = 0; k <= train_steps; ++k) u_train[static_cast<std::size_t>(k)] = plants::cstr_training_input(k);
  std::vector<plants::CstrDataset> data(static_cast<std::size_t>(st.training_models));
  for (int j = 0; j < st.training_models; ++j) {
    // (3.95), redrawn while the Euler trajectory (3.102) of the draw leaves the physical range:
    // an "ignited" draw (high Tf, low E/R) heats up until k0 exp(-E/(R T)) Ts > 2 and explicit
    // Euler diverges, so it has no true states to train on. Rejections are counted and reported.
    core::Rng prng = core::make_rng(st.training_seed, static_cast<std::uint64_t>(j));
    core::Rng nrng = core::make_rng(st.training_seed, 1000 + static_cast<std::uint64_t>(j));   // one fixed realization
    for (int attempt = 0;; ++attempt) {
      const plants::CstrParams p = plants::cstr_training_model(nominal, st.variation_percent, prng);
      if (attempt >= 1000) throw std::runtime_error("no training model with a bounded trajectory in 1000 draws");
      plants::CstrDataset d = plants::simulate_cstr(p, u_train, R, nrng);
      const bool physical = std::all_of(d.x.begin(), d.x.end(), [&](const Vec2& x) {
        return x.allFinite() && x(0) >= 0 && x(0) <= 2 * p.CAf && x(1) > 0 && x(1) < 1000;
      });
      if (!physical) {
        ++out.rejected_models;
        nrng = core::make_rng(st.training_seed, 1000 + static_cast<std::uint64_t>(j));
        continue;
      }
      out.training_models.push_back(p);
      data[static_cast<std::size_t>(j)] = std::move(d);
      break;
    }
  }

  const auto t_start = std::chrono::steady_clock::now();
  Progress line(progress, 2);
  std::vector<TrainingResult> results;
  auto optimize = [&](const Job& job, const FilterSetting* start) {
    const auto t0 = std::chrono::steady_clock::now();
    const Space sp = space(job.kind);
    const plants::CstrDataset& d = data[static_cast<std::size_t>(job.training)];
    const int maxeval = budget > 0 ? budget : st.budget.at(to_string(job.kind));
    TrainingResult r{job.training, job.kind, std::numeric_limits<double>::infinity(), 0, 0, 0, 0, {}, sp.lo, -1};
    r.best = sp.decode(job.kind, r.best_x.data());
    auto objective = [&](const std::vector<double>& x) {
      const FilterSetting f = sp.decode(job.kind, x.data());
      const double J = filter_cost(f, d, nominal, R, false);
      ++r.evaluations;
      if (J < r.J) r.J = J, r.best = f, r.best_x = x;
      if (r.evaluations % 250 == 0)
        line.update([&] {
          return fmt::format("tune: training {} {}: {}/{} evaluations, best J {:.6g}", job.training + 1, to_string(job.kind),
                             r.evaluations, maxeval, r.J);
        });
      return std::isfinite(J) ? J : 1e6;   // ISRES ranks; a lost filter ranks last
    };
    std::vector<double> x0(sp.lo.size());
    for (std::size_t i = 0; i < x0.size(); ++i) x0[i] = 0.5 * (sp.lo[i] + sp.hi[i]);
    if (start) {   // Theorem 5: the CA search starts from the RF optimum, iota_bar = 0
      x0 = {0.1, 0.1, 0.0, 0.5, 0.5, std::log10(start->svsf.psi[0]), std::log10(start->svsf.psi[1]), 10.0};
      r.start_J = objective(x0);
    }
    nlopt::srand(core::mix_seed(st.training_seed, 77 + 10 * static_cast<std::uint64_t>(job.training) +
                                                      static_cast<std::uint64_t>(job.kind)));
    nlopt::opt opt(nlopt::GN_ISRES, static_cast<unsigned>(x0.size()));
    opt.set_lower_bounds(sp.lo);
    opt.set_upper_bounds(sp.hi);
    opt.set_maxeval(std::max(1, maxeval - r.evaluations));
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          return (*static_cast<decltype(objective)*>(data))(x);
        },
        &objective);
    double minf = 0;
    try {
      opt.optimize(x0, minf);
    } catch (const std::exception&) {   // roundoff or forced stop: the best point seen stands
    }
    if (job.kind == FilterKind::kCa) {
      const auto model = std::make_shared<const plants::CstrFilterModel>(nominal);
      estimators::CombinedFilter ca(model, r.best.ca, R, R);
      run(ca, [&](auto& x, const Vec2& y0) { x.reset(y0, R); }, d, false, nullptr);
      r.exceedings = ca.exceedings();
      r.exceedings_possible = 2 * ca.steps();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };

  // Phase 1: EKF, SVSF and the reformulated SVSF; phase 2: CA from each RF optimum (Theorem 5).
  std::vector<Job> phase1;
  for (int j = 0; j < st.training_models; ++j)
    for (FilterKind k : {FilterKind::kEkf, FilterKind::kSvsf, FilterKind::kRf}) phase1.push_back({j, k});
  // Each phase's jobs over the threads, or the MPI ranks (distributed_jobs.hpp); every rank gets the results.
  auto results_of = [&](const std::vector<std::string>& texts) {
    std::vector<TrainingResult> rs;
    for (const auto& text : texts) rs.push_back(result_of_text(text));
    return rs;
  };
  const std::vector<TrainingResult> r1 = results_of(run_jobs(static_cast<int>(phase1.size()), threads, [&](int i) {
    return text_of(optimize(phase1[static_cast<std::size_t>(i)], nullptr));
  }));
  const std::vector<TrainingResult> r2 = results_of(run_jobs(st.training_models, threads, [&](int j) {
    const TrainingResult* rf = nullptr;
    for (const auto& r : r1)
      if (r.training == j && r.kind == FilterKind::kRf) rf = &r;
    return text_of(optimize({j, FilterKind::kCa}, &rf->best));
  }));
  if (mpi_rank() != 0) throw MpiWorkerFinished{};   // rank 0 tests the filters and writes the outputs
  ParallelErrors errors;
  out.training = r1;
  out.training.insert(out.training.end(), r2.begin(), r2.end());
  out.total_training_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  line.done(fmt::format("tune: training done in {:.1f} s", out.total_training_s));

  // Test (Section 3.5.2): real plant, each step input for test_span_min, shared noise.
  const plants::CstrParams real = plants::cstr_real();
  const long test_steps = std::lround(st.test_span_min * 60 / 0.1);
  const FilterKind kinds[] = {FilterKind::kEkf, FilterKind::kSvsf, FilterKind::kCa};
  for (std::size_t input_index = 0; input_index < st.test_inputs_K.size(); ++input_index) {
    const double input = st.test_inputs_K[input_index];
    const std::vector<double> u(static_cast<std::size_t>(test_steps) + 1, input);
    const int M = st.training_models, n = st.realizations;
    const int F = static_cast<int>(st.evaluate.size());
    std::vector<double> costs(static_cast<std::size_t>((3 * M + 1 + F) * n));
#pragma omp parallel for schedule(dynamic) num_threads(threads)
    for (int r = 0; r < n; ++r) errors.run([&] {
      // Realization r of this input: the same noise for every filter and parameter set.
      core::Rng rng = core::make_rng(core::mix_seed(st.test_seed, input_index), static_cast<std::uint64_t>(r));
      const plants::CstrDataset d = plants::simulate_cstr(real, u, R, rng);
      costs[static_cast<std::size_t>(3 * M * n + r)] = measurement_cost(d, true);
      for (int j = 0; j < M; ++j)
        for (int f = 0; f < 3; ++f) {
          const TrainingResult* tr = nullptr;
          for (const auto& t : out.training)
            if (t.training == j && t.kind == kinds[f]) tr = &t;
          costs[static_cast<std::size_t>((3 * j + f) * n + r)] = filter_cost(tr->best, d, nominal, R, true);
        }
      for (int e = 0; e < F; ++e)
        costs[static_cast<std::size_t>((3 * M + 1 + e) * n + r)] =
            filter_cost(st.evaluate[static_cast<std::size_t>(e)].setting, d, nominal, R, true);
    });
    errors.rethrow();
    auto stats = [&](std::size_t offset) {
      double mean = 0, var = 0;   // a realization whose filter lost definiteness makes both inf
      for (int r = 0; r < n; ++r) mean += costs[offset + static_cast<std::size_t>(r)];
      mean /= n;
      for (int r = 0; r < n; ++r) var += std::pow(costs[offset + static_cast<std::size_t>(r)] - mean, 2);
      return std::pair{mean, n > 1 ? var / (n - 1) : 0.0};
    };
    for (int j = 0; j < M; ++j)
      for (int f = 0; f < 3; ++f) {
        const auto [m, v] = stats(static_cast<std::size_t>((3 * j + f) * n));
        out.test.push_back({input, j, "", to_string(kinds[f]), m, v});
      }
    const auto [m, v] = stats(static_cast<std::size_t>(3 * M * n));
    out.test.push_back({input, -1, "", "Meas", m, v});
    for (int e = 0; e < F; ++e) {
      const auto [me, ve] = stats(static_cast<std::size_t>((3 * M + 1 + e) * n));
      const auto& fixed = st.evaluate[static_cast<std::size_t>(e)];
      out.test.push_back({input, -1, fixed.name, to_string(fixed.setting.kind), me, ve});
    }
  }
  return out;
}

bool start_reproduces_rf(double start_J, double rf_J) {
  return std::isfinite(start_J) && std::abs(start_J - rf_J) <= 1e-12 * std::abs(rf_J);
}

std::vector<std::string> study_check_failures(const nlohmann::json& rows) {
  std::vector<std::string> out;
  for (const auto& t : rows) {
    const std::string who = fmt::format("training {} {}", t["training"].get<std::string>(), t["filter"].get<std::string>());
    if (!t["J"].is_number() || !std::isfinite(t["J"].get<double>())) {
      out.push_back(who + ": no finite cost (3.96)");
      continue;
    }
    if (t["filter"] != "CA") continue;
    for (const auto& rf : rows)
      if (rf["filter"] == "RF" && rf["training"] == t["training"] &&
          !start_reproduces_rf(t["start_J"].get<double>(), rf["J"].get<double>()))
        out.push_back(fmt::format("{}: J at the start point {} differs from J_RF {}: the combined filter with "
                                  "iota_bar = 0 is not the reformulated SVSF (Theorem 5, (3.100))",
                                  who, t["start_J"].get<double>(), rf["J"].get<double>()));
  }
  return out;
}

std::string training_name(int j) {
  static const char* roman[] = {"I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X"};
  return j >= 0 && j < 10 ? std::string(roman[j]) : std::to_string(j + 1);
}

nlohmann::json study_json(const CstrStudy& s, const StudyResult& r) {
  const auto name = training_name;
  nlohmann::json training = nlohmann::json::array(), test = nlohmann::json::array();
  for (const auto& t : r.training) {
    nlohmann::json row = {{"training", name(t.training)}, {"filter", to_string(t.kind)}, {"J", t.J},
                          {"evaluations", t.evaluations}, {"seconds", t.seconds},
                          {"parameters", parameters_json(t.best)}};
    if (t.kind == FilterKind::kCa) {
      row["exceedings"] = t.exceedings;
      row["exceedings_possible"] = t.exceedings_possible;
      row["start_J"] = t.start_J;
    }
    training.push_back(row);
  }
  for (const auto& t : r.test)
    test.push_back({{"input", t.input_K},
                    {"training", t.training >= 0 ? nlohmann::json(name(t.training))
                                                 : (t.set.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.set))},
                    {"filter", t.filter}, {"c_error_mean", t.mean}, {"c_error_var", t.var}});
  nlohmann::json models = nlohmann::json::array();
  for (const auto& m : r.training_models) {
    nlohmann::json p = nlohmann::json::object();
    for (const auto& [key, member] : plants::kCstrVaried) p[key] = m.*member;
    models.push_back(p);
  }
  return {{"study", s.name},
          {"time_unit", "model in minutes; Ts = 0.1 s = 1/600 min; training 60 min = 36000 samples; test 6 min = 3600 samples"},
          {"noise", {{"sigma_CA_mol_l", s.sigma_CA}, {"sigma_T_K", s.sigma_T}}},
          {"training", training},
          {"test", test},
          {"training_models", models},
          {"total_training_s", r.total_training_s},
          {"rejected_training_draws", r.rejected_models},
          {"optimizer", "NLopt GN_ISRES"},
          {"thesis", s.thesis}};
}

}  // namespace smcv::analysis
