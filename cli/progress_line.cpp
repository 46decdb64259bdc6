// Progress on stderr, so that a command's standard output stays clean for data.
#include "cli/progress_line.hpp"

#include <unistd.h>
#include <cstdio>

namespace handgrid::cli {

ProgressLine::ProgressLine(std::string task, long long total)
    : task_(std::move(task)),
      total_(total > 0 ? total : 1),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressLine::update(long long done) {
  const auto now = std::chrono::steady_clock::now();
  const int decile = static_cast<int>(10 * done / total_);
  const bool due =
      terminal_ ? now - last_print_ > std::chrono::milliseconds(200) : decile != last_decile_;
  if (!due) return;
  last_print_ = now;
  last_decile_ = decile;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double eta_s = done > 0 ? elapsed_s * static_cast<double>(total_ - done) / done : 0;
  std::fprintf(stderr, "%s%s: %lld/%lld (%3d%%), %.0f s elapsed, about %.0f s left%s",
               terminal_ ? "\r" : "", task_.c_str(), done, total_,
               static_cast<int>(100 * done / total_), elapsed_s, eta_s, terminal_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressLine::finish() {
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: %lld/%lld done in %.1f s%s\n", terminal_ ? "\r" : "", task_.c_str(),
               total_, total_, elapsed_s, terminal_ ? "                    " : "");
}

}  // namespace handgrid::cli
