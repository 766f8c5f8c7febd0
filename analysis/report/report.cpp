#include "analysis/report/report.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/command_output.hpp"
#include "analysis/common/junit.hpp"
#include "analysis/common/method_check.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/scenario_file.hpp"
#include "analysis/report/document.hpp"
#include "analysis/report/report_parts.hpp"
#include "analysis/studies/registry.hpp"
#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One overview row per claim: the claim with its equation, the bound, worst value / bound, the margin,
// the runs and a verdict mark.
struct OverviewRow {
  std::string claim, bound, ratio, margin, runs, verdict;
  bool failed = false;    // the claim failed (for a negative control: it was caught, as it must be)
  bool skipped = false;   // not checked or not proved: never a pass
};

const char* kHolds = "holds ✓";
const char* kExceeded = "EXCEEDED ✗";

// Campaign summaries (`claims` and `assumption_violations`) and arrays of Chapter 2 checks in a section.
// `prefix` names the campaign (a negative control's claims are expected to fail).
void overview_rows(const json& j, bool certified, const std::string& prefix, std::vector<OverviewRow>& rows) {
  if (j.is_object()) {
    if (j.contains("claims") && j.contains("assumption_violations") && j["claims"].is_array()) {
      const bool applicable = j["assumption_violations"].get<int>() == 0;
      for (const auto& c : claims_from_json(j["claims"])) {
        const bool checked = c.runs_checked > 0, reached = c.worst_run >= 0;
        const std::string verdict = !applicable ? "not applicable (assumptions failed)"
                                    : c.outcome == core::ClaimOutcome::kExceeded ? kExceeded
                                    : !checked ? fmt::format("NOT CHECKED ✗ ({})", c.reason)
                                    : !certified ? "not certified (Psi_M below the certified sup)"
                                    : c.outcome == core::ClaimOutcome::kHolds ? kHolds
                                                 : "holds within tolerance ✓";
        rows.push_back({prefix + c.id, reached ? fmt::format("{:.6g} {}", c.bound, c.unit) : "-",
                        reached && !std::isnan(c.worst_ratio) ? fmt::format("{:.6g}", c.worst_ratio) : "-",
                        reached ? fmt::format("{:.4g} {} (tolerance {:.3g})", c.worst_margin, c.unit, c.tolerance) : "-",
                        fmt::format("{} of {}", c.runs_checked, j["runs"].get<int>()), verdict});
      }
      return;
    }
    if (j.contains("checks") && j["checks"].is_array() && !j["checks"].empty() && j["checks"][0].contains("violations")) {
      for (const auto& check : j["checks"]) {
        const MethodCheck m = method_check_from_json(check);
        const core::Claim c = claim_of(m);
        rows.push_back({prefix + c.id, "per run (its section)", fmt_num(check["worst_ratio"]), "-", std::to_string(m.runs),
                        c.outcome == core::ClaimOutcome::kNotChecked ? fmt::format("NOT CHECKED ✗ ({})", c.reason)
                        : c.outcome == core::ClaimOutcome::kExceeded ? fmt::format("{} ({} runs)", kExceeded, m.violations)
                                                                     : kHolds});
      }
      return;
    }
    for (const auto& item : j.items())
      overview_rows(item.value(), certified, item.key() == "negative_control" ? "negative control: " : prefix, rows);
  } else if (j.is_array()) {
    for (const auto& v : j) overview_rows(v, certified, prefix, rows);
  }
}

