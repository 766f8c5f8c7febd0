// A plant the suite has never seen (examples/gantry_crane): its relative-degree form by automatic
// differentiation against hand derivations on two outputs and a second plant (a quadrotor's altitude), the Dual type against Eigen's AutoDiffScalar,
// the supremum bracket against dense sampling (and a broken enclosure it must refuse), the study's
// checks before work, and a campaign that holds beside a variant whose claimed bound its runs exceed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "analysis/plant_study/plant_campaign.hpp"
#include "analysis/plant_study/plant_design.hpp"
#include "analysis/plant_study/plant_relay.hpp"
#include "analysis/plant_study/plant_report.hpp"
#include "analysis/plant_study/plant_study.hpp"
#include "analysis/studies/siso_csmc/reach.hpp"
#include "analysis/studies/siso_csmc/scenario.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"
#include "examples/gantry_crane/gantry_crane.hpp"
#include "tests/sample_size.hpp"

namespace {

using namespace smcv;
using numerics::Interval;
namespace fs = std::filesystem;

const std::string kScenario = std::string(SMCV_SOURCE_DIR) + "/examples/gantry_crane/crane_move.yaml";

// The crane with the load's horizontal position as output, h = p + l sin theta.
struct CraneLoad : GantryCrane {
  static std::string name() { return "gantry crane (load position)"; }
  template <class T>
  static T h(const std::array<T, kStates>& x, const std::array<T, kParameters>& q) {
    using namespace smcv::plant_math;
    return x[0] + q[2] * sin(x[2]);
  }
};

// A second plant: a quadrotor's altitude, z'' = -g - (k_d / m) w + cos(phi) cos(th) / m T, the tilt
// angles phi, th and the mass m, drag k_d uncertain parameters; output z.
struct QuadrotorAltitude {
  static constexpr int kStates = 2, kParameters = 4;
  static std::string name() { return "quadrotor altitude"; }
  static std::array<plants::Variable, kStates> states() { return {{{"z", "m", "altitude", 0, 10}, {"w", "m/s", "climb rate", -2, 2}}}; }
  static std::array<plants::Variable, kParameters> parameters() {
    return {{{"mass", "kg", "mass", 0.8, 1.2, 1}, {"kd", "kg/s", "drag", 0.05, 0.2, 0.1}, {"phi", "rad", "roll", -0.2, 0.2, 0},
             {"th", "rad", "pitch", -0.2, 0.2, 0}}};
  }
  static plants::Variable output() { return {"z", "m", "altitude"}; }
  static plants::Variable input() { return {"T", "N", "thrust", -30, 30}; }
  template <class T>
  static std::array<T, 2> f(const std::array<T, 2>& x, const std::array<T, 4>& q) {
    return {x[1], -9.81 - q[1] * x[1] / q[0]};
  }
  template <class T>
  static std::array<T, 2> g(const std::array<T, 2>&, const std::array<T, 4>& q) {
    using namespace smcv::plant_math;
    return {T(0.0), cos(q[2]) * cos(q[3]) / q[0]};
  }
  template <class T>
  static T h(const std::array<T, 2>& x, const std::array<T, 4>&) {
    return x[0];
  }
};

std::array<double, 4> draw(core::Rng& rng, const std::array<plants::Variable, 4>& vs) {
  std::array<double, 4> x;
  for (std::size_t i = 0; i < 4; ++i) x[i] = core::uniform(rng, vs[i].lo, vs[i].hi);
  return x;
}

// Hand derivation (gantry_crane.hpp): with D = M + m sin^2 th and
// a = (m sin th (g cos th + l w^2) - b v) / D the drift's p'' and th''_f = -(a cos th + g sin th) / l:
//   trolley, h = p:           L_f h = v, L_g h = 0, Psi = a, Gamma = 1 / D
//   load, h = p + l sin th:   L_f h = v + l w cos th, L_g h = 0,
//                             Psi = a + l (th''_f cos th - w^2 sin th), Gamma = 1/D - cos^2 th / D = sin^2 th / D
// Checks the input-affine plant (2.68)-(2.69), (5.28)-(5.29) and its relative-degree form (2.70)-(2.75), (5.30), (5.33).
TEST(PlantRelativeDegree, TheADFormEqualsTheHandDerivationOnTwoOutputs) {
  core::Rng rng = core::make_rng(41, 0);
  constexpr double g = GantryCrane::kGravity;
  for (int k = 0; k < 200; ++k) {
    const auto x = draw(rng, GantryCrane::states()), q = draw(rng, GantryCrane::parameters());
    const double s = std::sin(x[2]), c = std::cos(x[2]), D = q[0] + q[1] * s * s;
    const double a = (q[1] * s * (g * c + q[2] * x[3] * x[3]) - q[3] * x[1]) / D;
    const double th_f = -(a * c + g * s) / q[2];
    const auto t = plants::relative_degree_form<GantryCrane>(x, q);
    EXPECT_EQ(t.y, x[0]);
    EXPECT_NEAR(t.ydot, x[1], 1e-15);
    EXPECT_EQ(t.Lg_h, 0.0);
    EXPECT_NEAR(t.psi, a, 1e-13 * (1 + std::abs(a)));
    EXPECT_NEAR(t.gamma, 1 / D, 1e-15);
    const auto l = plants::relative_degree_form<CraneLoad>(x, q);
    EXPECT_NEAR(l.ydot, x[1] + q[2] * x[3] * c, 1e-14);
    EXPECT_NEAR(l.Lg_h, 0.0, 1e-15);
    const double psi = a + q[2] * (th_f * c - x[3] * x[3] * s);
    EXPECT_NEAR(l.psi, psi, 1e-12 * (1 + std::abs(psi)));
    EXPECT_NEAR(l.gamma, s * s / D, 1e-14);
  }
}

// The quadrotor by hand: L_f h = w, L_g h = 0, Psi = -g - k_d w / m, Gamma = cos(phi) cos(th) / m.
TEST(PlantRelativeDegree, TheADFormEqualsTheHandDerivationOnASecondPlant) {
  core::Rng rng = core::make_rng(45, 0);
  for (int k = 0; k < 200; ++k) {
    const std::array<double, 2> x{core::uniform(rng, 0, 10), core::uniform(rng, -2, 2)};
    const auto q = draw(rng, QuadrotorAltitude::parameters());
    const auto r = plants::relative_degree_form<QuadrotorAltitude>(x, q);
    EXPECT_EQ(r.ydot, x[1]);
    EXPECT_EQ(r.Lg_h, 0.0);
    EXPECT_NEAR(r.psi, -9.81 - q[1] * x[1] / q[0], 1e-14);
    EXPECT_NEAR(r.gamma, std::cos(q[2]) * std::cos(q[3]) / q[0], 1e-15);
  }
  // Its bracket: sup |Psi| = 9.81 + 0.2 x 2 / 0.8 = 10.31 at (w = 2, k_d = 0.2, m = 0.8); inf Gamma = cos(0.2)^2 / 1.2.
  const analysis::PlantModel m = analysis::plant_model<QuadrotorAltitude>();
  const analysis::PlantBracket b = analysis::plant_bracket(m, {{0, 10}, {-2, 2}}, {{0.8, 1.2}, {0.05, 0.2}, {-0.2, 0.2}, {-0.2, 0.2}}, 7);
  EXPECT_NEAR(b.psi.attained, 9.81 + 0.2 * 2 / 0.8, 1e-9);
  EXPECT_GE(b.psi.certified, 9.81 + 0.2 * 2 / 0.8);
  EXPECT_LE(b.psi.certified, (9.81 + 0.2 * 2 / 0.8) * (1 + 1e-3) + 1e-9);
  EXPECT_NEAR(-b.gamma_min.attained, std::pow(std::cos(0.2), 2) / 1.2, 1e-9);
  EXPECT_LE(-b.gamma_min.certified, std::pow(std::cos(0.2), 2) / 1.2);
  EXPECT_NEAR(b.gamma_max.attained, 1 / 0.8, 1e-9);
}

// The second formulation: Eigen's AutoDiffScalar gradient of L_f h = v + l w cos th (the load output's
// first Lie derivative, from grad h = (1, 0, l cos th, 0) and f's p' = v, th' = w), then
// Psi = grad(L_f h) . f and Gamma = grad(L_f h) . g, on double.
TEST(PlantRelativeDegree, TheDualTypeAgreesWithEigensAutoDiff) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector4d>;
  core::Rng rng = core::make_rng(42, 0);
  for (int k = 0; k < 50; ++k) {
    const auto x = draw(rng, GantryCrane::states()), q = draw(rng, GantryCrane::parameters());
    std::array<AD, 4> z;
    for (int i = 0; i < 4; ++i) z[i] = AD(x[i], 4, i);
    const AD lfh = z[1] + q[2] * cos(z[2]) * z[3];
    const auto f = GantryCrane::f(x, q), gg = GantryCrane::g(x, q);
    double psi = 0, gamma = 0;
    for (int i = 0; i < 4; ++i) psi += lfh.derivatives()(i) * f[i], gamma += lfh.derivatives()(i) * gg[i];
    const auto r = plants::relative_degree_form<CraneLoad>(x, q);
    EXPECT_NEAR(r.ydot, lfh.value(), 1e-14);
    EXPECT_NEAR(r.psi, psi, 1e-12 * (1 + std::abs(psi)));
    EXPECT_NEAR(r.gamma, gamma, 1e-14);
  }
}

