#include "analysis/report/report_parts.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/common/scenario_file.hpp"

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
  if (thesis.is_string()) {
    r["thesis"] = thesis;
  } else if (thesis.is_object() && thesis.contains(thesis_key)) {
    const double t = thesis[thesis_key].get<double>() * thesis_scale;
    r["thesis"] = t;
    r["difference"] = suite - t;
  }
  return r;
}

namespace {

// gnuplot SCRIPT in `dir`, with an argument vector (no shell), stderr into LOG in the same folder.
// Returns its exit status, or -1 if it could not start.
int run_gnuplot(const fs::path& dir, const std::string& script, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", arg = script;
  char* argv[] = {program.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string plot(const fs::path& dir, const std::string& name, const std::string& script) {
  // `name` is a validated identifier (require_identifier) plus fixed suffixes: it cannot leave `dir`.
  if (!is_safe_file_stem(name)) throw std::logic_error("plot: figure name '" + name + "' is not a safe file name");
  const std::string gp = name + ".gp", svg = name + ".svg";
  std::ofstream(dir / gp) << "set terminal svg size 900,420 dynamic enhanced font 'sans,11'\n"
                          << "set output '" << svg << "'\nset grid\nset key outside right\n" << script;
  const int status = run_gnuplot(dir, gp, name + ".log");
  if (status != 0)
    throw std::runtime_error(fmt::format("gnuplot failed for {} (status {}; see {})", name, status,
                                         (dir / (name + ".log")).string()));
  std::string text = read_file(dir / svg);
  const auto start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);
}

std::string curves_data(const fs::path& dir, const std::string& data, const Curves& curves, double floor,
                        const std::string& style) {
  std::ofstream f(dir / data);
  std::string cmd;
  int index = 0;
  for (const auto& [name, points] : curves) {
    for (const auto& [x, y] : points) f << x << ' ' << std::max(y, floor) << '\n';
    f << "\n\n";
    cmd += fmt::format("{}'{}' index {} u 1:2 w {} t '{}'", index ? ", " : "", data, index, style, name);
    ++index;
  }
  return cmd;
}

std::string tightness_figure(const json& checks, const std::string& name, const fs::path& dir, double floor) {
  const std::string data = name + "_tightness.dat";
  std::ofstream f(dir / data);
  int i = 0;
  for (const auto& c : checks) {
    std::string label = c["method"].get<std::string>();
    label = label.substr(0, label.find(" ("));
    f << i++ << ' ' << std::max(c["worst_ratio"].get<double>(), floor) << " \"" << label << "\"\n";
  }
  f.close();
  return plot(dir, name + "_tightness", fmt::format(
      "set title 'Worst simulated value / bound per claim (<= 1: held)'\nset logscale y\nset yrange [{1:g}:2]\n"
      "set style fill solid 0.6\nset boxwidth 0.6\nset xtics rotate by -30\nunset key\n"
      "plot '{0}' u 1:2:xtic(3) w boxes lc rgb 'steelblue', 1 w l dt 2 lc rgb 'red'\n", data, floor));
}

std::string psi_table(const json& psi) {
  std::string md = "\n| joint | sup abs(Psi_j) lower (Ipopt) [rad/s^2] | certified upper [rad/s^2] | assumed Psi_M [rad/s^2] | certified |\n"
                   "|---|---|---|---|---|\n";
  std::string uncertified;
  for (std::size_t j = 0; j < psi.size(); ++j) {
    const bool ok = psi[j]["assumed"].get<double>() >= psi[j]["upper"].get<double>();
    md += fmt::format("| {} | {} | {} | {} | {} |\n", j + 1, fmt_num(psi[j]["lower"]), fmt_num(psi[j]["upper"]),
                      fmt_num(psi[j]["assumed"]), ok ? "yes" : "NO");
    if (!ok) uncertified += fmt::format("{}{}", uncertified.empty() ? "" : ", ", j + 1);
  }
  md += uncertified.empty() ? "\nPsi_M is certified to bound |Psi_j| for every joint.\n"
                            : "\n**Psi_M lies inside the bracket for joint " + uncertified +
                                  ": the theorem's applicability is not certified there.**\n";
  return md;
}

std::string fmt_num(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  return fmt::format("{:.6g}", v.get<double>());
}

namespace {

void flatten(const json& v, const std::string& key, std::string& md) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) flatten(x, key.empty() ? k : key + "." + k, md);
  } else if (v.is_array() && !v.empty() && v[0].is_structured()) {
    for (std::size_t i = 0; i < v.size(); ++i) flatten(v[i], fmt::format("{}[{}]", key, i + 1), md);
  } else if (v.is_array()) {
    std::string items;
    for (const auto& x : v) items += (items.empty() ? "" : ", ") + fmt_num(x);
    md += fmt::format("| {} | [{}] |\n", key, items);
  } else {
    md += fmt::format("| {} | {} |\n", key, v.is_number() ? fmt_num(v) : v.is_string() ? v.get<std::string>() : v.dump());
  }
}

}  // namespace

std::string parameters_markdown(const json& parameters, const json& thesis_reference) {
  std::string md = "Parameters of this section (SI, the unit in each name; thesis comparisons: " +
                   thesis_reference["note"].get<std::string>() + "):\n\n| parameter | value |\n|---|---|\n";
  flatten(parameters, "", md);
  return md + "\n";
}

std::string campaign_worst_markdown(const json& c) {
  std::string md = "| property | worst margin | tolerance (a priori, from dt) | run |\n|---|---|---|---|\n";
  for (const auto& [k, v] : c["worst"].items()) {
    const std::string unit = v["unit"].get<std::string>();
    md += fmt::format("| {} | {} {} | {} {} | {} |\n", md_cell(k), fmt_num(v["margin"]), unit, fmt_num(v["tolerance"]),
                      unit, v["run"].get<int>());
  }
  const json& r = c["worst_robustness"];
  if (!r.is_null())
    md += fmt::format("\nWorst robustness (margin over the smallest value of its bound; < 0: exceeded): {} in run {}, "
                      "{}.\n", fmt_num(r["value"]), r["run"].get<int>(), md_cell(r["property"]));
  return md;
}

std::string verdicts_markdown(const json& verdicts) {
  std::string md = "\nNominal run verdicts:\n\n| property | outcome | margin | tolerance | tolerance rule |\n"
                   "|---|---|---|---|---|\n";
  for (const auto& v : verdicts) {
    const std::string unit = v["unit"].get<std::string>();
    md += fmt::format("| {} | {}{} | {} {} | {} {} | {} |\n", md_cell(v["property"]), v["outcome"].get<std::string>(),
                      v["meaningful"].get<bool>() ? "" : " (NOT meaningful at this dt)", fmt_num(v["margin"]), unit,
                      fmt_num(v["tolerance"]), unit, md_cell(v["tolerance_rule"]));
  }
  return md;
}

}  // namespace smcv::analysis
