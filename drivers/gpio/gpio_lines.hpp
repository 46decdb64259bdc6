// Output lines as the status lights need them: request a line by chip and offset or by name,
// drive it active or inactive. The libgpiod back end (gpiod_lines.hpp) is the real one; tests
// put a recording fake behind the same interface.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace handgrid::drivers {

// Where one line is. `chip` is a character device path (/dev/gpiochip0), a chip name
// (gpiochip0), a chip label (pinctrl-bcm2711) or a chip number (0). With `line_name` set the line
// is found by name, on `chip` when given, else on every chip; otherwise `offset` on `chip` (empty:
// gpiochip0).
struct LineSpec {
  std::string chip{};
  std::optional<unsigned> offset{};
  std::string line_name{};
  bool active_low = false;  // the kernel inverts: active drives the pin low
};

// "gpiochip0 line 17", "line light-fault", "pinctrl-rp1 line 22 (active-low)", for messages.
std::string describe(const LineSpec& spec);

// A requested line or a failure to request one, with what a field engineer should check.
class GpioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputLine {
 public:
  virtual ~OutputLine() = default;
  // Logical level: true lights the lamp whatever the line's polarity. False when the kernel
  // refused (the chip went away, e.g. an unplugged USB expander).
  virtual bool set_active(bool active) = 0;
};

class GpioLines {
 public:
  virtual ~GpioLines() = default;
  // Requests the line as an output already at `active`, so it never shows another level in
  // between. The line is released when the returned object is destroyed. Throws GpioError.
  virtual std::unique_ptr<OutputLine> request_output(const LineSpec& spec, bool active) = 0;
};

}  // namespace handgrid::drivers
