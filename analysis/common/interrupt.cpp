#include "analysis/common/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace smcv::analysis {

namespace {

std::atomic<bool> flag{false};

extern "C" void on_signal(int sig) {
  flag.store(true);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);   // a second signal: the default action, at once
}

}  // namespace

void watch_interrupts() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) sigaction(sig, &sa, nullptr);
}

bool interrupted() { return flag.load(); }

}  // namespace smcv::analysis
