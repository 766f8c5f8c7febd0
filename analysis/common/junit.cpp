#include "analysis/common/junit.hpp"

#include <ctime>

#include <fmt/format.h>

#include "analysis/common/claims.hpp"
#include "analysis/common/method_check.hpp"
#include "analysis/common/output_files.hpp"

namespace smcv::analysis {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') out += ' ';   // not allowed in XML 1.0
        else out += c;
    }
  }
  return out;
}

}  // namespace

std::string junit_xml(const std::vector<JunitSuite>& suites) {
  int tests = 0, failures = 0, skipped = 0;
  for (const auto& s : suites)
    for (const auto& c : s.cases) tests++, failures += c.failed, skipped += c.skipped;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
  std::string xml = fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"smcverify\" tests=\"{}\" "
                                "failures=\"{}\" errors=\"0\" skipped=\"{}\" time=\"0\">\n", tests, failures, skipped);
  int id = 0;
  for (const auto& s : suites) {
    int f = 0, k = 0;
    for (const auto& c : s.cases) f += c.failed, k += c.skipped;
    xml += fmt::format("  <testsuite id=\"{}\" package=\"smcverify\" name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" "
                       "skipped=\"{}\" time=\"0\" timestamp=\"{}\" hostname=\"localhost\">\n    <properties/>\n",
                       id++, escape(s.name), s.cases.size(), f, k, stamp);
    for (const auto& c : s.cases) {
      xml += fmt::format("    <testcase name=\"{}\" classname=\"{}\" time=\"0\"", escape(c.name), escape(c.classname));
      if (c.failed) xml += fmt::format(">\n      <failure message=\"{0}\" type=\"bound exceeded\">{0}</failure>\n    </testcase>\n", escape(c.message));
      else if (c.skipped) xml += fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n", escape(c.message));
      else xml += "/>\n";
    }
    xml += "    <system-out/>\n    <system-err/>\n  </testsuite>\n";
  }
  return xml + "</testsuites>\n";
}

void write_junit(const std::vector<JunitSuite>& suites, const std::string& path) {
  write_text(path, junit_xml(suites), "--junit");
}

JunitSuite junit_of_campaign(const std::string& classname, const nlohmann::json& summary) {
  JunitSuite s{classname, {}};
  const auto seed = summary.value("seed", 0ULL);
  for (const auto& c : claims_from_json(summary.at("claims"))) {
    const bool failed = c.outcome == core::ClaimOutcome::kExceeded || c.outcome == core::ClaimOutcome::kAssumptionViolated;
    const bool skipped = c.outcome == core::ClaimOutcome::kNotChecked || c.outcome == core::ClaimOutcome::kNotCertified;
    const std::string message =
        c.runs_checked == 0
            ? fmt::format("{}: {}; campaign seed {}", core::to_string(c.outcome), c.reason, seed)
            : fmt::format("{}: worst margin {:.6g} {} (tolerance {:.3g}) in run {} of campaign seed {}; checked by {} runs",
                          core::to_string(c.outcome), c.worst_margin, c.unit, c.tolerance, c.worst_run, seed, c.runs_checked);
    s.cases.push_back({c.id, classname, failed, skipped, message});
  }
  const int bad = summary.at("assumption_violations").get<int>();
  s.cases.push_back({"assumptions hold in every run", classname, bad > 0, false,
                     fmt::format("{} of {} runs had their assumptions violated (they verify nothing); campaign seed {}", bad,
                                 summary.at("runs").get<int>(), seed)});
  return s;
}

JunitSuite junit_of_checks(const std::string& classname, const nlohmann::json& checks, unsigned long long seed) {
  JunitSuite s{classname, {}};
  for (const auto& j : checks) {
    const MethodCheck m = method_check_from_json(j);
    const core::Claim c = claim_of(m);
    s.cases.push_back({c.id, classname, c.outcome == core::ClaimOutcome::kExceeded,
                       c.outcome == core::ClaimOutcome::kNotChecked,
                       c.outcome == core::ClaimOutcome::kNotChecked
                           ? fmt::format("not checked: {}; seed {}", c.reason, seed)
                           : fmt::format("{} of {} runs exceeded the bound; worst / bound {:.6g}; seed {}", m.violations,
                                         m.runs, m.worst_ratio, seed)});
  }
  return s;
}

}  // namespace smcv::analysis
