#pragma once
// The suite's binary (or strace around it) run as a child process with an argument vector (no shell):
// its exit code or signal and its output, for the CLI tests.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace smcv::testing {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Result {
  int code = -1;         // exit code; -1: ended by a signal
  int signal = 0;
  std::string output;    // stdout and stderr
};

enum class Stdout { kCapture, kDevFull, kClosed };

// Starts `args` with stderr (and stdout unless redirected) into `log`; the child's pid.
inline pid_t spawn(std::vector<std::string> args, const std::filesystem::path& log, Stdout out = Stdout::kCapture) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out == Stdout::kCapture) posix_spawn_file_actions_adddup2(&actions, 2, 1);
  if (out == Stdout::kDevFull) posix_spawn_file_actions_addopen(&actions, 1, "/dev/full", O_WRONLY, 0);
  if (out == Stdout::kClosed) posix_spawn_file_actions_addclose(&actions, 1);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return err == 0 ? pid : -1;
}

inline Result wait_for(pid_t pid, const std::filesystem::path& log) {
  Result r;
  if (pid < 0) return r;
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.output = read_file(log);
  return r;
}

// Runs `args` to its end.
inline Result run(std::vector<std::string> args, Stdout out = Stdout::kCapture) {
  // One log per test process: ctest runs several test programs at once.
  const std::filesystem::path log =
      std::filesystem::path(::testing::TempDir()) / ("smcv_cli_output_" + std::to_string(getpid()) + ".txt");
  return wait_for(spawn(std::move(args), log, out), log);
}

// The suite's binary with `args`.
inline std::vector<std::string> cli(std::vector<std::string> args) {
  args.insert(args.begin(), SMCV_BINARY);
  return args;
}

inline bool has(const Result& r, const std::string& word) { return r.output.find(word) != std::string::npos; }

}  // namespace smcv::testing
