// Where the programs find their data: beside themselves, so that the build tree
// (<build>/bin, <build>/share/handgrid) and an installed prefix (P/bin, P/share/handgrid,
// P/etc/handgrid) work the same without configuration.
#pragma once

#include <filesystem>

namespace handgrid {

std::filesystem::path executable_dir();
// <prefix>/share/handgrid
std::filesystem::path share_dir();
// <prefix>/etc/handgrid, or /etc/handgrid for the /usr prefix (Debian's layout)
std::filesystem::path config_dir();

}  // namespace handgrid
