#include "analysis/cli/scenario_dir.hpp"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;

std::string builtin_scenario_dir(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) {
    if (!fs::is_directory(explicit_dir))
      throw core::InvalidParameter(fmt::format("--scenarios '{}': not a directory", explicit_dir));
    return explicit_dir;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw core::InvalidParameter(fmt::format("cannot locate the executable ({}): pass --scenarios DIR", ec.message()));
  const fs::path installed = exe.parent_path().parent_path() / "share" / "smcverify" / "scenarios";
  const fs::path build_tree = exe.parent_path() / "share" / "smcverify" / "scenarios";
  for (const auto& dir : {installed, build_tree})
    if (fs::is_directory(dir)) return dir.string();
  throw core::InvalidParameter(fmt::format("built-in scenarios not found in {} or {}: pass --scenarios DIR",
                                           installed.string(), build_tree.string()));
}

}  // namespace smcv::analysis
