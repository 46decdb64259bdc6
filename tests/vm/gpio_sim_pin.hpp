// The far side of a gpio-sim line, as the outside world sees it: the level a lamp would get from
// an output, and the pull a button would put on an input. gpio-sim shows both in sysfs.
#pragma once

#include <string>

namespace handgrid::vm {

class GpioSimPin {
 public:
  // chip_name is the character device's name, e.g. "gpiochip0".
  GpioSimPin(const std::string& chip_name, unsigned offset);

  // 0 or 1; -1 when the sysfs attribute cannot be read.
  int value() const;
  // "pull-up" or "pull-down"; false when the attribute cannot be written.
  bool set_pull(const std::string& pull) const;

 private:
  std::string dir_;
};

}  // namespace handgrid::vm
