#pragma once
// JUnit XML for CI systems (GitLab, Jenkins, GitHub show it without glue): one <testsuite> per
// scenario, one <testcase> per claim or property, a <failure> carrying the worst run, its seed and
// margin. The structure follows the JUnit schema's required parts: <testsuites> with tests and
// failures, each <testsuite> with name, tests, failures, errors, skipped, each <testcase> with name and
// classname, <failure> with message and type. Every text is XML-escaped.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

struct JunitCase {
  std::string name;        // the claim or property
  std::string classname;   // the study and scenario, e.g. "constrained_smc.prop16_A_to_B"
  bool failed = false;
  bool skipped = false;    // not applicable, or its runs verify nothing
  std::string message;     // one line: the worst run, its seed, its margin
};

struct JunitSuite {
  std::string name;
  std::vector<JunitCase> cases;
};

// The XML of `suites` (one <testsuites> root).
std::string junit_xml(const std::vector<JunitSuite>& suites);
// Writes it to `path` (checked like every output: exit 2 naming the path when it cannot be written).
void write_junit(const std::vector<JunitSuite>& suites, const std::string& path);

}  // namespace smcv::analysis
