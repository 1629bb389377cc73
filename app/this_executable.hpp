#pragma once
// The running vesph binary's own path (Linux: /proc/self/exe), for what is found beside it
// (an installation's figure scripts) or handed on (the Slurm scripts, the figure scripts'
// --vesph); nothing when it cannot be read.
#include <filesystem>
#include <optional>
#include <system_error>

namespace vesph::cli {

inline std::optional<std::filesystem::path> this_executable() {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  return self;
}

}  // namespace vesph::cli
