// The configuration while the daemon runs: the one it started with, the latest accepted one
// (SIGHUP or the console's `config set`), and what became of the last reload. A new
// configuration is validated before it gets here; accepted, its live keys are handed to the
// parts that use them at once, and the keys that need a restart are named. Thread-safe: SIGHUP
// is handled on the main thread, `config set` on the console's.
#pragma once

#include "daemon/config/daemon_config.hpp"

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace handgrid::daemon {

class LiveConfig {
 public:
  // apply_live: hands the live keys' values to their users; called with the started
  // configuration at once and with every accepted one. on_rejected: the status bit.
  LiveConfig(DaemonConfig started, std::function<void(const DaemonConfig&)> apply_live,
             std::function<void(bool rejected)> on_rejected);

  const DaemonConfig& started() const { return started_; }
  std::shared_ptr<const DaemonConfig> applied() const;

  // SIGHUP: reads and validates the started file again. Returns the message to log.
  std::string reload_from_file();
  // `config set`: a validated configuration whose text is not saved yet.
  std::string accept_unsaved(DaemonConfig next, std::string yaml_text);
  // The YAML text `config set` edits: the unsaved text, else the file's (empty for none).
  std::string editable_text() const;
  // `config save`: writes the unsaved text to the file (temp file + rename, the previous file
  // kept as FILE.bak). Throws std::runtime_error naming the file and what to check.
  std::string save();

  bool rejected() const;
  std::string last_outcome() const;  // one line: what the last reload or set did

 private:
  std::string accept_locked(DaemonConfig next, const std::string& how);

  const DaemonConfig started_;
  std::function<void(const DaemonConfig&)> apply_live_;
  std::function<void(bool)> on_rejected_;
  mutable std::mutex mutex_;
  std::shared_ptr<const DaemonConfig> applied_;
  std::optional<std::string> unsaved_text_;
  bool rejected_ = false;
  std::string last_outcome_ = "running on the configuration it started with";
};

// Reads a whole file; throws std::runtime_error naming it when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

}  // namespace handgrid::daemon
