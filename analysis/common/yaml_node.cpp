#include "analysis/common/yaml_node.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <algorithm>

namespace smcv::analysis {

YAML::Node load_yaml_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw core::InvalidParameter(fmt::format("{}: cannot read scenario: no such file", path));
  if (!fs::is_regular_file(path, ec))
    throw core::InvalidParameter(fmt::format("{}: cannot read scenario: not a regular file ({})", path,
                                             fs::is_directory(path, ec) ? "a directory" : "a device, socket or pipe"));
  const auto size = fs::file_size(path, ec);
  if (ec) throw core::InvalidParameter(fmt::format("{}: cannot read scenario: {}", path, ec.message()));
  if (size > kMaxScenarioBytes)
    throw core::InvalidParameter(fmt::format("{}: cannot read scenario: {} bytes, the limit is {}", path, size,
                                             kMaxScenarioBytes));
  std::ifstream in(path);
  if (!in) throw core::InvalidParameter(fmt::format("{}: cannot read scenario: cannot open it", path));
  std::stringstream text;
  text << in.rdbuf();
  {  // YAML forbids tabs in indentation; say so instead of yaml-cpp's generic parse error.
    std::istringstream lines(text.str());
    int n = 0;
    for (std::string line; std::getline(lines, line);) {
      ++n;
      const auto indent = line.find_first_not_of(" \t");
      if (line.substr(0, indent == std::string::npos ? line.size() : indent).find('\t') != std::string::npos)
        throw core::InvalidParameter(fmt::format("{}:{}: tab characters are not allowed in YAML indentation", path, n));
    }
  }
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw core::InvalidParameter(fmt::format("{}: cannot read scenario: {}", path, e.what()));
  }
}

std::string nearest_key(const std::string& key, const std::set<std::string>& allowed) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto& a : allowed) {   // Levenshtein distance, one row at a time
    std::vector<std::size_t> row(a.size() + 1);
    for (std::size_t j = 0; j <= a.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= key.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= a.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (key[i - 1] == a[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    if (row[a.size()] < best_d) best_d = row[a.size()], best = a;
  }
  return best;
}

namespace {

nlohmann::json to_json(const YAML::Node& n, const std::string& path, int depth, std::size_t& nodes) {
  if (++nodes > kMaxFreeFormNodes)
    throw core::InvalidParameter(fmt::format("{}: more than {} nodes (aliases expanded)", path, kMaxFreeFormNodes));
  if (depth > kMaxFreeFormDepth)
    throw core::InvalidParameter(fmt::format("{}: nested deeper than {} levels", path, kMaxFreeFormDepth));
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) {
      const std::string key = scalar_text(kv.first, path + ".<key>", "a key");
      if (j.contains(key)) throw core::InvalidParameter(fmt::format("{}.{}: duplicate key", path, key));
      j[key] = to_json(kv.second, path + "." + key, depth + 1, nodes);
    }
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (std::size_t i = 0; i < n.size(); ++i) j.push_back(to_json(n[i], fmt::format("{}[{}]", path, i), depth + 1, nodes));
    return j;
  }
  if (n.IsNull()) return nullptr;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    return scalar_text(n, path);
  }
}

}  // namespace

bool valid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    std::size_t len = 0;
    unsigned cp = 0;
    if (c < 0x80) len = 1, cp = c;
    else if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07;
    else return false;
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    static constexpr unsigned kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

nlohmann::json yaml_to_json(const YAML::Node& n, const std::string& path) {
  std::size_t nodes = 0;
  return to_json(n, path, 0, nodes);
}

}  // namespace smcv::analysis
