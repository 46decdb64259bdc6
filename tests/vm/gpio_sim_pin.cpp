#include "tests/vm/gpio_sim_pin.hpp"

#include <fstream>

namespace handgrid::vm {

GpioSimPin::GpioSimPin(const std::string& chip_name, unsigned offset)
    : dir_("/sys/bus/gpio/devices/" + chip_name + "/sim_gpio" + std::to_string(offset)) {}

int GpioSimPin::value() const {
  std::ifstream in(dir_ + "/value");
  int v = -1;
  in >> v;
  return in ? v : -1;
}

bool GpioSimPin::set_pull(const std::string& pull) const {
  std::ofstream out(dir_ + "/pull");
  out << pull;
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace handgrid::vm
