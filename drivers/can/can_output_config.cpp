// Validation of the CAN output's configuration and its SocketCAN construction.
#include "drivers/can/can_output_config.hpp"

#include "drivers/can/socketcan_bus.hpp"

#include <net/if.h>

#include <cstdio>
#include <stdexcept>

namespace handgrid::drivers {

std::string validate(const CanOutputConfig& config) {
  if (config.interface.empty() || config.interface.size() >= IFNAMSIZ) {
    return "can.interface must be a network interface name of 1 to " +
           std::to_string(IFNAMSIZ - 1) + " characters, e.g. can0";
  }
  if (config.id_base > kHighestCanIdBase) {
    char text[64];
    std::snprintf(text, sizeof text, "0x%X (%u)", kHighestCanIdBase, kHighestCanIdBase);
    return "can.id_base must be at most " + std::string(text) +
           ", so that id_base + 0x13 is still an 11-bit identifier";
  }
  return {};
}

std::unique_ptr<CanOutput> make_can_output(const CanOutputConfig& config,
                                           ControllerCommandSink& sink) {
  if (const std::string problem = validate(config); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  return std::make_unique<CanOutput>(
      config.id_base, std::make_unique<SocketCanBus>(config.interface, config.id_base, config.fd),
      sink);
}

}  // namespace handgrid::drivers