// The enclosure on boxes holds the values at points inside them (Dual<Dual<Interval>>).
TEST(PlantRelativeDegree, TheIntervalFormEnclosesEveryPointOfItsBox) {
  core::Rng rng = core::make_rng(43, 0);
  const auto S = GantryCrane::states(), P = GantryCrane::parameters();
  for (int k = 0; k < 100; ++k) {
    std::array<Interval, 4> X, Q;
    std::array<std::array<double, 2>, 8> r;
    for (int i = 0; i < 8; ++i) {
      const auto& v = i < 4 ? S[i] : P[i - 4];
      const double a = core::uniform(rng, v.lo, v.hi), b = core::uniform(rng, v.lo, v.hi);
      r[i] = {std::min(a, b), std::max(a, b)};
      (i < 4 ? X[i] : Q[i - 4]) = Interval(r[i][0], r[i][1]);
    }
    const auto e = plants::relative_degree_form<CraneLoad>(X, Q);
    for (int j = 0; j < 20; ++j) {
      std::array<double, 4> x, q;
      for (int i = 0; i < 8; ++i) (i < 4 ? x[i] : q[i - 4]) = core::uniform(rng, r[i][0], r[i][1]);
      const auto v = plants::relative_degree_form<CraneLoad>(x, q);
      EXPECT_TRUE(boost::numeric::in(v.psi, e.psi)) << v.psi;
      EXPECT_TRUE(boost::numeric::in(v.gamma, e.gamma)) << v.gamma;
      EXPECT_TRUE(boost::numeric::in(v.ydot, e.ydot)) << v.ydot;
    }
  }
}

