#include "analysis/common/output_files.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::analysis {

void make_output_dir(const std::filesystem::path& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw core::InvalidParameter(fmt::format("{} {}: cannot create the directory: {}", what, dir.string(),
                                             ec ? ec.message() : std::string("not a directory")));
}

std::ofstream open_output(const std::filesystem::path& path, const std::string& what, std::ios::openmode mode) {
  errno = 0;
  std::ofstream f(path, mode);
  if (!f.is_open())
    throw core::InvalidParameter(fmt::format("{} {}: cannot write: {}", what, path.string(),
                                             errno ? std::strerror(errno) : "cannot open the file"));
  return f;
}

void finish_output(std::ofstream& f, const std::filesystem::path& path, const std::string& what) {
  f.flush();
  if (!f.good())
    throw core::InvalidParameter(fmt::format("{} {}: writing failed: {}", what, path.string(),
                                             errno ? std::strerror(errno) : "stream error"));
}

void write_text(const std::filesystem::path& path, const std::string& text, const std::string& what) {
  std::ofstream f = open_output(path, what);
  f << text;
  finish_output(f, path, what);
}

}  // namespace smcv::analysis
