#include "analysis/report/report_parts.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace smcv::analysis {

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

json row(const std::string& quantity, const std::string& unit, double suite, const core::Certified& c,
         const json& thesis, const std::string& thesis_key, double thesis_scale, json worst) {
  json r = {{"quantity", quantity}, {"unit", unit}, {"suite", suite}, {"enclosure", {c.lo, c.hi}},
            {"thesis", nullptr}, {"difference", nullptr}, {"worst_seen", worst}};
  if (thesis.is_object() && thesis.contains(thesis_key)) {
    const double t = thesis[thesis_key].get<double>() * thesis_scale;
    r["thesis"] = t;
    r["difference"] = suite - t;
  }
  return r;
}

std::string plot(const fs::path& dir, const std::string& name, const std::string& script) {
  const fs::path gp = dir / (name + ".gp"), svg = dir / (name + ".svg");
  std::ofstream(gp) << "set terminal svg size 900,420 dynamic enhanced font 'sans,11'\n"
                    << "set output '" << svg.string() << "'\nset grid\nset key outside right\n"
                    << script;
  const std::string cmd = fmt::format("gnuplot '{}' 2>'{}'", gp.string(), (dir / (name + ".log")).string());
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed for " + name);
  std::string text = read_file(svg);
  const auto start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);
}

std::string fmt_num(const json& v) {
  if (v.is_null()) return "-";
  return fmt::format("{:.6g}", v.get<double>());
}

}  // namespace smcv::analysis
