#pragma once
// Progress of long work on stderr. On a terminal: one status line redrawn in place (at most five
// times a second). Otherwise (a CI log, a file): a plain line every `period_s` seconds, so logs stay
// readable. `done` always prints and ends the line. Disabled (prints nothing) when `enabled` is false
// (--quiet). Thread-safe: updates from worker threads are serialized.
#include <chrono>
#include <mutex>
#include <string>

namespace smcv::analysis {

class Progress {
 public:
  explicit Progress(bool enabled, double period_s = 5);
  Progress(bool enabled, bool terminal, double period_s);   // for tests: the terminal decision given
  // `status` is built only when a line is due: pass a callable returning the text.
  template <class Text>
  void update(const Text& status) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!due()) return;
    print(status(), false);
  }
  void done(const std::string& status);
  bool terminal() const { return terminal_; }

 private:
  bool due();
  void print(const std::string& line, bool final);
  bool enabled_, terminal_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point last_{};
  std::size_t width_ = 0;   // of the line on the terminal, to blank a longer previous one
  std::mutex mutex_;
};

}  // namespace smcv::analysis
