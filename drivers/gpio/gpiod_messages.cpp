#include "drivers/gpio/gpiod_messages.hpp"

#include <cerrno>
#include <cstring>

namespace handgrid::drivers::gpiod_messages {

std::string no_chip(const std::string& chip, int error_number) {
  return "cannot open the GPIO chip '" + chip + "' (" + std::strerror(error_number) +
         "): `gpiodetect` lists the chips by name and label; check the board file's chip, "
         "and that handgridd may open /dev/gpiochip* (group gpio or a udev rule)";
}

std::string no_line_named(const LineSpec& spec) {
  const std::string where = spec.chip.empty() ? "on any GPIO chip" : "on chip '" + spec.chip + "'";
  return "no line named '" + spec.line_name + "' " + where +
         ": `gpioinfo` lists the line names; check the light's line name, or give a chip and "
         "offset";
}

std::string offset_beyond_chip(const std::string& chip, unsigned offset, std::size_t num_lines) {
  return "the GPIO chip '" + chip + "' has " + std::to_string(num_lines) + " lines, offset " +
         std::to_string(offset) + " is beyond them: check the light's offset in the board file";
}

std::string request_refused(const LineSpec& spec, const std::string& chip_name, unsigned offset,
                            int error_number, const std::string& current_user) {
  std::string text = "cannot drive " + describe(spec) + " (" + chip_name + " offset " +
                     std::to_string(offset) + "): " + std::strerror(error_number);
  if (error_number == EBUSY) {
    text += current_user.empty() ? "; the line is in use by the kernel or another program"
                                 : "; the line is in use by '" + current_user + "'";
    text += " (`gpioinfo` shows the users): free it or wire the light to another line";
  }
  return text;
}

}  // namespace handgrid::drivers::gpiod_messages
