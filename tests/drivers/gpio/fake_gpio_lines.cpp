#include "tests/drivers/gpio/fake_gpio_lines.hpp"

#include <chrono>

namespace handgrid::drivers {

class FakeOutputLine : public OutputLine {
 public:
  FakeOutputLine(FakeGpioLines& owner, FakeLineRecord& record) : owner_(owner), record_(record) {}
  ~FakeOutputLine() override { record_.released = true; }

  bool set_active(bool active) override {
    owner_.pass_gate();
    if (owner_.writes_fail) return false;
    record_.active = active;
    ++record_.writes;
    return true;
  }

 private:
  FakeGpioLines& owner_;
  FakeLineRecord& record_;
};

std::unique_ptr<OutputLine> FakeGpioLines::request_output(const LineSpec& spec, bool active) {
  if (refuse_offset && spec.offset == refuse_offset) {
    throw GpioError("line " + std::to_string(*refuse_offset) + " is in use by 'someone'");
  }
  auto record = std::make_unique<FakeLineRecord>();
  record->spec = spec;
  record->requested_active = active;
  record->active = active;
  lines_.push_back(std::move(record));
  return std::make_unique<FakeOutputLine>(*this, *lines_.back());
}

void FakeGpioLines::close_gate() {
  const std::lock_guard lock(gate_mutex_);
  gate_closed_ = true;
}

void FakeGpioLines::open_gate() {
  {
    const std::lock_guard lock(gate_mutex_);
    gate_closed_ = false;
  }
  gate_changed_.notify_all();
}

bool FakeGpioLines::wait_for_blocked_write() {
  std::unique_lock lock(gate_mutex_);
  return gate_changed_.wait_for(lock, std::chrono::seconds(5), [this] { return write_blocked_; });
}

void FakeGpioLines::pass_gate() {
  std::unique_lock lock(gate_mutex_);
  if (!gate_closed_) return;
  write_blocked_ = true;
  gate_changed_.notify_all();
  gate_changed_.wait(lock, [this] { return !gate_closed_; });
  write_blocked_ = false;
}

}  // namespace handgrid::drivers