// f(x) = sin(3 x0) + x0^2 x1 on [-2, 2] x [0.5, 1]: its maximum 4.279... at x0 = -2... is found by
// dense sampling below; the bracket's certified end lies above every sample, its attained end is a
// value f takes, and both are within the gap of the dense maximum. A broken enclosure (the centre's
// value as a point) lies below values it should hold: the bracket refuses it.
TEST(SupremumBracket, CertifiedAboveEverySampleAttainedIsTaken) {
  proofs_check::BoxFunction f;
  f.at = [](const std::vector<double>& z) { return std::sin(3 * z[0]) + z[0] * z[0] * z[1]; };
  f.over = [](const std::vector<Interval>& z) { return numerics::sin(Interval(3.0) * z[0]) + numerics::square(z[0]) * z[1]; };
  const proofs_check::Box box{{-2, 0.5}, {2, 1}};
  const auto b = proofs_check::supremum_bracket(f, box);
  double dense = -1e300;
  for (int i = 0; i <= 2000; ++i)
    for (int j = 0; j <= 20; ++j) dense = std::max(dense, f.at({-2 + 4.0 * i / 2000, 0.5 + 0.5 * j / 20}));
  EXPECT_GE(b.certified, dense);
  EXPECT_DOUBLE_EQ(b.attained, f.at(b.argmax));
  EXPECT_LE(b.attained, dense + 1e-9);
  EXPECT_TRUE(b.converged);
  EXPECT_LE(b.certified - dense, 1e-3 * dense + 1e-9);
  proofs_check::BoxFunction broken = f;
  broken.over = [&f](const std::vector<Interval>& z) {
    return Interval(f.at({boost::numeric::median(z[0]), boost::numeric::median(z[1])}));
  };
  EXPECT_THROW(proofs_check::supremum_bracket(broken, box), std::logic_error);
}

