#include "analysis/report/report.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/common/command_output.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/scenario_file.hpp"
#include "analysis/common/section_claims.hpp"
#include "analysis/report/document.hpp"
#include "analysis/report/report_parts.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One overview row per claim: the claim with its equation, the bound, worst value / bound, the margin
// (or what was measured), what checked it and a verdict mark.
std::vector<std::string> overview_row(const SectionClaim& s) {
  const core::Claim& c = s.claim;
  const bool reached = c.worst_run >= 0;
  std::string verdict;
  if (s.negative_control) verdict = s.passes() ? "caught ✓" : "NOT CAUGHT ✗";
  else if (c.outcome == core::ClaimOutcome::kHolds) verdict = "holds ✓";
  else if (c.outcome == core::ClaimOutcome::kHoldsWithinTolerance) verdict = "holds within tolerance ✓";
  else if (c.outcome == core::ClaimOutcome::kExceeded) verdict = "EXCEEDED ✗";
  else verdict = fmt::format("{} ✗ ({})", core::to_string(c.outcome), c.reason);
  return {s.negative_control ? "negative control: " + c.id : c.id, reached ? fmt::format("{:.6g} {}", c.bound, c.unit) : "-",
          !std::isnan(c.worst_ratio) ? fmt::format("{:.6g}", c.worst_ratio) : "-",
          !s.measured.empty() ? s.measured
          : reached           ? fmt::format("{:.4g} {} (tolerance {:.3g})", c.worst_margin, c.unit, c.tolerance)
                              : "-",
          s.checked_by, verdict};
}

// The report's first part: how to read it, the contents with anchors, and every claim.
Document overview(const json& rep) {
  Document doc;
  doc.paragraph("Each section recomputes its theorems' bounds from the scenario's parameters (certified: Ipopt roots "
                "enclosed by interval arithmetic) and checks them by seeded simulation. The overview lists every claim: "
                "its bound (the smallest value where the bound varies along a run), the worst value seen divided by the "
                "bound (<= 1 held; far below 1: the bound is conservative), the worst margin (bound minus value) with "
                "the tolerance one sampling interval allows, the runs and the verdict; each row links to its section, "
                "where the tables and figures are (a tightness figure per section).", "How to read this.");
  doc.heading(2, "Contents");
  std::vector<std::pair<std::string, std::string>> contents;
  for (const auto& sec : rep["scenarios"]) contents.push_back({sec["scenario"].get<std::string>(), sec["scenario"].get<std::string>()});
  doc.links(contents);
  doc.heading(2, "Overview of the claims");
  doc.table({"section", "claim", "bound", "worst / bound", "worst margin", "runs", "verdict"});
  for (const auto& sec : rep["scenarios"]) {
    const std::string name = sec["scenario"].get<std::string>();
    if (sec.contains("error")) {
      doc.row({link(name, name), "the section could not run", "-", "-", "-", "-", sec["error"].get<std::string>()});
      continue;
    }
    const std::vector<SectionClaim> claims = section_claims_from_json(sec.at("claims"));
    if (claims.empty()) doc.row({link(name, name), "comparisons with the thesis, no bound claimed (see its tables)", "-", "-", "-", "-", "-"});
    for (const auto& c : claims) {
      std::vector<json> row = {link(name, name)};
      for (auto& cell : overview_row(c)) row.push_back(std::move(cell));
      doc.row(std::move(row));
    }
  }
  return doc;
}

// The whole report as blocks: title, notes, overview, then each section from its study.
json document(const Registry& registry, const json& rep) {
  Document doc;
  doc.heading(1, "smcverify bound report");
  doc.paragraph(rep["notes"].get<std::string>());
  doc.append(overview(rep));
  for (const auto& sec : rep["scenarios"]) {
    const std::string name = sec["scenario"].get<std::string>();
    doc.heading(2, name, name);
    doc.paragraph(sec["description"].get<std::string>());
    if (sec.contains("error")) {
      doc.strong(sec["error"].get<std::string>());
      continue;
    }
    registry.of_kind(sec["kind"].get<std::string>()).report_document(sec, doc);
  }
  return doc.blocks();
}

