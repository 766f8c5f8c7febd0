#include "analysis/report/decimation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

namespace smcv::analysis {

namespace {

// Keeps, among indices [begin, end), the ones of smallest and largest finite v.
void keep_extremes(std::span<const double> v, std::size_t begin, std::size_t end, std::vector<std::size_t>& kept) {
  std::size_t lo = end, hi = end;
  for (std::size_t i = begin; i < end; ++i) {
    if (!std::isfinite(v[i])) continue;
    if (lo == end || v[i] < v[lo]) lo = i;
    if (hi == end || v[i] > v[hi]) hi = i;
  }
  if (lo != end) kept.push_back(lo), kept.push_back(hi);
}

}  // namespace

std::vector<std::size_t> min_max_indices(std::span<const double> x, std::span<const double> y, int bins) {
  if (x.size() != y.size() || bins < 1) throw std::invalid_argument("min_max_indices: x and y differ in size, or bins < 1");
  const std::size_t n = x.size();
  std::vector<std::size_t> kept;
  if (n <= 2 * static_cast<std::size_t>(bins) + 2) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  kept = {0, n - 1};
  const bool time_series = std::is_sorted(x.begin(), x.end()) && x.back() > x.front();
  if (time_series) {
    const double width = (x.back() - x.front()) / bins;
    std::size_t begin = 0;
    for (int b = 0; b < bins && begin < n; ++b) {
      const double right = b + 1 == bins ? x.back() : x.front() + (b + 1) * width;
      std::size_t end = begin;
      while (end < n && (x[end] < right || b + 1 == bins)) ++end;
      keep_extremes(y, begin, end, kept);
      begin = end;
    }
  } else {
    for (int b = 0; b < bins; ++b) {
      const std::size_t begin = n * b / bins, end = n * (b + 1) / bins;
      keep_extremes(y, begin, end, kept);
      keep_extremes(x, begin, end, kept);
    }
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

namespace {

// Tenths of a pixel as the shortest SVG number: "12.3", "-.5", "7", "0".
std::string tenths(long v) {
  const long a = std::labs(v);
  const char* sign = v < 0 ? "-" : "";
  if (a % 10 == 0) return fmt::format("{}{}", sign, a / 10);
  return a < 10 ? fmt::format("{}.{}", sign, a) : fmt::format("{}{}.{}", sign, a / 10, a % 10);
}

// A path's d attribute of only "M x,y", "L x,y" and "Z" commands, compacted; nullopt for anything else.
std::optional<std::string> compact_path(const std::string& d) {
  std::string out;
  const char* p = d.c_str();
  long px = 0, py = 0, sx = 0, sy = 0;
  bool have = false, first_line = false;
  while (true) {
    while (std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (!*p) break;
    const char cmd = *p++;
    if (cmd == 'Z' || cmd == 'z') {
      if (!have) return std::nullopt;
      out += 'Z';
      px = sx, py = sy, first_line = true;
      continue;
    }
    if (cmd != 'M' && cmd != 'L') return std::nullopt;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p || *end != ',') return std::nullopt;
    p = end + 1;
    const double y = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    p = end;
    const long rx = std::lround(x * 10), ry = std::lround(y * 10);
    if (cmd == 'M' || !have) {
      out += fmt::format("M{},{}", tenths(rx), tenths(ry));
      sx = rx, sy = ry, first_line = true;
    } else if (rx != px || ry != py || first_line) {
      const std::string dy = tenths(ry - py);
      out += fmt::format("{}{}{}{}", first_line ? "l" : " ", tenths(rx - px), dy[0] == '-' ? "" : ",", dy);
      first_line = false;
    }
    px = rx, py = ry, have = true;
  }
  return out;
}

}  // namespace

std::string compact_svg(const std::string& svg) {
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  bool line_start = true;
  while (i < svg.size()) {
    if (line_start && (svg[i] == ' ' || svg[i] == '\t')) {
      ++i;
      continue;
    }
    line_start = svg[i] == '\n';
    if (svg.compare(i, 3, "d='") == 0) {
      const std::size_t close = svg.find('\'', i + 3);
      if (close != std::string::npos) {
        const auto compact = compact_path(svg.substr(i + 3, close - i - 3));
        if (compact) {
          out += "d='" + *compact + "'";
          i = close + 1;
          continue;
        }
      }
    }
    out += svg[i++];
  }
  return out;
}

}  // namespace smcv::analysis
