// GpioLines on libgpiod 1.x (Debian 12): a line belongs to an open chip, which the OutputLine
// keeps open for as long as it holds the line.
#include "drivers/gpio/gpiod_lines.hpp"
#include "drivers/gpio/gpiod_messages.hpp"

#include <gpiod.h>

#include <cerrno>
#include <utility>

namespace handgrid::drivers {
namespace {

struct ChipCloser {
  void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
using Chip = std::unique_ptr<gpiod_chip, ChipCloser>;

class GpiodV1Line : public OutputLine {
 public:
  GpiodV1Line(Chip chip, gpiod_line* line) : chip_(std::move(chip)), line_(line) {}
  ~GpiodV1Line() override { gpiod_line_release(line_); }

  bool set_active(bool active) override { return gpiod_line_set_value(line_, active ? 1 : 0) == 0; }

 private:
  Chip chip_;
  gpiod_line* line_;
};

// The chip the spec names; gpiod_chip_open_lookup takes a path, a name or a label.
Chip open_chip(const LineSpec& spec) {
  const std::string wanted = spec.chip.empty() ? "gpiochip0" : spec.chip;
  errno = 0;
  Chip chip(gpiod_chip_open_lookup(wanted.c_str()));
  if (!chip) throw GpioError(gpiod_messages::no_chip(wanted, errno ? errno : ENODEV));
  return chip;
}

// The chip and line the spec names, the chip open.
std::pair<Chip, gpiod_line*> find_line(const LineSpec& spec) {
  if (!spec.line_name.empty() && spec.chip.empty()) {
    gpiod_line* line = gpiod_line_find(spec.line_name.c_str());
    if (!line) throw GpioError(gpiod_messages::no_line_named(spec));
    return {Chip(gpiod_line_get_chip(line)), line};
  }
  Chip chip = open_chip(spec);
  if (!spec.line_name.empty()) {
    gpiod_line* line = gpiod_chip_find_line(chip.get(), spec.line_name.c_str());
    if (!line) throw GpioError(gpiod_messages::no_line_named(spec));
    return {std::move(chip), line};
  }
  const unsigned offset = spec.offset.value_or(0);
  if (offset >= gpiod_chip_num_lines(chip.get())) {
    throw GpioError(gpiod_messages::offset_beyond_chip(gpiod_chip_name(chip.get()), offset,
                                                       gpiod_chip_num_lines(chip.get())));
  }
  gpiod_line* line = gpiod_chip_get_line(chip.get(), offset);
  if (!line) throw GpioError(gpiod_messages::no_chip(gpiod_chip_name(chip.get()), errno));
  return {std::move(chip), line};
}

class GpiodV1Lines : public GpioLines {
 public:
  explicit GpiodV1Lines(std::string consumer) : consumer_(std::move(consumer)) {}

  std::unique_ptr<OutputLine> request_output(const LineSpec& spec, bool active) override {
    auto [chip, line] = find_line(spec);
    gpiod_line_request_config request{};
    request.consumer = consumer_.c_str();
    request.request_type = GPIOD_LINE_REQUEST_DIRECTION_OUTPUT;
    request.flags = spec.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    // The default value is logical: the kernel applies active-low to it as to later writes.
    if (gpiod_line_request(line, &request, active ? 1 : 0) != 0) {
      const int error_number = errno;
      const char* user = gpiod_line_consumer(line);
      throw GpioError(gpiod_messages::request_refused(spec, gpiod_chip_name(chip.get()),
                                                      gpiod_line_offset(line), error_number,
                                                      user ? user : ""));
    }
    return std::make_unique<GpiodV1Line>(std::move(chip), line);
  }

 private:
  std::string consumer_;
};

}  // namespace

std::unique_ptr<GpioLines> make_gpiod_lines(const std::string& consumer) {
  return std::make_unique<GpiodV1Lines>(consumer);
}

}  // namespace handgrid::drivers
