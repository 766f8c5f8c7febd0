// Progress on stderr (analysis/common/progress.hpp): a redrawn line on a terminal, plain periodic lines
// in a log, nothing with --quiet.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include "analysis/common/progress.hpp"

namespace {

// Runs `body` with std::cerr captured.
template <class Body>
std::string captured(Body body) {
  std::ostringstream out;
  auto* old = std::cerr.rdbuf(out.rdbuf());
  body();
  std::cerr.rdbuf(old);
  return out.str();
}

}  // namespace

TEST(Progress, PlainLinesInALogRedrawnOnATerminalNothingWhenQuiet) {
  using smcv::analysis::Progress;
  const std::string log = captured([] {
    Progress p(true, false, 0.0);   // a log, a line whenever due (period 0)
    p.update([] { return std::string("verify: 1/3 runs"); });
    p.update([] { return std::string("verify: 2/3 runs"); });
    p.done("verify: 3/3 runs");
  });
  EXPECT_EQ(log, "verify: 1/3 runs\nverify: 2/3 runs\nverify: 3/3 runs\n");
  const std::string tty = captured([] {
    Progress p(true, true, 5.0);   // a terminal redraws at most five times a second
    p.update([] { return std::string("first, a long status"); });
    p.done("done");
  });
  EXPECT_EQ(tty.find('\n'), tty.size() - 1) << tty;   // one line, ended once
  EXPECT_NE(tty.find("\rdone"), std::string::npos) << tty;
  const std::string slow = captured([] {
    Progress p(true, false, 3600.0);   // a log with a long period: only the final line
    for (int i = 0; i < 100; ++i) p.update([] { return std::string("busy"); });
    p.done("finished");
  });
  EXPECT_EQ(slow, "finished\n");
  const std::string quiet = captured([] {
    Progress p(false, false, 0.0);
    p.update([] { return std::string("x"); });
    p.done("y");
  });
  EXPECT_TRUE(quiet.empty());
}