analysis::Study crane_study() { return analysis::plant_study<GantryCrane>("gantry_crane", "the crane example"); }

// The crane's bracket: the certified ends above 4000 seeded samples of the boxes, the attained ends
// values the plant takes; L_g h certified zero.
TEST(PlantStudy, TheCranesBracketIsAboveEverySampleAndAttained) {
  const analysis::PlantModel m = analysis::plant_model<GantryCrane>();
  const auto st = crane_study();
  const analysis::PlantScenario s = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), kScenario);
  const auto& k = s.bracket;
  EXPECT_EQ(k.lg_h.certified, 0.0);
  core::Rng rng = core::make_rng(44, 0);
  double psi = 0, gmin = 1e300, gmax = 0;
  for (int i = 0; i < 4000; ++i) {
    std::vector<double> z;
    for (const auto& v : m.states) z.push_back(core::uniform(rng, v.lo, v.hi));
    for (const auto& r : s.parameter_box) z.push_back(core::uniform(rng, r[0], r[1]));
    const auto f = m.form(z.data(), z.data() + 4);
    psi = std::max(psi, std::abs(f.psi)), gmin = std::min(gmin, f.gamma), gmax = std::max(gmax, f.gamma);
  }
  EXPECT_GE(k.psi.certified, psi);
  EXPECT_GE(k.gamma_max.certified, gmax);
  EXPECT_LE(-k.gamma_min.certified, gmin);
  EXPECT_DOUBLE_EQ(k.psi.attained, std::abs(m.form(k.psi.argmax.data(), k.psi.argmax.data() + 4).psi));
  EXPECT_GE(k.psi.attained, psi * (1 - 1e-9));   // the local search reaches at least the samples' best
  // Gamma = 1 / (M + m sin^2 th) by hand: max 1 / M_lo, min 1 / (M_hi + m_hi sin^2 0.35).
  EXPECT_NEAR(k.gamma_max.certified, 1 / 9.0, 1e-12);
  EXPECT_NEAR(-k.gamma_min.certified, 1 / (11 + 4 * std::pow(std::sin(0.35), 2)), 1e-12);
}

// The load's output has Gamma = sin^2 th / D, zero at th = 0: not relative degree two on the box.
TEST(PlantStudy, AnOutputWhoseGammaVanishesIsRefusedNamingGamma) {
  const auto st = analysis::plant_study<CraneLoad>("gantry_crane", "the crane, load output");
  try {
    st.validate(kScenario, analysis::kDefaultMaxSteps);
    FAIL() << "accepted";
  } catch (const core::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("Gamma = L_g L_f h is not certified positive"), std::string::npos) << e.what();
  }
}

