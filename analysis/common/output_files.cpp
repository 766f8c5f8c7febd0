#include "analysis/common/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <system_error>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::string& doing, int err) {
  throw core::InvalidParameter(fmt::format("{} {}: {}: {}", what, path.string(), doing,
                                           err ? std::strerror(err) : "unknown error"));
}

// Writes all of `text` to `fd`; false (errno set) when a write fails.
bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

void sync_directory(const fs::path& dir, const std::string& what) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(what, dir, "cannot open the directory to sync it", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL) fail(what, dir, "cannot sync the directory", err);
}

}  // namespace

void make_output_dir(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw core::InvalidParameter(fmt::format("{} {}: cannot create the directory: {}", what, dir.string(),
                                             ec ? ec.message() : std::string("not a directory")));
}

void refuse_symlink(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec)))
    throw core::InvalidParameter(fmt::format("{} {}: is a symbolic link: outputs are never written through one "
                                             "(remove it or choose another path)", what, path.string()));
}

void write_text(const fs::path& path, const std::string& text, const std::string& what) {
  refuse_symlink(path, what);
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))   // a device or a pipe is never renamed over
    throw core::InvalidParameter(fmt::format("{} {}: not a regular file (for standard output use -)", what, path.string()));
  static std::atomic<unsigned> counter{0};
  const fs::path dir = path.parent_path();
  const fs::path tmp = dir / fmt::format(".{}.tmp.{}.{}", path.filename().string(), ::getpid(), counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail(what, path, "cannot write", errno);
  bool ok = write_all(fd, text) && ::fsync(fd) == 0;
  int err = ok ? 0 : errno;
  if (::close(fd) != 0 && ok) ok = false, err = errno;
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) ok = false, err = errno;
  if (!ok) {
    ::unlink(tmp.c_str());
    fail(what, path, "writing failed", err);
  }
  sync_directory(dir, what);
}

void write_stdout(const std::string& text) {
  std::cout << text;
  std::cout.flush();
  if (!std::cout.good() || std::fflush(stdout) != 0)
    throw core::InvalidParameter(fmt::format("standard output: writing failed: {}",
                                             errno ? std::strerror(errno) : "stream error"));
}

AppendFile::AppendFile(const fs::path& path, const std::string& what, std::chrono::milliseconds sync_period)
    : path_(path), what_(what), period_(sync_period) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    if (errno == ELOOP) refuse_symlink(path, what);
    fail(what, path, "cannot write", errno);
  }
}

AppendFile::~AppendFile() {
  if (fd_ < 0) return;
  ::fdatasync(fd_);   // a failure here is not reported: the store's atomic rewrite follows (or a resume redoes it)
  ::close(fd_);
}

void AppendFile::append(const std::string& text) {
  if (!write_all(fd_, text)) fail(what_, path_, "writing failed", errno);
  const auto now = std::chrono::steady_clock::now();
  if (now - synced_ < period_) return;
  if (::fdatasync(fd_) != 0) fail(what_, path_, "syncing failed", errno);
  synced_ = now;
}

}  // namespace smcv::analysis
