#pragma once
// SIGINT and SIGTERM during long work: the first one sets a flag that the work polls at its step
// boundaries (it then stops, writes what it has proved and exits kInterruptedExit); a second one ends
// the process at once (the default action).
namespace smcv::analysis {

// The exit code of work stopped by SIGINT / SIGTERM after writing its partial result (README, "Exit codes").
inline constexpr int kInterruptedExit = 4;

// Installs the handlers (idempotent).
void watch_interrupts();
// Whether a SIGINT or SIGTERM arrived since watch_interrupts().
bool interrupted();

}  // namespace smcv::analysis
