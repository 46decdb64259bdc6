// What the two libgpiod back ends say when a line cannot be had: the same words for both
// versions, each naming the chip or line and what a field engineer should check.
#pragma once

#include "drivers/gpio/gpio_lines.hpp"

#include <string>

namespace handgrid::drivers::gpiod_messages {

std::string no_chip(const std::string& chip, int error_number);
std::string no_line_named(const LineSpec& spec);
std::string offset_beyond_chip(const std::string& chip, unsigned offset, std::size_t num_lines);
std::string request_refused(const LineSpec& spec, const std::string& chip_name, unsigned offset,
                            int error_number, const std::string& current_user);

}  // namespace handgrid::drivers::gpiod_messages
