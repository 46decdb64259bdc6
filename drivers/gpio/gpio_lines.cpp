#include "drivers/gpio/gpio_lines.hpp"

namespace handgrid::drivers {

std::string describe(const LineSpec& spec) {
  std::string text;
  if (!spec.line_name.empty()) {
    text = spec.chip.empty() ? "line " + spec.line_name : spec.chip + " line " + spec.line_name;
  } else {
    text = (spec.chip.empty() ? std::string("gpiochip0") : spec.chip) + " line " +
           (spec.offset ? std::to_string(*spec.offset) : std::string("(no offset)"));
  }
  return spec.active_low ? text + " (active-low)" : text;
}

}  // namespace handgrid::drivers
