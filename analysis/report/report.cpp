#include "analysis/report/report.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/registry.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One overview row per claim a section's campaigns and checks make (the JUnit collector's scope).
struct OverviewRow {
  std::string claim, worst, runs, verdict;
};

void overview_rows(const json& j, std::vector<OverviewRow>& rows) {
  if (j.is_object()) {
    if (j.contains("worst") && j.contains("assumption_violations") && j["worst"].is_object()) {
      const bool applicable = j["assumption_violations"].get<int>() == 0;
      for (const auto& [property, w] : j["worst"].items()) {
        const double m = w["margin"].get<double>(), tol = w["tolerance"].get<double>();
        const std::string unit = w["unit"].get<std::string>();
        rows.push_back({property, fmt::format("margin {:.4g} {} (tolerance {:.3g})", m, unit, tol),
                        std::to_string(j["runs"].get<int>()),
                        !applicable ? "not applicable (assumptions failed)" : m >= 0 ? "holds ✓" : m >= -tol ? "holds within tolerance ✓" : "EXCEEDED ✗"});
      }
      return;
    }
    if (j.contains("checks") && j["checks"].is_array() && !j["checks"].empty() && j["checks"][0].contains("violations")) {
      for (const auto& c : j["checks"])
        rows.push_back({c["method"].get<std::string>() + ": " + c["claim"].get<std::string>() + " " + c["equation"].get<std::string>(),
                        fmt::format("worst / bound {:.3g}", c["worst_ratio"].get<double>()), std::to_string(c["runs"].get<int>()),
                        c["violations"].get<int>() == 0 ? "holds ✓" : fmt::format("EXCEEDED ✗ ({} runs)", c["violations"].get<int>())});
      return;
    }
    for (const auto& item : j.items()) overview_rows(item.value(), rows);
  } else if (j.is_array()) {
    for (const auto& v : j) overview_rows(v, rows);
  }
}

// The report's first part: how to read it, the contents with anchors, and every campaign and check claim.
std::string overview(const json& rep) {
  std::string md = "How to read this: each section recomputes its theorems' bounds from the scenario's parameters and "
                   "checks them by seeded simulation; the overview lists every simulated claim, its worst value "
                   "(a margin: bound minus worst, >= 0 held; or worst / bound, <= 1 held) and its verdict, each linked "
                   "to its section, where the tables and figures are.\n\n## Contents\n\n";
  for (const auto& sec : rep["scenarios"]) {
    const std::string name = sec["scenario"].get<std::string>();
    md += fmt::format("- [{}](#{})\n", name, name);
  }
  md += "\n## Overview of the simulated claims\n\n| section | claim | worst | runs | verdict |\n|---|---|---|---|---|\n";
  for (const auto& sec : rep["scenarios"]) {
    std::vector<OverviewRow> rows;
    const Study& study = study_of_kind(sec["kind"].get<std::string>());
    if (study.report_junit) {   // a study that names its claims itself
      for (const auto& c : study.report_junit(sec).cases)
        rows.push_back({c.name, c.message, "-", c.failed ? "EXCEEDED ✗" : c.skipped ? "not applicable" : "holds ✓"});
    } else {
      overview_rows(sec, rows);
    }
    const std::string name = sec["scenario"].get<std::string>();
    for (const auto& r : rows)
      md += fmt::format("| [{}](#{}) | {} | {} | {} | {} |\n", name, name, md_cell(r.claim), r.worst, r.runs, r.verdict);
    if (rows.empty()) md += fmt::format("| [{}](#{}) | its claims are in its section's tables | - | - | - |\n", name, name);
  }
  return md + "\n";
}

