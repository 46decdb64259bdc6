// Resolves the installation prefix from /proc/self/exe.
#include "base/install_paths.hpp"

#include <system_error>

namespace handgrid {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::filesystem::current_path();
  return exe.parent_path();
}

std::filesystem::path share_dir() { return executable_dir().parent_path() / "share" / "handgrid"; }

std::filesystem::path config_dir() {
  const auto prefix = executable_dir().parent_path();
  if (prefix == "/usr") return "/etc/handgrid";
  return prefix / "etc" / "handgrid";
}

}  // namespace handgrid
