#include "drivers/gpio/status_lights.hpp"

#include <chrono>

namespace handgrid::drivers {

StatusLights::StatusLights(GpioLines& lines, const StatusLightsConfig& config) : config_(config) {
  const auto problems = config_problems(config_);
  if (!problems.empty()) {
    std::string text = "status lights: the configuration is not usable:";
    for (const auto& problem : problems) text += "\n  " + problem;
    throw GpioError(text);
  }
  for (const auto& lamp : used_lamps(config_)) {
    try {
      lamps_.push_back({lines.request_output(*lamp.line, false), lamp.level, false});
    } catch (const GpioError& e) {
      throw GpioError("status light " + lamp.colour + ": " + e.what());
    }
  }
}

StatusLights::~StatusLights() { stop(); }

void StatusLights::start() {
  if (thread_.joinable()) return;
  {
    const std::lock_guard lock(stop_mutex_);
    stop_requested_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void StatusLights::publish(const ApplianceState& state) noexcept {
  published_.store(pattern_for(state), std::memory_order_relaxed);
}

void StatusLights::stop() {
  {
    const std::lock_guard lock(stop_mutex_);
    stop_requested_ = true;
  }
  stop_signal_.notify_all();
  if (thread_.joinable()) thread_.join();
  drive(LampLevels{}, true);
}

void StatusLights::run() {
  using Clock = std::chrono::steady_clock;
  const auto tick = std::chrono::milliseconds(config_.tick_ms);
  LightPattern shown = published_.load(std::memory_order_relaxed);
  auto pattern_start = Clock::now();
  auto next_tick = pattern_start;
  std::unique_lock lock(stop_mutex_);
  while (!stop_requested_) {
    lock.unlock();
    const auto now = Clock::now();
    const LightPattern wanted = published_.load(std::memory_order_relaxed);
    if (wanted != shown) {
      shown = wanted;
      pattern_start = now;
    }
    const auto since_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(now - pattern_start).count();
    drive(lamp_levels(config_.kind, shown, since_ms, config_.blink), false);
    // A late tick (a loaded machine) is not caught up with a burst; the pattern follows the clock.
    next_tick += tick;
    if (next_tick < now) next_tick = now + tick;
    lock.lock();
    stop_signal_.wait_until(lock, next_tick, [this] { return stop_requested_; });
  }
}

void StatusLights::drive(const LampLevels& levels, bool force) {
  for (auto& lamp : lamps_) {
    const bool active = levels.*lamp.level;
    if (!force && active == lamp.written) continue;
    if (lamp.line->set_active(active)) {
      lamp.written = active;
    } else {
      write_failures_.fetch_add(1);
    }
  }
}

}  // namespace handgrid::drivers
