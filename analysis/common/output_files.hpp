#pragma once
// Every file the suite writes is checked and whole: a file is written to a temporary beside it,
// synced and renamed over its name (a reader, or a run killed at any instant, sees the old file or
// the new one, never a part), nothing is written through a symlink, and a path that cannot be
// created or written is bad input (core::InvalidParameter, exit 2) naming the path and the system's
// reason, never a silent exit 0.
#include <chrono>
#include <filesystem>
#include <string>

namespace smcv::analysis {

// The directory (and its parents), or an InvalidParameter naming `what` (the option), the path and why.
void make_output_dir(const std::filesystem::path& dir, const std::string& what);

// `text` into `path` atomically: a temporary file in the same directory (created exclusively),
// written, fsync'ed, renamed over `path`, the directory fsync'ed. A symlink at `path` is refused;
// on any failure the temporary is removed and InvalidParameter names `what`, the path and why.
void write_text(const std::filesystem::path& path, const std::string& text, const std::string& what);

// `text` to standard output, checked: a full or closed stdout is an InvalidParameter naming it.
void write_stdout(const std::string& text);

// An append-only file (a campaign's runs.jsonl): opened without following a symlink, created if
// missing. Every append is written whole before it returns (a killed process loses none of it) and
// fdatasync'ed when `sync_period` has passed since the last sync (a machine that fails loses at most
// that much); the destructor syncs what is left.
class AppendFile {
 public:
  AppendFile(const std::filesystem::path& path, const std::string& what,
             std::chrono::milliseconds sync_period = std::chrono::milliseconds(100));
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();
  void append(const std::string& text);

 private:
  std::filesystem::path path_;
  std::string what_;
  int fd_ = -1;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point synced_{};
};

// Throws InvalidParameter naming `what` and the path when `path` is a symlink (outputs are never
// written through one, so a link planted in --out cannot send them elsewhere).
void refuse_symlink(const std::filesystem::path& path, const std::string& what);

}  // namespace smcv::analysis