std::string markdown(const json& rep) {
  std::string md = "# smcverify bound report\n\n" + rep["notes"].get<std::string>() + "\n\n" + overview(rep);
  for (const auto& sec : rep["scenarios"]) {
    md += fmt::format("## {}\n\n{}\n\n", sec["scenario"].get<std::string>(), sec["description"].get<std::string>());
    if (sec.contains("error")) {
      md += "**" + sec["error"].get<std::string>() + "**\n\n";
      continue;
    }
    md += study_of_kind(sec["kind"].get<std::string>()).report_markdown(sec);
  }
  return md;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// "[text](#anchor)" to a link inside the page (the only links the report writes; anchors are section
// names, validated identifiers).
std::string inline_links(const std::string& escaped) {
  std::string out;
  for (std::size_t i = 0; i < escaped.size();) {
    const auto close = escaped.find("](#", i);
    if (escaped[i] == '[' && close != std::string::npos) {
      const auto end = escaped.find(')', close);
      if (end != std::string::npos && escaped.find('[', i + 1) > close) {
        const std::string text = escaped.substr(i + 1, close - i - 1), anchor = escaped.substr(close + 3, end - close - 3);
        out += "<a href='#" + anchor + "'>" + text + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += escaped[i++];
  }
  return out;
}

// Markdown tables, headings and link lists to HTML, figures inlined as SVG: no external references.
std::string html(const json& rep, const std::string& md) {
  std::set<std::string> sections;
  for (const auto& sec : rep["scenarios"]) sections.insert(sec["scenario"].get<std::string>());
  std::string body;
  std::istringstream in(md);
  bool table = false, list = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|", 0) == 0) {
      if (line.rfind("|---", 0) == 0) continue;
      if (!table) body += "<table>";
      table = true;
      body += "<tr>";
      std::string cell;   // cells end at an unescaped '|'; "\|" is a literal bar (md_cell)
      for (std::size_t i = 1; i < line.size(); ++i) {
        if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
          cell += '|';
          ++i;
        } else if (line[i] == '|') {
          body += "<td>" + inline_links(html_escape(cell)) + "</td>";
          cell.clear();
        } else {
          cell += line[i];
        }
      }
      body += "</tr>\n";
      continue;
    }
    if (table) body += "</table>\n", table = false;
    if (line.rfind("- [", 0) == 0) {
      if (!list) body += "<ul>";
      list = true;
      body += "<li>" + inline_links(html_escape(line.substr(2))) + "</li>\n";
      continue;
    }
    if (list) body += "</ul>\n", list = false;
    if (line.rfind("# ", 0) == 0) body += "<h1>" + html_escape(line.substr(2)) + "</h1>\n";
    else if (line.rfind("## ", 0) == 0) {
      const std::string title = line.substr(3);
      body += sections.count(title) ? "<h2 id='" + html_escape(title) + "'>" + html_escape(title) + "</h2>\n"
                                    : "<h2>" + html_escape(title) + "</h2>\n";
    }
    else if (line.rfind("Figures of ", 0) == 0) {
      const std::string name = line.substr(11, line.find(':') - 11);
      for (const auto& sec : rep["scenarios"])
        if (sec["scenario"] == name && sec.contains("figures"))
          for (const auto& [k, svg] : sec["figures"].items()) body += "<div class='fig'>" + svg.get<std::string>() + "</div>\n";
    } else if (!line.empty()) body += "<p>" + html_escape(line) + "</p>\n";
  }
  if (table) body += "</table>\n";
  if (list) body += "</ul>\n";
  return "<!DOCTYPE html><html><head><meta charset='utf-8'><title>smcverify bound report</title>"
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
         "td{border:1px solid #ccc;padding:2px 6px;font-size:90%}tr:first-child td{font-weight:bold}"
         ".fig svg{max-width:100%;height:auto}</style></head><body>" + body + "</body></html>\n";
}

// Every campaign summary (an object with `worst` and `assumption_violations`) and every array of checks
// (objects with `violations`) inside a section, as one suite named by its scenario.
void collect_cases(const json& j, const std::string& classname, JunitSuite& suite) {
  if (j.is_object()) {
    if (j.contains("worst") && j.contains("assumption_violations") && j["worst"].is_object()) {
      for (auto& c : junit_of_campaign(classname, j).cases) suite.cases.push_back(std::move(c));
      return;
    }
    if (j.contains("checks") && j["checks"].is_array() && !j["checks"].empty() && j["checks"][0].contains("violations")) {
      for (auto& c : junit_of_checks(classname, j["checks"], j.value("seed", 0ULL)).cases) suite.cases.push_back(std::move(c));
      return;
    }
    for (const auto& item : j.items()) collect_cases(item.value(), classname, suite);
  } else if (j.is_array()) {
    for (const auto& v : j) collect_cases(v, classname, suite);
  }
}

JunitSuite junit_of_section(const json& sec) {
  const std::string name = sec.value("kind", std::string("section")) + "." + sec.value("scenario", sec.value("name", std::string("?")));
  JunitSuite suite{name, {}};
  collect_cases(sec, name, suite);
  return suite;
}

}  // namespace

int write_report(std::vector<std::string> scenarios, const std::string& out_dir, int runs, bool progress,
                 const std::string& scenario_dir, long long max_steps, const std::string& junit) {
  if (scenarios.empty())
    for (const auto& study : studies())
      for (const auto& name : study.builtin_scenarios) scenarios.push_back((fs::path(scenario_dir) / name).string());
  const fs::path dir(out_dir), fig_dir = dir / "figures";
  make_output_dir(fig_dir, "--out");
  json rep = {{"notes",
               "Every bound is computed by the suite from the scenario's parameters (Ipopt roots, "
               "Boost.Interval enclosures); the thesis column is the value printed in the thesis, "
               "read from the scenario file and converted to the suite's unit, and compared only when the "
               "scenario's parameters are the ones the thesis values belong to (each section's parameter "
               "table says). Units: SI everywhere (rad, rad/s, rad/s^2, m, m/s, s, N m); degrees appear "
               "only in scenario keys ending in _deg. sigma_r,M is the exact supremum over the initial set, the thesis rounds it up "
               "(127, 11, 47, 67). Time unit: seconds."},
              {"scenarios", json::array()}};
  int exit_code = 0;
  const ReportContext context{runs, progress, fig_dir, max_steps};
  for (const auto& path : scenarios) {
    const Study& study = study_of_file(path);
    if (!study.report_section)
      throw core::InvalidParameter(fmt::format("{}: kind: '{}' has no report section", path, study.kind));
    rep["scenarios"].push_back(study.report_section(path, context, exit_code));
  }
  const std::string md = markdown(rep);
  write_text(dir / "report.json", with_versions(rep).dump(2) + "\n", "--out");
  write_text(dir / "report.md", md, "--out");
  write_text(dir / "index.html", html(rep, md), "--out");
  if (!junit.empty()) {
    std::vector<JunitSuite> suites;
    for (const auto& sec : rep["scenarios"]) {
      const Study& study = study_of_kind(sec["kind"].get<std::string>());
      suites.push_back(study.report_junit ? study.report_junit(sec) : junit_of_section(sec));
    }
    write_junit(suites, junit);
  }
  if (progress) std::cerr << "report: wrote " << (dir / "index.html").string() << "\n";
  return exit_code;
}

}  // namespace smcv::analysis
