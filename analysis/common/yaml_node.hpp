#pragma once
// Loading YAML scenario files under limits (size, tabs, aliases), scalar text checked as UTF-8, the
// did-you-mean of an unknown key; the typed reading through declarations is scenario_schema.hpp.
#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"

namespace smcv::analysis {

using Range = std::array<double, 2>;

// Largest accepted seed (2^53: every seed is also exact as a JSON number) and evaluation budget.
inline constexpr long long kMaxSeed = 9007199254740992LL;
inline constexpr long long kMaxBudget = 10000000;

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
bool valid_utf8(const std::string& text);

// A scalar node's text; throws naming `path` when the node is a map, a list or null, or its text is not
// UTF-8 (an escape such as "\xFF" decodes to a byte no JSON output could carry).
inline std::string scalar_text(const YAML::Node& n, const std::string& path, const char* what = "a text") {
  if (!n.IsScalar()) throw core::InvalidParameter(fmt::format("{}: must be {} (a scalar)", path, what));
  if (!valid_utf8(n.Scalar())) throw core::InvalidParameter(fmt::format("{}: must be UTF-8 text", path));
  return n.Scalar();
}

// The allowed key closest to a typo (edit distance at most 2, or a third of its length), else "".
std::string nearest_key(const std::string& key, const std::set<std::string>& allowed);

// Limits of a scenario file, so that a hostile file cannot exhaust memory or stack: its size, and
// the nodes a free-form block (`thesis:`) may expand to (aliases can make a small file a huge tree).
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;
inline constexpr std::size_t kMaxFreeFormNodes = 100000;
inline constexpr int kMaxFreeFormDepth = 32;

// The file's YAML; a parse error, an unreadable file, a directory or an oversized file names the file.
YAML::Node load_yaml_file(const std::string& path);

inline void require_positive(const std::string& field, double v, const char* eq) {
  if (!(v > 0)) throw core::InvalidParameter(field, v, "must be > 0", eq);
}

// A YAML subtree as JSON (the free-form `thesis:` blocks), at most kMaxFreeFormNodes nodes and
// kMaxFreeFormDepth levels deep.
nlohmann::json yaml_to_json(const YAML::Node& n, const std::string& path);

}  // namespace smcv::analysis
