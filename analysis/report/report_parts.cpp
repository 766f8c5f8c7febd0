#include "analysis/report/report_parts.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/common/output_files.hpp"
#include "core/errors.hpp"
#include "analysis/common/scenario_file.hpp"
#include "analysis/report/decimation.hpp"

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
  write_text(dir / gp, "set terminal svg size 900,420 dynamic enhanced font 'sans,11'\nset output '" + svg +
                           "'\nset grid\nset key outside right\n" + script, "--out");
  const int status = run_gnuplot(dir, gp, name + ".log");
  if (status != 0)
    throw std::runtime_error(fmt::format("gnuplot failed for {} (status {}; see {})", name, status,
                                         (dir / (name + ".log")).string()));
  const std::string drawn = read_file(dir / svg);
  if (drawn.find("</svg>") == std::string::npos)   // gnuplot could not write it whole (a full disk)
    throw core::InvalidParameter(fmt::format("--out {}: the figure was not written whole (see {})", (dir / svg).string(),
                                             (dir / (name + ".log")).string()));
  std::string text = compact_svg(drawn);
  write_text(dir / svg, text, "--out");
  const auto start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);
}

std::string series_data(const fs::path& dir, const std::string& data, const std::vector<Series>& series, double floor) {
  std::ostringstream f;
  f.precision(10);
  std::string cmd;
  int index = 0;
  for (const auto& s : series) {
    for (std::size_t i : min_max_indices(s.x, s.y, kFigureBins)) f << s.x[i] << ' ' << std::max(s.y[i], floor) << '\n';
    f << "\n\n";
    cmd += fmt::format("{}'{}' index {} u 1:2 w {} {}", index ? ", " : "", data, index, s.style,
                       s.title.empty() ? std::string("notitle") : "t '" + s.title + "'");
    ++index;
  }
  write_text(dir / data, f.str(), "--out");
  return cmd;
}

std::string curves_data(const fs::path& dir, const std::string& data, const Curves& curves, double floor,
                        const std::string& style) {
  std::vector<Series> series;
  for (const auto& [name, points] : curves) {
    Series s{name, style, {}, {}};
    for (const auto& [x, y] : points) s.x.push_back(x), s.y.push_back(y);
    series.push_back(std::move(s));
  }
  return series_data(dir, data, series, floor);
}

std::string tightness_figure(const fs::path& dir, const std::string& name, const Ratios& ratios, double floor) {
  const std::string data = name + "_tightness.dat";
  const double top = 20;
  double low = 0.1;   // the axis starts a decade below the smallest ratio (the figure's scale only)
  for (const auto& r : ratios)
    if (std::isfinite(r.second) && r.second > 0) low = std::min(low, r.second / 10);
  low = std::max(low, floor);
  std::ostringstream f;
  int i = 0;
  for (const auto& [label, ratio] : ratios) {
    std::string text;   // gnuplot's quoted label: no double quote
    for (char c : label) text += c == '"' ? '\'' : c;
    f << i++ << ' ' << std::clamp(std::isfinite(ratio) ? ratio : top, low, top) << " \"" << text << "\" "
      << (std::isfinite(ratio) ? fmt::format("{:.3g}", ratio) : std::string("inf")) << '\n';
  }
  write_text(dir / data, f.str(), "--out");
  return plot(dir, name + "_tightness", fmt::format(
      "set title 'Tightness: worst simulated value / bound (<= 1 held; far below 1 conservative)'\n"
      "set logscale x\nset format x '10^{{%L}}'\nset xrange [{1:g}:{2:g}]\nset yrange [{3}:-0.5]\n"
      "set ytics font ',8' noenhanced\nset style fill solid 0.6\nunset key\n"
      "set arrow from 1, graph 0 to 1, graph 1 nohead dt 2 lw 2 lc rgb 'red'\n"
      "plot '{0}' u ({1:g}):1:({1:g}):2:($1-0.3):($1+0.3):ytic(3) w boxxyerror lc rgb 'steelblue', "
      "'' u 2:1:4 w labels left offset 0.5,0 font ',8'\n",
      data, low, top, std::max(i, 1) - 0.5));
}

Ratios check_ratios(const json& checks) {
  Ratios out;
  for (const auto& c : checks) {
    std::string label = c["method"].get<std::string>();
    out.push_back({label.substr(0, label.find(" (")), c["worst_ratio"].get<double>()});
  }
  return out;
}

Ratios campaign_ratios(const json& campaign) {
  Ratios out;
  for (const auto& c : campaign["claims"])
    if (c["worst_ratio"].is_number()) out.push_back({c["id"].get<std::string>(), c["worst_ratio"].get<double>()});
  return out;
}

void psi_table(Document& doc, const json& psi) {
  doc.table({"joint", "sup abs(Psi_j) lower (Ipopt) [rad/s^2]", "certified upper [rad/s^2]", "assumed Psi_M [rad/s^2]", "certified"});
  std::string uncertified;
  for (std::size_t j = 0; j < psi.size(); ++j) {
    const bool ok = psi[j]["assumed"].get<double>() >= psi[j]["upper"].get<double>();
    doc.row({std::to_string(j + 1), fmt_num(psi[j]["lower"]), fmt_num(psi[j]["upper"]), fmt_num(psi[j]["assumed"]), ok ? "yes" : "NO"});
    if (!ok) uncertified += fmt::format("{}{}", uncertified.empty() ? "" : ", ", j + 1);
  }
  if (uncertified.empty()) doc.paragraph("Psi_M is certified to bound |Psi_j| for every joint.");
  else doc.strong("Psi_M lies inside the bracket for joint " + uncertified + ": the theorem's applicability is not certified there.");
}

