#include "analysis/common/junit.hpp"

#include <ctime>

#include <fmt/format.h>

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

}  // namespace smcv::analysis