// The shipped scenario's campaign holds every claim; the variant whose controller enforces a bound
// 1.3 times the claimed one exceeds the claimed constraint (5.31)-(5.32) in its runs.
TEST(PlantStudy, TheCampaignHoldsAndAWidenedBoundIsCaught) {
  const analysis::PlantModel m = analysis::plant_model<GantryCrane>();
  const auto st = crane_study();
  const analysis::PlantScenario s = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), kScenario);
  const analysis::SisoChecks c = analysis::checked_siso(s.loop, false);
  analysis::CampaignOptions o;
  o.runs = 16, o.threads = 2, o.seed = s.loop.seed, o.progress = false;
  const auto summary = analysis::run_plant_campaign(m, s, s, c, o);
  std::printf("crane campaign seed %llu\n", static_cast<unsigned long long>(o.seed));
  EXPECT_EQ(summary["passed"], true);
  EXPECT_EQ(summary["runs_passed"], 16);
  EXPECT_EQ(summary["claims_not_checked"], 0);
  const auto wide = analysis::run_plant_campaign(m, s, analysis::widened_bound(s, analysis::kPlantWidenedBound), c, o);
  EXPECT_EQ(wide["passed"], false);
  EXPECT_GT(wide["bound_violations"].get<int>(), 0);
}

// Bad input names the key: a start outside the operating box, a parameter outside the plant's box.
TEST(PlantStudy, ABoxOutsideThePlantsIsRefusedNamingTheKey) {
  const auto st = crane_study();
  const fs::path dir = fs::path(::testing::TempDir()) / "smcv_plant_study";
  fs::create_directories(dir);
  std::ifstream in(kScenario);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::pair<std::string, std::string> cases[] = {
      {"theta: [-0.02, 0.02]", "theta: [-0.02, 0.5]"},
      {"campaign: {seed: 3}", "campaign: {seed: 3}\nparameters: {m: [0.5, 9]}"}};
  const char* keys[] = {"initial.theta", "parameters.m"};
  for (int i = 0; i < 2; ++i) {
    std::string bad = text;
    const auto at = bad.find(cases[i].first);
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, cases[i].first.size(), cases[i].second);
    const fs::path p = dir / "bad.yaml";
    std::ofstream(p) << bad;
    try {
      st.validate(p.string(), analysis::kDefaultMaxSteps);
      ADD_FAILURE() << keys[i] << " accepted";
    } catch (const core::InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find(keys[i]), std::string::npos) << e.what();
    }
  }
}

}  // namespace

