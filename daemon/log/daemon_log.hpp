// The daemon's log: one line per event, prefixed `handgridd:`, filtered by a level that the
// configuration (log.level), a reload and the console (`log level`) may change at any time.
// Errors and warnings go to standard error, the rest to standard output; under systemd both
// end up in the journal.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace handgrid::daemon {

enum class LogLevel { error, warning, info, debug };

void set_log_level(LogLevel level);
LogLevel log_level();
std::string_view log_level_name(LogLevel level);
std::optional<LogLevel> parse_log_level(std::string_view name);

// Writes `text` when `level` is at or above the current level's severity. Thread-safe: each
// line is written with one call, so lines of different threads never interleave.
void log_message(LogLevel level, const std::string& text);

}  // namespace handgrid::daemon
