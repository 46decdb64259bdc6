#include "daemon/log/daemon_log.hpp"

#include <atomic>
#include <cstdio>

namespace handgrid::daemon {
namespace {

std::atomic<LogLevel> current_level{LogLevel::info};

}  // namespace

void set_log_level(LogLevel level) { current_level.store(level); }

LogLevel log_level() { return current_level.load(); }

std::string_view log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::error:
      return "error";
    case LogLevel::warning:
      return "warning";
    case LogLevel::info:
      return "info";
    case LogLevel::debug:
      return "debug";
  }
  return "info";
}

std::optional<LogLevel> parse_log_level(std::string_view name) {
  for (LogLevel level : {LogLevel::error, LogLevel::warning, LogLevel::info, LogLevel::debug}) {
    if (name == log_level_name(level)) return level;
  }
  return std::nullopt;
}

void log_message(LogLevel level, const std::string& text) {
  if (static_cast<int>(level) > static_cast<int>(current_level.load())) return;
  const std::string line = "handgridd: " + text + "\n";
  std::FILE* stream = level <= LogLevel::warning ? stderr : stdout;
  std::fwrite(line.data(), 1, line.size(), stream);
  std::fflush(stream);
}

}  // namespace handgrid::daemon
