// A plant written in the scenario file (`kind: plant`): the expression evaluator against muParser on
// double, its parse and domain errors with their columns, the reader's messages, and the crane written
// as expressions against the same crane written in C++ on 256 seeded runs.
#include <gtest/gtest.h>

#include <muParser.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/plant_study/plant_campaign.hpp"
#include "analysis/plant_study/plant_study.hpp"
#include "analysis/studies/plant/scenario.hpp"
#include "core/errors.hpp"
#include "core/random.hpp"
#include "examples/gantry_crane/gantry_crane.hpp"
#include "plants/expression.hpp"

namespace {

using namespace smcv;
namespace fs = std::filesystem;

const std::string kFile = std::string(SMCV_SOURCE_DIR) + "/scenarios/plant_crane.yaml";
const std::string kCpp = std::string(SMCV_SOURCE_DIR) + "/examples/gantry_crane/crane_move.yaml";

// A random expression over x, y, z of the grammar both parsers read (no log: muParser's log is log10).
std::string random_expression(core::Rng& rng, int depth) {
  const double r = core::uniform(rng, 0, 1);
  if (depth == 0 || r < 0.2) {
    const double c = core::uniform(rng, 0, 1);
    if (c < 0.25) return fmt::format("{:.3f}", core::uniform(rng, 0.1, 5));
    return c < 0.5 ? "x" : c < 0.75 ? "y" : "z";
  }
  const std::string a = random_expression(rng, depth - 1), b = random_expression(rng, depth - 1);
  const int op = static_cast<int>(core::uniform(rng, 0, 9));
  switch (op) {
    case 0: return "(" + a + " + " + b + ")";
    case 1: return "(" + a + " - " + b + ")";
    case 2: return "(" + a + " * " + b + ")";
    case 3: return "(" + a + " / (2.5 + sin(" + b + ")))";
    case 4: return "(" + a + ")^" + std::to_string(static_cast<int>(core::uniform(rng, 0, 4)));
    case 5: return "sin(" + a + ")";
    case 6: return "cos(" + a + ")";
    case 7: return "exp(cos(" + a + "))";
    default: return "sqrt(1.5 + cos(" + a + "))";
  }
}

TEST(Expression, AgreesWithMuParserOnDouble) {
  core::Rng rng = core::make_rng(51, 0);
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const std::string text = random_expression(rng, 5);
    const plants::Expression e(text, {"x", "y", "z"});
    double v[3];
    mu::Parser mp;
    mp.DefineVar("x", &v[0]), mp.DefineVar("y", &v[1]), mp.DefineVar("z", &v[2]);
    mp.SetExpr(text);
    for (int j = 0; j < 5; ++j) {
      for (double& vi : v) vi = core::uniform(rng, -2, 2);
      const double ours = e.eval<double>(std::vector<double>(v, v + 3)), theirs = mp.Eval();
      if (!std::isfinite(theirs)) continue;
      EXPECT_NEAR(ours, theirs, 1e-12 * (1 + std::abs(theirs))) << text;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1400);
}

// A broken evaluator (a - b read as b - a) differs from muParser: the comparison above can fail.
TEST(Expression, TheComparisonCatchesASwappedSubtraction) {
  const plants::Expression e("x - 2*y", {"x", "y"});
  const plants::Expression swapped("2*y - x", {"x", "y"});
  double v[2] = {0.3, 1.1};
  mu::Parser mp;
  mp.DefineVar("x", &v[0]), mp.DefineVar("y", &v[1]);
  mp.SetExpr("x - 2*y");
  EXPECT_DOUBLE_EQ(e.eval<double>(std::vector<double>(v, v + 2)), mp.Eval());
  EXPECT_GT(std::abs(swapped.eval<double>(std::vector<double>(v, v + 2)) - mp.Eval()), 1.0);
}

void expect_error(const std::string& text, std::size_t column, const std::string& part) {
  try {
    plants::Expression e(text, {"theta", "v"});
    ADD_FAILURE() << text << " parsed";
  } catch (const plants::ExpressionError& err) {
    EXPECT_EQ(err.column, column) << text << ": " << err.what();
    EXPECT_NE(std::string(err.what()).find(part), std::string::npos) << err.what();
  }
}

TEST(Expression, ParseErrorsNameTheColumn) {
  expect_error("2*sin(thta)", 7, "unknown symbol 'thta'");
  expect_error("v +", 4, "an operand is missing");
  expect_error("v^0.5", 3, "an exponent must be an integer literal");
  expect_error("(v + 1", 7, "')' expected");
  expect_error("v $ 2", 3, "unexpected '$'");
  expect_error("sin v", 5, "'(' expected");
  expect_error(std::string(200, '(') + "v" + std::string(200, ')'), 101, "nested deeper than 100");
}

TEST(Expression, DomainErrorsNameTheColumnAndTheRange) {
  using numerics::Interval;
  const std::vector<Interval> box{Interval(-0.35, 0.35), Interval(-1, 1)};
  auto domain_error = [&](const std::string& text) -> std::string {
    try {
      plants::Expression(text, {"theta", "v"}).check_domain<Interval>(box);
    } catch (const plants::ExpressionError& e) {
      return fmt::format("{} {}", e.column, e.what());
    }
    return "";
  };
  EXPECT_EQ(domain_error("1/(2 + v)"), "");
  EXPECT_NE(domain_error("1/(0.5 + v)").find("2 a division by a value that can be zero at column 2"), std::string::npos);
  EXPECT_NE(domain_error("sqrt(v)").find("sqrt of a value that can be <= 0"), std::string::npos);
  EXPECT_NE(domain_error("v + log(cos(theta) - 0.95)").find("5 log of a value that can be <= 0"), std::string::npos);
}

fs::path mutated(const std::string& from, const std::string& to) {
  std::ifstream in(kFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path p = fs::path(::testing::TempDir()) / "smcv_plant_file.yaml";
  std::ofstream(p) << text;
  return p;
}

std::string load_error(const fs::path& p) {
  try {
    analysis::load_plant_file(p.string());
  } catch (const core::InvalidParameter& e) {
    return e.what();
  }
  return "";
}

TEST(PlantFile, BadPlantsAreRefusedNamingKeyExpressionAndColumn) {
  EXPECT_NE(load_error(mutated("g: \"1/(M + m*sin(theta)^2)\"", "g: \"1/(M + m*sin(thta)^2)\""))
                .find("plant.states[1].g = '1/(M + m*sin(thta)^2)': unknown symbol 'thta'"), std::string::npos);
  EXPECT_NE(load_error(mutated("g: \"1/(M + m*sin(theta)^2)\"", "g: \"1/(M + m*sin(thta)^2)\"")).find("did you mean `theta`?"),
            std::string::npos);
  EXPECT_NE(load_error(mutated("g: \"1/(M + m*sin(theta)^2)\"", "g: \"1/(M - 40*m*sin(theta)^2)\""))
                .find("a division by a value that can be zero at column 2"), std::string::npos);
  EXPECT_NE(load_error(mutated("{name: b,", "{name: v,")).find("'v': names another state or parameter"), std::string::npos);
  EXPECT_NE(load_error(mutated("start: [-0.02, 0.02]", "start: [-0.02, 0.5]")).find("must lie within"), std::string::npos);
  EXPECT_NE(load_error(mutated("h: \"p\"", "h: \"p + l*sin(theta)\"")).find("Gamma = L_g L_f h is not certified positive"),
            std::string::npos);
  std::string many = "v";
  for (int i = 0; i < 1100; ++i) many += "+v";   // 2201 terms in one expression
  EXPECT_NE(load_error(mutated("f: \"v\", g: \"0\"}", "f: \"" + many + "\", g: \"0\"}")).find(" terms, at most 2000"),
            std::string::npos);
  EXPECT_EQ(load_error(fs::path(kFile)), "");
}

// The crane of the scenario file and the crane of examples/gantry_crane (C++), the same scenario
// otherwise: the same brackets and, run by run over 256 seeded runs, the same verdicts and margins to
// rounding (1e-9 of the bound: the two evaluate the same formulas in a different order).
TEST(PlantFile, TheExpressionCraneEqualsTheCppCraneOn256Runs) {
  const analysis::LoadedPlant file = analysis::load_plant_file(kFile);
  const auto st = analysis::plant_study<GantryCrane>("gantry_crane", "the crane example");
  const analysis::PlantModel cpp_model = analysis::plant_model<GantryCrane>();
  const analysis::PlantScenario cpp = analysis::load_plant_scenario(cpp_model, "gantry_crane", st.schema(), kCpp);
  EXPECT_NEAR(file.scenario.bracket.psi.certified, cpp.bracket.psi.certified, 1e-9);
  EXPECT_NEAR(file.scenario.bracket.gamma_min.certified, cpp.bracket.gamma_min.certified, 1e-12);
  const analysis::SisoChecks c = analysis::checked_siso(cpp.loop, false);
  analysis::CampaignOptions o;
  o.runs = 256, o.threads = 2, o.seed = 11, o.progress = false;
  std::printf("campaign seed %llu\n", static_cast<unsigned long long>(o.seed));
  const auto a = analysis::run_plant_campaign(*file.model, file.scenario, file.scenario, c, o);
  const auto b = analysis::run_plant_campaign(cpp_model, cpp, cpp, c, o);
  EXPECT_EQ(a["runs_passed"], 256);
  ASSERT_EQ(a["claims"].size(), b["claims"].size());
  for (std::size_t i = 0; i < a["claims"].size(); ++i) {
    const auto& x = a["claims"][i];
    const auto& y = b["claims"][i];
    EXPECT_EQ(x["outcome"], y["outcome"]);
    EXPECT_EQ(x["worst_run"], y["worst_run"]) << x.dump();
    EXPECT_NEAR(x["worst_margin"].get<double>(), y["worst_margin"].get<double>(), 1e-9) << x.dump();
  }
}

}  // namespace
