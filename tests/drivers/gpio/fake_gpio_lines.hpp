// GpioLines that records what StatusLights does to each line, for host tests without a kernel.
#pragma once

#include "drivers/gpio/gpio_lines.hpp"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace handgrid::drivers {

struct FakeLineRecord {
  LineSpec spec;
  bool requested_active = false;  // the level the request asked for
  std::atomic<bool> active{false};
  std::atomic<int> writes{0};
  std::atomic<bool> released{false};
};

class FakeGpioLines : public GpioLines {
 public:
  std::unique_ptr<OutputLine> request_output(const LineSpec& spec, bool active) override;

  // The lines in request order; valid for the fake's lifetime.
  const std::vector<std::unique_ptr<FakeLineRecord>>& lines() const { return lines_; }

  // The next request of a line with this offset throws GpioError.
  std::optional<unsigned> refuse_offset;
  // While true, every write fails (the kernel refusing, e.g. an unplugged expander).
  std::atomic<bool> writes_fail{false};
  // While closed, every write blocks (a hung I2C expander); opened by open_gate().
  void close_gate();
  void open_gate();
  // Waits until a write is blocked at the closed gate; false after 5 s.
  bool wait_for_blocked_write();

 private:
  friend class FakeOutputLine;
  void pass_gate();

  std::vector<std::unique_ptr<FakeLineRecord>> lines_;
  std::mutex gate_mutex_;
  std::condition_variable gate_changed_;
  bool gate_closed_ = false;
  bool write_blocked_ = false;
};

}  // namespace handgrid::drivers
