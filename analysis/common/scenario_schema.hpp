#pragma once
// One declaration per scenario parameter: its key, type, unit, default, rule (with its equation) and
// one-line meaning. The readers read through the declarations (the allowed keys, did-you-mean, and
// messages that name the key, the value with its unit, the rule and the equation); `smcverify schema
// KIND` writes them as a JSON Schema and as the scenario reference docs/scenarios/<kind>.md
// (schema_docs.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "analysis/common/yaml_node.hpp"

namespace smcv::analysis::schema {

enum class Type {
  kNumber,      // a finite number
  kInteger,     // an integer written as one
  kBoolean,     // true or false
  kText,        // free text
  kName,        // an identifier (names output files): 1-64 of A-Z a-z 0-9 _ - . not starting with . or -
  kChoice,      // one of `choices`
  kRange,       // [low, high], low <= high
  kNumbers,     // a list of min_items..max_items numbers
  kEither,      // one number (for both) or a list [first, second]
  kMatrix,      // a list of rows, each a list of numbers of one length
  kChoiceList,  // a list of distinct entries of `choices`
  kSection,     // a map described by `section`
  kSectionList, // a list of maps described by `section`
  kSectionOrList,   // one map for all, or a list of exactly max_items maps (one each), described by `section`
  kFree,        // any YAML (the thesis's printed values)
};

struct Limit {
  double value = 0;
  bool strict = false;
  std::string shown;   // how messages and docs write it ("2/3"); "" for the shortest round-trip digits
  std::string text() const;
};

struct Section;

struct Field {
  std::string key;
  Type type = Type::kNumber;
  std::string unit;       // SI or the file's unit ("deg/s"); "" for a pure number
  std::string meaning;    // one line
  std::string equation;   // where the rule or the quantity comes from
  bool required = true;
  std::optional<double> default_value;   // numbers, integers, booleans (1 / 0)
  std::string default_doc;               // how the docs state the default when it is not a number
  std::optional<Limit> lo, hi;           // every number of the value (integers: inclusive)
  std::vector<std::string> choices;
  std::size_t min_items = 0, max_items = 0;
  std::string items;                     // what a list's entries are ("joint 1, joint 2")
  std::vector<std::string> only_for;     // the discriminator values this field belongs to (empty: all)
  const Section* section = nullptr;
  std::string rule_doc;                  // a rule on other keys too, as the docs state it

  // Builders: declarations read as one expression each.
  Field& above(double v, std::string shown = "") { lo = Limit{v, true, std::move(shown)}; return *this; }
  Field& at_least(double v) { lo = Limit{v, false, ""}; return *this; }
  Field& below(double v) { hi = Limit{v, true, ""}; return *this; }
  Field& at_most(double v) { hi = Limit{v, false, ""}; return *this; }
  Field& optional(double v) { required = false; default_value = v; return *this; }
  Field& optional(std::string doc) { required = false; default_doc = std::move(doc); return *this; }
  Field& count(std::size_t lo_n, std::size_t hi_n) { min_items = lo_n; max_items = hi_n; return *this; }
  Field& of(std::string what) { items = std::move(what); return *this; }
  Field& when(std::vector<std::string> values) { only_for = std::move(values); return *this; }
  Field& rule(std::string text) { rule_doc = std::move(text); return *this; }

  // The rule on the numbers, as text ("> 0", "in (0, 1)", "integer in [1, 100]"); "" if none.
  std::string limits_text() const;
  // The default as the docs state it ("" for a required key).
  std::string default_text() const;
};

Field number(std::string key, std::string unit, std::string meaning, std::string equation);
Field integer(std::string key, long long lo, long long hi, std::string meaning, std::string equation);
Field boolean(std::string key, std::string meaning, std::string equation);
Field text(std::string key, std::string meaning);
Field name(std::string key, std::string meaning);
Field choice(std::string key, std::vector<std::string> choices, std::string meaning, std::string equation);
Field range(std::string key, std::string unit, std::string meaning, std::string equation);
Field numbers(std::string key, std::size_t lo_n, std::size_t hi_n, std::string unit, std::string meaning,
              std::string equation);
Field either(std::string key, std::string unit, std::string meaning, std::string equation);
Field matrix(std::string key, std::size_t max_rows, std::string meaning, std::string equation);
Field choice_list(std::string key, std::vector<std::string> choices, std::size_t lo_n, std::size_t hi_n,
                  std::string meaning, std::string equation);
Field section(std::string key, const Section& s, std::string meaning);
Field section_list(std::string key, const Section& s, std::size_t lo_n, std::size_t hi_n, std::string meaning);
Field section_or_list(std::string key, const Section& s, std::size_t n, std::string each, std::string meaning);
Field free(std::string key, std::string meaning);

struct Section {
  Section(std::string title_, std::vector<Field> fields_, std::string discriminator_ = "",
          std::vector<std::string> rules_ = {})
      : title(std::move(title_)), fields(std::move(fields_)), discriminator(std::move(discriminator_)),
        rules(std::move(rules_)) {}

