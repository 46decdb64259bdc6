// GpioLines on the kernel's GPIO character device through libgpiod. One of two sources is built,
// chosen by CMake from libgpiod's pkg-config version: gpiod_lines_v1.cpp (1.6, Debian 12) or
// gpiod_lines_v2.cpp (2.x, Debian 13); their APIs are incompatible.
#pragma once

#include "drivers/gpio/gpio_lines.hpp"

#include <memory>
#include <string>

namespace handgrid::drivers {

// Lines requested with `consumer` as their user, as gpioinfo shows it.
std::unique_ptr<GpioLines> make_gpiod_lines(const std::string& consumer = "handgridd");

}  // namespace handgrid::drivers