// Claims a section states outside campaigns: Chapter 3's theorem checks, Theorem 6's excursions.
void section_claims(const json& sec, std::vector<OverviewRow>& rows) {
  if (sec.contains("theorems"))
    for (const auto& t : sec["theorems"])
      rows.push_back({"Theorem " + t["theorem"].get<std::string>() + ": " + t["check"].get<std::string>(), "-",
                      "-", t["measured"].get<std::string>(), "1 run", t["holds"].get<bool>() ? kHolds : kExceeded,
                      !t["holds"].get<bool>()});
  auto reach_row = [&](const json& r, const std::string& prefix) {
    const bool proved = r["proved"].get<bool>();
    const bool refuted = !proved && r.contains("counterexample") && !r["counterexample"].is_null();
    rows.push_back({fmt::format("{}reachability: {} for every admissible Psi_k, Gamma_k", prefix, r["property"].get<std::string>()),
                    "-", "-", fmt::format("certified margin >= {:.4g} (tolerance {:.3g})", r["lower_bound_margin"].get<double>(), r["tolerance"].get<double>()),
                    fmt::format("{} of {} steps, {} boxes", r["steps_proved"].get<long long>(), r["steps"].get<long long>(), r["boxes"].get<long long>()),
                    proved ? "proved ✓" : refuted ? kExceeded : "not proved", refuted, !proved && !refuted});
  };
  if (sec.contains("reachability")) reach_row(sec["reachability"], "");
  if (sec.contains("negative_control") && sec["negative_control"].contains("reachability"))
    reach_row(sec["negative_control"]["reachability"], "negative control: ");
  if (sec.contains("negative_control") && sec["negative_control"].contains("falsification")) {
    const json& f = sec["negative_control"]["falsification"];
    rows.push_back({fmt::format("negative control: falsification ({}), {}", f["algorithm"].get<std::string>(), f["property"].get<std::string>()),
                    "-", "-", "robustness " + fmt_num(f["worst_robustness"]) + " (random runs " + fmt_num(f["monte_carlo"]["worst_robustness"]) + ")",
                    fmt::format("first violation: search {}, random {}", fmt_num(f["first_violation"]), fmt_num(f["monte_carlo"]["first_violation"])),
                    f["first_violation"].is_null() ? kHolds : kExceeded, !f["first_violation"].is_null()});
  }
  if (sec.contains("falsification")) {
    const json& f = sec["falsification"];
    const bool violated = !f["first_violation"].is_null();
    rows.push_back({fmt::format("falsification ({}): the least robust run of the campaign box, {}", f["algorithm"].get<std::string>(),
                                f["property"].get<std::string>()),
                    "-", "-", "robustness " + fmt_num(f["worst_robustness"]) + " (random runs " + fmt_num(f["monte_carlo"]["worst_robustness"]) + ")",
                    std::to_string(f["simulations"].get<int>()), violated ? kExceeded : kHolds, violated});
  }
  if (sec.contains("controllers"))
    for (const auto& c : sec["controllers"]) {
      if (!c.contains("theorem6")) continue;
      const json& e = c["theorem6"];
      const std::string runs = fmt::format("{} of {} excursions checked", e["checked"].get<int>(), e["total"].get<int>());
      const bool unchecked = e["checked"].get<int>() == 0, violated = e["violated"].get<int>() > 0;
      const std::string verdict = unchecked  ? "NOT CHECKED ✗ (no excursion checked)"
                                  : violated ? fmt::format("{} ({})", kExceeded, e["violated"].get<int>())
                                             : kHolds;
      const json& w = e["worst"];
      rows.push_back({c["name"].get<std::string>() + ": return time to the layer (Theorem 6, (4.71)-(4.75))",
                      w.is_object() ? fmt_num(w["bound"]) + " s (worst case)" : "-", fmt_num(e["worst_duration_over_bound"]), "-", runs, verdict,
                      violated, unchecked});
      rows.push_back({c["name"].get<std::string>() + ": gain peak (Theorem 6)", w.is_object() ? fmt_num(w["gain_bound"]) + " (worst case)" : "-",
                      fmt_num(e["worst_gain_over_bound"]), "-", runs, verdict, violated, unchecked});
    }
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
    std::vector<OverviewRow> rows;
    const Study& study = study_of_kind(sec["kind"].get<std::string>());
    if (sec.contains("error")) {
      rows.push_back({"the section could not run", "-", "-", "-", "-", sec["error"].get<std::string>()});
    } else if (study.report_junit) {   // a study that names its claims itself
      for (const auto& c : study.report_junit(sec).cases)
        rows.push_back({c.name, "-", "-", c.message, "-", c.failed ? kExceeded : c.skipped ? "not applicable" : kHolds});
    } else {
      const bool certified = !sec.contains("bounds") || sec["bounds"].value("psi_certified", true);
      overview_rows(sec, certified, "", rows);
      section_claims(sec, rows);
    }
    const std::string name = sec["scenario"].get<std::string>();
    if (rows.empty()) rows.push_back({"comparisons with the thesis, no bound claimed (see its tables)", "-", "-", "-", "-", "-"});
    for (const auto& r : rows) doc.row({link(name, name), r.claim, r.bound, r.ratio, r.margin, r.runs, r.verdict});
  }
  return doc;
}