namespace {

const std::string kRelay = std::string(SMCV_SOURCE_DIR) + "/examples/gantry_crane/crane_relay.yaml";

// The relay's uncertainty bounds by hand: Gamma / Gamma~ = (M~ + m~ s^2) / (M + m s^2), s = sin theta, is
// largest at M = 9, m = 0.5, s^2 = sin^2 0.35 (the box's corner): D = (10 + 2 s^2) / (9 + 0.5 s^2) - 1.
// The certified end lies above it and within 3 % (the interval enclosure of a quotient of sums).
// Checks the relay on a plant's sliding variable (2.77)-(2.78) and the sliding band kept after reaching (2.80).
TEST(PlantRelay, TheUncertaintyBoundsMatchTheHandValueAndTheCampaignHolds) {
  const analysis::PlantModel m = analysis::plant_model<GantryCrane>();
  const auto st = crane_study();
  const analysis::PlantScenario s = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), kRelay);
  ASSERT_TRUE(s.relay);
  const analysis::RelayDesign d = analysis::relay_design(m, s);
  const double s2 = std::pow(std::sin(0.35), 2), hand = (10 + 2 * s2) / (9 + 0.5 * s2) - 1;
  EXPECT_NEAR(d.D.attained, hand, 1e-9);
  EXPECT_GE(d.D.certified, hand);
  EXPECT_LE(d.D.certified, 1.03 * hand);
  // (2.96)-(2.97) with m = 1: k = (a_M + D V + mu / sqrt2) / (1 - D), S = a_M + D V + (1 + D) k.
  const double k = (d.a_M.certified + d.D.certified * d.V.certified + d.mu / std::sqrt(2.0)) / (1 - d.D.certified);
  EXPECT_NEAR(d.k_M, k, 1e-12 * k);
  EXPECT_NEAR(d.band, 2 * s.loop.dt * (d.a_M.certified + d.D.certified * d.V.certified + (1 + d.D.certified) * k), 1e-15);
  analysis::CampaignOptions o;
  o.runs = 16, o.threads = 2, o.seed = s.loop.seed, o.progress = false;
  std::printf("relay campaign seed %llu\n", static_cast<unsigned long long>(o.seed));
  const auto held = analysis::run_plant_campaign(s, s.loop.name, [&](const analysis::PlantSetup& x) {
    return analysis::simulate_relay(m, s, d, d, x);
  }, "", o);
  EXPECT_EQ(held["passed"], true);
  EXPECT_EQ(held["claims_not_checked"], 0);
  // The gain designed for 5 % of the uncertainty and rate: the claimed reaching time (2.84) is exceeded.
  const analysis::RelayDesign weak = analysis::weakened_relay(d, analysis::kRelayWeakening);
  const auto caught = analysis::run_plant_campaign(s, "weak", [&](const analysis::PlantSetup& x) {
    return analysis::simulate_relay(m, s, weak, d, x);
  }, "", o);
  EXPECT_EQ(caught["passed"], false);
  EXPECT_GT(caught["bound_violations"].get<int>(), 0);
}

// Giving both laws, or neither, is refused naming the rule.
TEST(PlantRelay, AScenarioGivesOneLaw) {
  const auto st = crane_study();
  std::ifstream in(kRelay);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path p = fs::path(::testing::TempDir()) / "smcv_relay_both.yaml";
  std::ofstream(p) << text << "constraints: {a_c: 0.2, b_c: 0.15, c_c: 0.4}\n";
  try {
    st.validate(p.string(), analysis::kDefaultMaxSteps);
    FAIL() << "accepted";
  } catch (const core::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("give either controller and constraints"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// The crane with a 10 N actuator: every candidate's runs ask for more, so no design may be confirmed.
struct WeakCrane : GantryCrane {
  static plants::Variable input() { return {"F", "N", "force on the trolley", -10.0, 10.0}; }
};

// design: the best candidate's certified tf is below the scenario's, the scenario it writes reads back
// to the same certified tf, and its confirming campaign passed; with a 10 N actuator every candidate's
// runs fail their input-limit assumption and none is returned.
TEST(PlantDesign, FindsASmallerCertifiedTfThatItsCampaignConfirmsAndRefusesAnOverLimitDesign) {
  const analysis::PlantModel m = analysis::plant_model<GantryCrane>();
  const auto st = crane_study();
  const analysis::PlantScenario s = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), kScenario);
  analysis::DesignOptions o;
  o.budget = 80, o.seed = 3, o.confirm_runs = 8;
  std::printf("design seed %llu\n", o.seed);
  const analysis::DesignResult r = analysis::design_plant(m, s, o);
  ASSERT_TRUE(r.search.found);
  EXPECT_LT(r.best.objective, r.start.objective);
  EXPECT_EQ(r.search.confirmation["passed"], true);
  const fs::path out = fs::path(::testing::TempDir()) / "smcv_designed.yaml";
  std::ofstream(out) << analysis::scenario_with(kScenario, {r.best.params});
  const analysis::PlantScenario back = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), out.string());
  EXPECT_EQ(analysis::siso_checks(back.loop).bounds.tf.hi, r.best.objective);

  const analysis::PlantModel weak = analysis::plant_model<WeakCrane>();
  const auto weak_study = analysis::plant_study<WeakCrane>("gantry_crane", "the crane, a 10 N actuator");
  const analysis::PlantScenario ws = analysis::load_plant_scenario(weak, "gantry_crane", weak_study.schema(), kScenario);
  o.budget = 24;
  const analysis::DesignResult w = analysis::design_plant(weak, ws, o);
  EXPECT_FALSE(w.search.found);
  EXPECT_FALSE(w.search.rejected.empty());
}


