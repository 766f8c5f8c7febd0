#pragma once
// Strict reading of YAML scenario files: every map lists its allowed keys (each at most once), every
// value is typed and finite, integers are integral and inside their range, every error names the
// key's path (core::InvalidParameter, exit 2).
#include <array>
#include <charconv>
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

// Walks one YAML map, checks its keys against an allowed list, and reads typed values by path.
class Node {
 public:
  Node(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  void allow(const std::set<std::string>& keys) const {
    if (!node_.IsMap()) throw core::InvalidParameter(fmt::format("{}: must be a map", path_.empty() ? "file" : path_));
    std::set<std::string> seen;
    for (const auto& kv : node_) {
      const auto key = scalar_text(kv.first, prefix() + "<key>", "a key");
      if (!keys.count(key)) {
        const std::string near = nearest_key(key, keys);
        throw core::InvalidParameter(fmt::format("{}{}: unknown key{} (allowed: {})", prefix(), key,
                                                 near.empty() ? "" : fmt::format(", did you mean `{}`?", near),
                                                 fmt::join(keys, ", ")));
      }
      if (!seen.insert(key).second)
        throw core::InvalidParameter(fmt::format("{}{}: duplicate key (each key at most once)", prefix(), key));
    }
  }
  bool has(const std::string& key) const { return node_.IsMap() && static_cast<bool>(node_[key]); }
  Node child(const std::string& key) const {
    if (!has(key)) throw core::InvalidParameter(fmt::format("{}{}: missing key", prefix(), key));
    return {node_[key], prefix() + key};
  }
  double number(const std::string& key) const {
    const Node c = child(key);
    const std::string text = scalar_text(c.node_, c.path_, "a number");
    double v = 0;
    try {
      v = c.node_.as<double>();
    } catch (const YAML::Exception&) {
      throw core::InvalidParameter(fmt::format("{}: '{}' is not a number", c.path_, text));
    }
    core::require_finite(c.path_, v, "scenario format");
    return v;
  }
  double number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  // An integer in [lo, hi], written as one (no fraction, no exponent).
  long long integer(const std::string& key, long long lo, long long hi, const char* eq = "scenario format") const {
    const Node c = child(key);
    const std::string text = scalar_text(c.node_, c.path_, "an integer");
    long long v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && ptr == end && (v < lo || v > hi)))
      throw core::InvalidParameter(fmt::format("{} = {}: must be an integer in [{}, {}], {}", c.path_, text, lo, hi, eq));
    if (ec != std::errc() || ptr != end)
      throw core::InvalidParameter(fmt::format("{}: '{}' is not an integer, {}", c.path_, text, eq));
    return v;
  }
  long long integer_or(const std::string& key, long long lo, long long hi, long long fallback,
                       const char* eq = "scenario format") const {
    return has(key) ? integer(key, lo, hi, eq) : fallback;
  }
  bool boolean(const std::string& key) const {
    const Node c = child(key);
    const std::string text = scalar_text(c.node_, c.path_, "true or false");
    if (text == "true") return true;
    if (text == "false") return false;
    throw core::InvalidParameter(fmt::format("{}: '{}' must be true or false", c.path_, text));
  }
  std::string text(const std::string& key) const {
    const Node c = child(key);
    return scalar_text(c.node_, c.path_);
  }
  Range range(const std::string& key) const {
    const Node c = child(key);
    if (!c.node_.IsSequence() || c.node_.size() != 2)
      throw core::InvalidParameter(fmt::format("{}: must be a [low, high] list", c.path_));
    Range r{c.at(0), c.at(1)};
    if (!(r[0] <= r[1]))
      throw core::InvalidParameter(c.path_ + "[0]", r[0], fmt::format("low must be <= high = {}", r[1]),
                             "scenario format");
    return r;
  }
  // One number for both constraints, or a list [c1, c2] (the per-constraint parameters of Section 5.1.2).
  std::array<double, 2> per_constraint(const std::string& key) const {
    const Node c = child(key);
    if (c.node_.IsScalar()) {
      const double v = number(key);
      return {v, v};
    }
    if (!c.node_.IsSequence() || c.node_.size() != 2)
      throw core::InvalidParameter(fmt::format("{}: must be a number (both constraints) or a list [c1, c2]", c.path_));
    return {c.at(0), c.at(1)};
  }
  std::array<double, 2> pair(const std::string& key) const {
    const Node c = child(key);
    if (!c.node_.IsSequence() || c.node_.size() != 2)
      throw core::InvalidParameter(fmt::format("{}: must be a list of two values (joint 1, joint 2)", c.path_));
    return {c.at(0), c.at(1)};
  }
  // A list of between lo and hi numbers.
  std::vector<double> numbers(const std::string& key, std::size_t lo, std::size_t hi) const {
    const Node c = child(key);
    if (!c.node_.IsSequence() || c.node_.size() < lo || c.node_.size() > hi)
      throw core::InvalidParameter(fmt::format("{}: must be a list of {} to {} numbers", c.path_, lo, hi));
    std::vector<double> v;
    for (std::size_t i = 0; i < c.node_.size(); ++i) v.push_back(c.at(i));
    return v;
  }
  const YAML::Node& raw() const { return node_; }
  const std::string& path() const { return path_; }

 private:
  std::string prefix() const { return path_.empty() ? "" : path_ + "."; }
  double at(std::size_t i) const {
    const std::string p = fmt::format("{}[{}]", path_, i);
    double v = 0;
    try {
      v = node_[i].as<double>();
    } catch (const YAML::Exception&) {
      throw core::InvalidParameter(fmt::format("{}: not a number", p));
    }
    core::require_finite(p, v, "scenario format");
    return v;
  }
  YAML::Node node_;
  std::string path_;
};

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

inline void require_non_negative(const std::string& field, double v, const char* eq = "scenario format") {
  if (!(v >= 0)) throw core::InvalidParameter(field, v, "must be >= 0", eq);
}

// A YAML subtree as JSON (the free-form `thesis:` blocks), at most kMaxFreeFormNodes nodes and
// kMaxFreeFormDepth levels deep.
nlohmann::json yaml_to_json(const YAML::Node& n, const std::string& path);

}  // namespace smcv::analysis
