#pragma once
// Every file the suite writes is checked: a path that cannot be created or written is bad input
// (core::InvalidParameter, exit 2) naming the path and the system's reason, never a silent exit 0.
#include <filesystem>
#include <fstream>
#include <string>

namespace smcv::analysis {

// The directory (and its parents), or an InvalidParameter naming `what` (the option), the path and why.
void make_output_dir(const std::filesystem::path& dir, const std::string& what);

// A file opened for writing, or an InvalidParameter naming `what`, the path and why.
std::ofstream open_output(const std::filesystem::path& path, const std::string& what,
                          std::ios::openmode mode = std::ios::out | std::ios::trunc);

// Flushes `f` and throws the same way if any write failed (a full disk, a closed pipe).
void finish_output(std::ofstream& f, const std::filesystem::path& path, const std::string& what);

// `text` into `path`, checked.
void write_text(const std::filesystem::path& path, const std::string& text, const std::string& what);

}  // namespace smcv::analysis