// reach on the crane, its start box narrowed to |p| <= 5 mm and 600 steps (the trolley's acceleration
// to l = c_c): the pavings contain the (er, y') of 16 seeded runs of the plant itself (RK4 with the
// input held, every state variable moving) at every step they are taken, and the constraint is proved.
// Broken: the pavings of an enclosure built for Psi = 0 and Gamma = its lower end (the plant's bracket
// dropped) miss the runs.
TEST(PlantReach, ThePavingsContainThePlantsRunsAndProveTheConstraint) {
  const analysis::PlantModel m = analysis::plant_model<GantryCrane>();
  const auto st = crane_study();
  analysis::PlantScenario s = analysis::load_plant_scenario(m, "gantry_crane", st.schema(), kScenario);
  s.start[0] = {-0.005, 0.005};
  s.loop.initial = analysis::initial_enclosure(m, s.w, s.start, s.parameter_box);
  constexpr long long kSteps = 600;
  const analysis::SisoChecks c = analysis::siso_checks(s.loop);
  auto pavings_of = [&](const analysis::SisoScenario& l, analysis::ReachResult& r) {
    std::map<long long, analysis::Paving> out;
    r = analysis::reach(l, c.constraint, {kSteps, 2, false, [&](long long k, const analysis::Paving& p) { out[k] = p; }});
    return out;
  };
  analysis::PlantScenario runs = s;   // the runs over the reach's horizon only
  runs.loop.steps = kSteps;
  auto outside = [&](const std::map<long long, analysis::Paving>& pavings, int& checked) {
    int n = 0;
    for (int i = 0; i < smcv_test::sample(16); ++i) {
      analysis::PlantTrace t;
      analysis::simulate_plant(m, runs, c, analysis::draw_plant_run(runs, s.loop.seed, i), &t);
      for (const auto& [k, p] : pavings) {
        ++checked;
        n += !p.contains(s.w - t.y[static_cast<std::size_t>(k)], t.ydot[static_cast<std::size_t>(k)]);
      }
    }
    return n;
  };
  analysis::ReachResult r;
  const auto pavings = pavings_of(s.loop, r);
  std::printf("reach: %lld of %lld steps proved, at most %lld boxes, margin >= %.4g (tolerance %.3g), %.3g s\n", r.steps_proved, kSteps,
              r.boxes, r.lower_bound_margin, r.tolerance, r.seconds);
  EXPECT_TRUE(r.proved);
  ASSERT_GT(pavings.size(), 50u);
  int checked = 0;
  EXPECT_EQ(outside(pavings, checked), 0) << "of " << checked;

  analysis::SisoScenario dropped = s.loop;
  dropped.plant = {0.0, s.loop.plant.Gamma_m, s.loop.plant.Gamma_m};
  analysis::ReachResult rd;
  int checked_dropped = 0;
  const int missed = outside(pavings_of(dropped, rd), checked_dropped);
  std::printf("the bracket dropped (Psi = 0, Gamma = %.6g): %d of %d run states outside its pavings\n", s.loop.plant.Gamma_m, missed,
              checked_dropped);
  if constexpr (smcv_test::kWholeSample) {
    EXPECT_GT(missed, 0);
  }
}

}  // namespace
