// The scenario declarations (analysis/common/scenario_schema.hpp): the reader takes only declared
// keys and names key, value with its unit, rule and equation; a declared key no reader asks for, or a
// key read without a declaration, is caught; and the checked-in scenario reference pages are what the
// declarations generate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "analysis/common/schema_docs.hpp"
#include "analysis/common/scenario_schema.hpp"
#include "analysis/studies/registry.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;
using namespace smcv;
using namespace smcv::analysis::schema;

namespace {

const Section& gains() {
  static const Section s{"test gains", {
      number("k", "1/s", "a reaching rate", "(5.44)").above(0),
      number("width", "m", "a layer", "(5.56)").at_least(0).optional(0.5),
      integer("n", 1, 10, "a count", "(4.29)").optional(3),
      choice("law", {"euler", "rk4"}, "an integrator", "loop").optional("euler")}};
  return s;
}

const Section& variants() {
  static const Section s{"test variants", {
      choice("type", {"A", "B"}, "the kind", "test"),
      number("a", "", "only for A", "(1)").when({"A"}),
      number("b", "", "only for B", "(2)").when({"B"})}, "type", {}};
  return s;
}

std::string error_of(const std::string& yaml, const Section& s) {
  try {
    const Reader r(YAML::Load(yaml), "gains", s);
    for (const auto& f : s.fields)
      if (r.declares(f.key) && r.has(f.key) && f.type == Type::kNumber) r.number(f.key);
    return "";
  } catch (const core::InvalidParameter& e) {
    return e.what();
  }
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST(ScenarioSchema, AcceptsDeclaredKeysAndAppliesDefaults) {
  const Reader r(YAML::Load("{k: 2}"), "gains", gains());
  EXPECT_EQ(r.number("k"), 2);
  EXPECT_EQ(r.number("width"), 0.5);
  EXPECT_EQ(r.integer("n"), 3);
  EXPECT_EQ(r.text("law"), "euler");
  EXPECT_NO_THROW(r.done());
}

TEST(ScenarioSchema, MessagesNameKeyValueUnitRuleAndEquation) {
  EXPECT_EQ(error_of("{k: -1}", gains()), "gains.k = -1 1/s: must be > 0 1/s (5.44); a reaching rate");
  EXPECT_EQ(error_of("{k: 1, width: -0.25}", gains()), "gains.width = -0.25 m: must be >= 0 m (5.56); a layer");
  EXPECT_NE(error_of("{k: 1, widht: 1}", gains()).find("gains.widht: unknown key, did you mean `width`?"), std::string::npos);
  EXPECT_NE(error_of("{k: 1, k: 2}", gains()).find("duplicate"), std::string::npos);
  EXPECT_NE(error_of("{width: 1}", gains()).find("gains.k: missing key (a reaching rate)"), std::string::npos);
  EXPECT_NE(error_of("{k: fast}", gains()).find("gains.k: 'fast' is not a number (a reaching rate, in 1/s)"), std::string::npos);
  try {
    Reader(YAML::Load("{k: 1, n: 11}"), "gains", gains()).integer("n");
    ADD_FAILURE() << "n = 11 accepted";
  } catch (const core::InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "gains.n = 11: must be an integer in [1, 10] (4.29); a count");
  }
  try {
    Reader(YAML::Load("{k: 1, law: rk5}"), "gains", gains()).text("law");
    ADD_FAILURE() << "law = rk5 accepted";
  } catch (const core::InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "gains.law: 'rk5' must be euler or rk4 (an integrator) (loop)");
  }
}

TEST(ScenarioSchema, TheDiscriminatorSelectsTheKeys) {
  EXPECT_EQ(error_of("{type: A, a: 1}", variants()), "");
  EXPECT_NE(error_of("{type: A, b: 1}", variants()).find("gains.b: unknown key for type A"), std::string::npos);
  EXPECT_NE(error_of("{type: B}", variants()).find("gains.b: missing key"), std::string::npos);
  EXPECT_NE(error_of("{a: 1}", variants()).find("gains.type: missing key (one of A, B)"), std::string::npos);
}

// Broken readers: a declared key never read, an undeclared key read, a declared key read as another type.
TEST(ScenarioSchema, AReaderOutOfStepWithItsDeclarationsIsAProgrammingError) {
  const Reader r(YAML::Load("{k: 2}"), "gains", gains());
  r.number("k");
  EXPECT_THROW(r.done(), std::logic_error);   // width, n and law were never asked for
  // A reader that asks whether an optional key is there and then does not read it.
  const Reader given(YAML::Load("{k: 2, width: 1}"), "gains", gains());
  given.number("k");
  given.integer("n");
  given.text("law");
  EXPECT_TRUE(given.has("width"));
  EXPECT_THROW(given.done(), std::logic_error);
  EXPECT_THROW(r.number("kk"), std::logic_error);
  EXPECT_THROW(r.integer("k"), std::logic_error);
}

// Every declared key of every study: a meaning, and no key twice in one map.
TEST(ScenarioSchema, EveryDeclarationHasAMeaningAndUniqueKeys) {
  std::function<void(const Section&, const std::string&)> walk = [&](const Section& s, const std::string& path) {
    std::set<std::string> keys;
    for (const auto& f : s.fields) {
      EXPECT_FALSE(f.meaning.empty()) << path << f.key;
      EXPECT_TRUE(keys.insert(f.key).second) << path << f.key << " declared twice";
      if (f.section) walk(*f.section, path + f.key + ".");
    }
  };
  for (const auto& st : analysis::builtin_registry().all()) {
    ASSERT_TRUE(st.schema) << st.kind;
    walk(st.schema(), st.kind + ": ");
  }
}

// The scenario reference is generated: `make scenario-docs` rewrites docs/scenarios/ from the declarations.
TEST(ScenarioSchema, TheCheckedInReferencePagesAreWhatTheDeclarationsGenerate) {
  for (const auto& st : analysis::builtin_registry().all()) {
    const fs::path page = fs::path(SMCV_SOURCE_DIR) / "docs/scenarios" / (st.kind + ".md");
    ASSERT_TRUE(fs::exists(page)) << page << " missing: run make scenario-docs";
    EXPECT_EQ(read(page), markdown(st.schema(), st.kind, st.title, st.builtin_scenarios))
        << page << " differs from the declarations: run make scenario-docs";
  }
}
