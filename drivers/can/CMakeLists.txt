# The CAN output: config/handgrid.dbc's frames over SocketCAN (docs/can.md).
add_library(handgrid_can
  can_frame_codec.cpp
  can_output.cpp
  can_output_config.cpp
  can_transmit_queue.cpp
  socketcan_bus.cpp
)
handgrid_target_defaults(handgrid_can)
target_link_libraries(handgrid_can PUBLIC Threads::Threads)