  std::string title;                 // one line: what the block sets
  std::vector<Field> fields;
  std::string discriminator;         // a kChoice field whose value selects the fields `when` names
  std::vector<std::string> rules;    // rules across keys, each with its equation, as the docs state them

  const Field* find(std::string_view key) const;
  // The keys a map may hold when the discriminator (if any) has value `variant`.
  std::set<std::string> keys(const std::string& variant) const;
};

// The top level of a scenario file of `kind`: `kind:`, `format_version:`, `name:`, `description:`
// followed by `fields`.
Section top_level(const std::string& kind, std::string title, std::vector<Field> fields);

// Reads one map of a scenario file through its declaration. Construction checks the map: only keys
// the declaration allows (did-you-mean), each once, every required key present. The accessors read a
// declared key, check its type and rule, and throw core::InvalidParameter naming the key's path, the
// value with its unit, the rule and the equation. Asking for an undeclared key, or under the wrong
// type, is a programming error (std::logic_error); so is a declared key never asked for (done()).
class Reader {
 public:
  Reader(const YAML::Node& node, std::string path, const Section& s);

  bool has(std::string_view key) const;
  double number(std::string_view key) const;                     // required, or its declared default
  double number_or(std::string_view key, double fallback) const; // an optional key with a computed default
  long long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::string text(std::string_view key) const;                   // kText, kName, kChoice
  std::string text_or(std::string_view key, std::string fallback) const;
  Range range(std::string_view key) const;
  std::vector<double> numbers(std::string_view key) const;
  std::array<double, 2> pair(std::string_view key) const;          // kNumbers of exactly two
  std::array<double, 2> either(std::string_view key) const;
  std::vector<std::vector<double>> matrix(std::string_view key) const;
  std::vector<std::string> choice_list(std::string_view key) const;
  Reader child(std::string_view key) const;
  std::vector<Reader> items(std::string_view key) const;   // kSectionList; kSectionOrList: one or max_items
  bool declares(std::string_view key) const { return section_->find(key) != nullptr; }
  nlohmann::json free(std::string_view key) const;

  // Throws std::logic_error naming a key of this map (of its variant) that was given but no accessor
  // read, or that was declared but neither read nor asked for with has().
  void done() const;

  // The key's full path ("controller.mu_r").
  std::string at(std::string_view key) const;
  // A rule between keys failed: core::InvalidParameter naming the key, its value with its unit,
  // the rule and the equation (the key's declared equation when `equation` is empty).
  [[noreturn]] void fail(std::string_view key, double value, const std::string& rule,
                         const std::string& equation = "") const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  const std::string& path() const { return path_; }
  const YAML::Node& raw() const { return node_; }

 private:
  const Field& declared(std::string_view key, std::initializer_list<Type> types) const;
  void check_limits(const Field& f, const std::string& where, double v) const;
  double number_at(const YAML::Node& n, const Field& f, const std::string& where) const;

  YAML::Node node_;
  std::string path_;
  const Section* section_;
  std::string variant_;
  mutable std::set<std::string> read_, asked_;   // read through an accessor; asked for with has()
};

// The top level of the scenario file `file`: checks its kind and format version (require_kind), then
// reads it through `top` (a top_level section).
Reader open_scenario(const YAML::Node& root, const std::string& file, const std::string& kind, const Section& top);

// A number with its unit as messages print it ("0.56 deg/s"; no unit, no space).
std::string with_unit(double v, const std::string& unit);

}  // namespace smcv::analysis::schema