// The whole report as blocks: title, notes, overview, then each section from its study.
json document(const json& rep) {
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
    study_of_kind(sec["kind"].get<std::string>()).report_document(sec, doc);
  }
  return doc.blocks();
}

// Every campaign summary (an object with `claims` and `assumption_violations`) and every array of checks
// (objects with `violations`) inside a section, as one suite named by its scenario.
// A negative control's campaign is one case: it passes when the control was caught (a claim exceeded or
// its runs' assumptions violated, as the variant must make them), and fails when every claim held.
void collect_cases(const json& j, const std::string& classname, JunitSuite& suite, bool negative = false) {
  if (j.is_object()) {
    if (j.contains("claims") && j.contains("assumption_violations") && j["claims"].is_array()) {
      if (!negative) {
        for (auto& c : junit_of_campaign(classname, j).cases) suite.cases.push_back(std::move(c));
        return;
      }
      bool caught = j["assumption_violations"].get<int>() > 0 || j["bound_violations"].get<int>() > 0;
      for (const auto& c : claims_from_json(j["claims"])) caught |= c.outcome == core::ClaimOutcome::kExceeded;
      suite.cases.push_back({"negative control: its campaign fails its claims", classname, !caught, false,
                             fmt::format("{}: {} runs, {} bound violations, {} assumption violations; campaign seed {}",
                                         caught ? "caught" : "NOT caught", j["runs"].get<int>(), j["bound_violations"].get<int>(),
                                         j["assumption_violations"].get<int>(), j.value("seed", 0ULL))});
      return;
    }
    if (j.contains("checks") && j["checks"].is_array() && !j["checks"].empty() && j["checks"][0].contains("violations")) {
      for (auto& c : junit_of_checks(classname, j["checks"], j.value("seed", 0ULL)).cases) suite.cases.push_back(std::move(c));
      return;
    }
    for (const auto& item : j.items()) collect_cases(item.value(), classname, suite, negative || item.key() == "negative_control");
  } else if (j.is_array()) {
    for (const auto& v : j) collect_cases(v, classname, suite, negative);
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

JunitSuite junit_of_section(const json& sec) {
  const std::string name = sec.value("kind", std::string("section")) + "." + sec.value("scenario", sec.value("name", std::string("?")));
  JunitSuite suite{name, {}};
  collect_cases(sec, name, suite);
  std::vector<OverviewRow> rows;   // the section's other claims, as the overview lists them
  section_claims(sec, rows);
  for (const auto& r : rows) {
    const bool negative = r.claim.rfind("negative control: ", 0) == 0;
    suite.cases.push_back({r.claim, name, negative ? !r.failed : r.failed, !negative && r.skipped,
                           fmt::format("{}; {}; {}", r.verdict, r.margin, r.runs)});
  }
  return suite;
}

}  // namespace

int write_report(std::vector<std::string> scenarios, const std::string& out_dir, int runs, bool progress,
                 const std::string& scenario_dir, long long max_steps, const std::string& junit, Engine engine) {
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
  std::map<std::string, int> seen;   // a name given twice: its own anchor and figure folder, "<name>-2"
  for (const auto& path : scenarios) {
    const Study& study = study_of_file(path);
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
    if (occurrence > 1) sec["scenario"] = fmt::format("{}-{}", sec["scenario"].get<std::string>(), occurrence);
    rep["scenarios"].push_back(std::move(sec));
  }
  rep["document"] = document(rep);   // report.md and index.html are both rendered from report.json
  write_text(dir / "report.json", with_versions(rep).dump(2) + "\n", "--out");
  write_text(dir / "report.md", to_markdown(rep["document"]), "--out");
  write_text(dir / "index.html", to_html(rep["document"], rep), "--out");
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
