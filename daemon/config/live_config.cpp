#include "daemon/config/live_config.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace handgrid::daemon {

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string() + " (check it exists)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

LiveConfig::LiveConfig(DaemonConfig started, std::function<void(const DaemonConfig&)> apply_live,
                       std::function<void(bool)> on_rejected)
    : started_(std::move(started)),
      apply_live_(std::move(apply_live)),
      on_rejected_(std::move(on_rejected)),
      applied_(std::make_shared<const DaemonConfig>(started_)) {
  if (apply_live_) apply_live_(*applied_);
}

std::shared_ptr<const DaemonConfig> LiveConfig::applied() const {
  std::lock_guard lock(mutex_);
  return applied_;
}

bool LiveConfig::rejected() const {
  std::lock_guard lock(mutex_);
  return rejected_;
}

std::string LiveConfig::last_outcome() const {
  std::lock_guard lock(mutex_);
  return last_outcome_;
}

std::string LiveConfig::accept_locked(DaemonConfig next, const std::string& how) {
  std::string live, restart;
  for (const auto& [key, change] : changed_keys(*applied_, next)) {
    std::string& list = change == KeyChange::live ? live : restart;
    list += (list.empty() ? "" : ", ") + key;
  }
  // A key set back to its started value no longer waits for a restart.
  std::string waiting;
  for (const auto& [key, change] : changed_keys(started_, next)) {
    if (change == KeyChange::restart) waiting += (waiting.empty() ? "" : ", ") + key;
  }
  applied_ = std::make_shared<const DaemonConfig>(std::move(next));
  if (apply_live_) apply_live_(*applied_);
  if (rejected_ && on_rejected_) on_rejected_(false);
  rejected_ = false;
  std::string outcome = how + " accepted";
  if (live.empty() && restart.empty()) outcome += ", nothing changed";
  if (!live.empty()) outcome += "; applied now: " + live;
  if (!waiting.empty()) outcome += "; needs a restart to take effect: " + waiting;
  last_outcome_ = outcome;
  return outcome;
}

std::string LiveConfig::reload_from_file() {
  std::lock_guard lock(mutex_);
  if (started_.source.empty()) {
    last_outcome_ = "reload: nothing to reload, running on the embedded default (no file)";
    return last_outcome_;
  }
  try {
    DaemonConfig next = load_config(started_.source);
    const bool dropped_unsaved = unsaved_text_.has_value();
    unsaved_text_.reset();
    return accept_locked(std::move(next), "reload of " + started_.source.string()) +
           (dropped_unsaved ? " (the console's unsaved `config set` changes were replaced)" : "");
  } catch (const ConfigError& e) {
    rejected_ = true;
    if (on_rejected_) on_rejected_(true);
    std::string problems = e.what();
    for (auto& c : problems) {
      if (c == '\n') c = ';';
    }
    last_outcome_ = "reload of " + started_.source.string() +
                    " rejected, still running on the previous configuration: " + problems;
    return last_outcome_;
  }
}

std::string LiveConfig::accept_unsaved(DaemonConfig next, std::string yaml_text) {
  std::lock_guard lock(mutex_);
  unsaved_text_ = std::move(yaml_text);
  return accept_locked(std::move(next), "config set") +
         (started_.source.empty() ? "" : " (not saved: `config save` writes it)");
}

std::string LiveConfig::editable_text() const {
  std::lock_guard lock(mutex_);
  if (unsaved_text_) return *unsaved_text_;
  return started_.source.empty() ? embedded_default_yaml() : read_text_file(started_.source);
}

std::string LiveConfig::save() {
  std::lock_guard lock(mutex_);
  const std::filesystem::path& file = started_.source;
  if (file.empty()) {
    throw std::runtime_error(
        "no file to save to: the daemon runs on the embedded default (start "
        "it with --config FILE)");
  }
  if (!unsaved_text_) return "nothing to save: no `config set` since the last save or reload";
  parse_config(*unsaved_text_, file);  // throws ConfigError: nothing is written
  const std::filesystem::path temp = file.string() + ".new";
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot write " + temp.string() + ": " +
                             std::error_code(errno, std::generic_category()).message() +
                             " (the folder must be writable by the daemon's user)");
  }
  const std::string& text = *unsaved_text_;
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  const bool complete = written == text.size() && ::fsync(fd) == 0;
  ::close(fd);
  if (!complete) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot write " + temp.string() + " (is the disk full?)");
  }
  std::error_code error;
  std::filesystem::copy_file(file, file.string() + ".bak",
                             std::filesystem::copy_options::overwrite_existing, error);
  if (error) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot keep the previous file as " + file.string() +
                             ".bak: " + error.message());
  }
  std::filesystem::rename(temp, file, error);
  if (error) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot replace " + file.string() + ": " + error.message());
  }
  unsaved_text_.reset();
  last_outcome_ =
      "saved to " + file.string() + " (previous file kept as " + file.string() + ".bak)";
  return last_outcome_;
}

}  // namespace handgrid::daemon
