// What the daemon's configuration says about the CAN output, and the one place that turns it
// into a running CanOutput on SocketCAN.
#pragma once

#include "drivers/can/can_frame_codec.hpp"
#include "drivers/can/can_output.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace handgrid::drivers {

struct CanOutputConfig {
  bool enabled = false;
  std::string interface = "can0";
  std::uint32_t id_base = kDefaultCanIdBase;
  bool fd = false;  // send CAN FD frames (same identifiers and payloads) on an FD interface
};

// Empty when the configuration is usable; otherwise what is wrong, naming the key.
std::string validate(const CanOutputConfig& config);

// A CanOutput on the configured SocketCAN interface, not yet started. A missing or down
// interface is not an error here: the output reports it and opens the interface when it
// appears. Throws std::invalid_argument for a configuration validate() rejects.
std::unique_ptr<CanOutput> make_can_output(const CanOutputConfig& config,
                                           ControllerCommandSink& sink);

}  // namespace handgrid::drivers