// A report folder holds only what a report writes (report.json, report.md, index.html, figures/ and
// their temporary files); one holding anything else is another tool's, and nothing is written to it.
void refuse_foreign_files(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name == "report.json" || name == "report.md" || name == "index.html" || name == "figures" ||
                      (name.starts_with(".") && name.find(".tmp.") != std::string::npos);
    if (!ours)
      throw core::InvalidParameter(fmt::format("--out {}: holds {}, which a report does not write: it is not a smcverify "
                                               "report folder; choose a new or empty folder (nothing was written)",
                                               dir.string(), name));
  }
}

// The scenario's `name:` when it is an identifier (the study's reader enforces that), else "": only a
// checked identifier ever becomes a folder name.
std::string declared_name(const std::string& path) {
  try {
    const YAML::Node name = YAML::LoadFile(path)["name"];
    if (name && name.IsScalar() && is_identifier(name.Scalar())) return name.Scalar();
  } catch (const YAML::Exception&) {   // the study's reader names the error
  }
  return "";
}

// The section's claims as one suite named kind.scenario.
JunitSuite junit_of_section(const json& sec) {
  const std::string name = sec.value("kind", std::string("section")) + "." + sec.value("scenario", std::string("?"));
  if (sec.contains("error")) return {name, {{"the section ran", name, true, false, sec["error"].get<std::string>()}}};
  return junit_of_claims(name, section_claims_from_json(sec.at("claims")));
}

}  // namespace

int write_report(const Registry& registry, std::vector<std::string> scenarios, const std::string& out_dir, int runs, bool progress,
                 const std::string& scenario_dir, long long max_steps, const std::string& junit, Engine engine) {
  if (scenarios.empty())
    for (const auto& study : registry.all())
      for (const auto& name : study.builtin_scenarios) scenarios.push_back((fs::path(scenario_dir) / name).string());
  const fs::path dir(out_dir), fig_dir = dir / "figures";
  refuse_foreign_files(dir);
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
  std::map<std::string, int> seen;   // a name given twice: its own anchor and figure folder, "<name>-2"
  for (const auto& path : scenarios) {
    const Study& study = registry.of_file(path);
    if (!study.report_section)
      throw core::InvalidParameter(fmt::format("{}: kind: '{}' has no report section", path, study.kind));
    const std::string name = declared_name(path);
    const int occurrence = ++seen[name];
    ReportContext context{runs, progress, fig_dir, max_steps, engine};
    if (occurrence > 1) {
      context.fig_dir = fig_dir / fmt::format("{}-{}", name, occurrence);
      make_output_dir(context.fig_dir, "--out");
    }
    json sec = study.report_section(path, context, exit_code);
    if (!sec.contains("error")) exit_code = std::max(exit_code, claims_exit_code(sec["scenario"].get<std::string>(), section_claims_from_json(sec.at("claims"))));
    if (occurrence > 1) sec["scenario"] = fmt::format("{}-{}", sec["scenario"].get<std::string>(), occurrence);
    rep["scenarios"].push_back(std::move(sec));
  }
  rep["document"] = document(registry, rep);   // report.md and index.html are both rendered from report.json
  write_text(dir / "report.json", with_versions(rep).dump(2) + "\n", "--out");
  write_text(dir / "report.md", to_markdown(rep["document"]), "--out");
  write_text(dir / "index.html", to_html(rep["document"], rep), "--out");
  if (!junit.empty()) {
    std::vector<JunitSuite> suites;
    for (const auto& sec : rep["scenarios"]) suites.push_back(junit_of_section(sec));
    write_junit(suites, junit);
  }
  if (progress) std::cerr << "report: wrote " << (dir / "index.html").string() << "\n";
  return exit_code;
}

}  // namespace smcv::analysis
