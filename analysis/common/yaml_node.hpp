#pragma once
// Strict reading of YAML scenario files: every map lists its allowed keys, every value is typed and
// finite, every error names the key's path (core::InvalidParameter, exit 2).
#include <array>
#include <set>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"

namespace smcv::analysis {

using Range = std::array<double, 2>;

// Walks one YAML map, checks its keys against an allowed list, and reads typed values by path.
class Node {
 public:
  Node(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  void allow(const std::set<std::string>& keys) const {
    if (!node_.IsMap()) throw core::InvalidParameter(fmt::format("{}: must be a map", path_));
    for (const auto& kv : node_) {
      const auto key = kv.first.as<std::string>();
      if (!keys.count(key))
        throw core::InvalidParameter(fmt::format("{}{}: unknown key (allowed: {})", prefix(), key,
                                           fmt::join(keys, ", ")));
    }
  }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  Node child(const std::string& key) const {
    if (!has(key)) throw core::InvalidParameter(fmt::format("{}{}: missing key", prefix(), key));
    return {node_[key], prefix() + key};
  }
  double number(const std::string& key) const {
    const Node c = child(key);
    double v = 0;
    try {
      v = c.node_.as<double>();
    } catch (const YAML::Exception&) {
      throw core::InvalidParameter(fmt::format("{}: '{}' is not a number", c.path_, c.node_.Scalar()));
    }
    core::require_finite(c.path_, v, "scenario format");
    return v;
  }
  double number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  std::string text(const std::string& key) const { return child(key).node_.as<std::string>(); }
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
  std::array<double, 2> pair(const std::string& key) const {
    const Node c = child(key);
    if (!c.node_.IsSequence() || c.node_.size() != 2)
      throw core::InvalidParameter(fmt::format("{}: must be a list of two values (joint 1, joint 2)", c.path_));
    return {c.at(0), c.at(1)};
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

// The file's YAML; a parse error names the file.
inline YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw core::InvalidParameter(fmt::format("{}: cannot read scenario: {}", path, e.what()));
  }
}

inline void require_positive(const std::string& field, double v, const char* eq) {
  if (!(v > 0)) throw core::InvalidParameter(field, v, "must be > 0", eq);
}

inline void require_non_negative(const std::string& field, double v, const char* eq = "scenario format") {
  if (!(v >= 0)) throw core::InvalidParameter(field, v, "must be >= 0", eq);
}

// A YAML subtree as JSON (the free-form `thesis:` blocks).
inline nlohmann::json yaml_to_json(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.as<std::string>()] = yaml_to_json(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& v : n) j.push_back(yaml_to_json(v));
    return j;
  }
  if (n.IsNull()) return nullptr;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return n.as<std::string>();
  }
}

}  // namespace smcv::analysis
