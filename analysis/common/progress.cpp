#include "analysis/common/progress.hpp"

#include <unistd.h>

#include <iostream>

namespace smcv::analysis {

Progress::Progress(bool enabled, double period_s) : Progress(enabled, isatty(STDERR_FILENO) == 1, period_s) {}

Progress::Progress(bool enabled, bool terminal, double period_s)
    : enabled_(enabled),
      terminal_(terminal),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(terminal ? 0.2 : period_s))),
      last_(std::chrono::steady_clock::now()) {}

bool Progress::due() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < period_) return false;
  last_ = now;
  return true;
}

void Progress::print(const std::string& line, bool final) {
  if (terminal_) {
    std::cerr << '\r' << line;
    if (line.size() < width_) std::cerr << std::string(width_ - line.size(), ' ');
    width_ = line.size();
    std::cerr << (final ? "\n" : "") << std::flush;
    if (final) width_ = 0;
  } else {
    std::cerr << line << '\n' << std::flush;
  }
}

void Progress::done(const std::string& status) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  print(status, true);
}

}  // namespace smcv::analysis