std::string fmt_num(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  return fmt::format("{:.6g}", v.get<double>());
}

namespace {

void flatten(const json& v, const std::string& key, Document& doc) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) flatten(x, key.empty() ? k : key + "." + k, doc);
  } else if (v.is_array() && !v.empty() && v[0].is_structured()) {
    for (std::size_t i = 0; i < v.size(); ++i) flatten(v[i], fmt::format("{}[{}]", key, i + 1), doc);
  } else if (v.is_array()) {
    std::string items;
    for (const auto& x : v) items += (items.empty() ? "" : ", ") + fmt_num(x);
    doc.row({key, "[" + items + "]"});
  } else {
    doc.row({key, v.is_number() ? fmt_num(v) : v.is_string() ? v.get<std::string>() : v.dump()});
  }
}

}  // namespace

void parameters_table(Document& doc, const json& parameters, const json& thesis_reference) {
  doc.paragraph("Parameters of this section (SI, the unit in each name; thesis comparisons: " +
                thesis_reference["note"].get<std::string>() + "):");
  doc.table({"parameter", "value"});
  flatten(parameters, "", doc);
}

void comparison_table(Document& doc, const json& rows, const std::string& seen_header) {
  doc.table({"quantity", "unit", "suite", "certified enclosure", "thesis", "suite - thesis", seen_header});
  for (const auto& r : rows)
    doc.row({r["quantity"], r["unit"], fmt_num(r["suite"]), fmt::format("[{}, {}]", fmt_num(r["enclosure"][0]), fmt_num(r["enclosure"][1])),
             fmt_num(r["thesis"]), fmt_num(r["difference"]), fmt_num(r["worst_seen"])});
}

void checks_table(Document& doc, const json& checks, const std::string& what) {
  doc.table({what, "claim", "equation", "runs", "violations", "worst / bound", "note"});
  for (const auto& c : checks)
    doc.row({c["method"], c["claim"], c["equation"], std::to_string(c["runs"].get<int>()),
             std::to_string(c["violations"].get<int>()), fmt_num(c["worst_ratio"]), c["note"]});
}

void campaign_worst_table(Document& doc, const json& c) {
  doc.table({"claim", "outcome", "worst margin", "tolerance (a priori, from dt)", "worst value / bound", "run", "runs checked"});
  for (const auto& v : c["claims"]) {
    const std::string unit = v["unit"].get<std::string>();
    const bool checked = !v["worst_run"].is_null();   // some run reached it
    const std::string reason = v["reason"].get<std::string>();
    doc.row({v["id"], v["outcome"].get<std::string>() + (reason.empty() ? "" : " (" + reason + ")"),
             checked ? fmt_num(v["worst_margin"]) + " " + unit : "-", checked ? fmt_num(v["tolerance"]) + " " + unit : "-",
             fmt_num(v["worst_ratio"]), checked ? std::to_string(v["worst_run"].get<int>()) : "-",
             fmt::format("{} of {}", v["runs_checked"].get<int>(),
                         v["runs_checked"].get<int>() + v["runs_unreached"].get<int>() + v["runs_assumption_failed"].get<int>())});
  }
  const json& r = c["worst_robustness"];
  if (!r.is_null())
    doc.paragraph(fmt::format("Worst robustness (margin over the smallest value of its bound; < 0: exceeded): {} in run {}, {}.",
                              fmt_num(r["value"]), r["run"].get<int>(), r["property"].get<std::string>()));
}

void verdicts_table(Document& doc, const json& verdicts) {
  doc.paragraph("Nominal run verdicts:");
  doc.table({"property", "outcome", "margin", "tolerance", "tolerance rule"});
  for (const auto& v : verdicts) {
    const std::string unit = v["unit"].get<std::string>();
    doc.row({v["property"], v["outcome"].get<std::string>() + (v["meaningful"].get<bool>() ? "" : " (NOT meaningful at this dt)"),
             fmt_num(v["margin"]) + " " + unit, fmt_num(v["tolerance"]) + " " + unit, v["tolerance_rule"]});
  }
}

void falsification_paragraph(Document& doc, const json& f, const std::string& lead) {
  auto found = [](const json& r) {
    return r["first_violation"].is_null() ? std::string("no violation")
                                          : fmt::format("a violation at simulation {}", r["first_violation"].get<int>());
  };
  doc.paragraph(fmt::format("{} searched {} for the least robust run (robustness: {}): {} simulations, least robust {} ({}), {}; "
                            "{} random runs of the same seed: least robust {}, {}.",
                            f["algorithm"].get<std::string>(), f.contains("parameterization") ? f["parameterization"].get<std::string>() : "the campaign box",
                            f["robustness"].get<std::string>(), f["simulations"].get<int>(), fmt_num(f["worst_robustness"]),
                            f["property"].get<std::string>(), found(f), f["monte_carlo"]["simulations"].get<int>(),
                            fmt_num(f["monte_carlo"]["worst_robustness"]), found(f["monte_carlo"])),
                lead);
}

}  // namespace smcv::analysis
