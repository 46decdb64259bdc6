# Device drivers behind one small interface per kind of device. camera/: the Camera interface,
# frame pairing and the replay back end (the V4L2 and libcamera back ends join it).
add_library(handgrid_drivers
  camera/frame_pairer.cpp
  camera/replay/replay_camera.cpp
)
handgrid_target_defaults(handgrid_drivers)
target_link_libraries(handgrid_drivers PUBLIC handgrid_formats opencv_core Threads::Threads)

# gpio/: the status lights (handgrid_drivers_gpio).
add_subdirectory(gpio)
# can/: the CAN output (config/handgrid.dbc over SocketCAN).
add_subdirectory(can)
# modbus/: the register map and the Modbus TCP and RTU server on libmodbus (docs/modbus.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_library(handgrid_drivers_modbus
  modbus/client_allowlist.cpp
  modbus/modbus_server.cpp
  modbus/register_map.cpp
  modbus/request_check.cpp
  modbus/request_handler.cpp
  modbus/rtu_endpoint.cpp
  modbus/served_state.cpp
  modbus/tcp_endpoint.cpp
)
handgrid_target_defaults(handgrid_drivers_modbus)
target_link_libraries(handgrid_drivers_modbus PUBLIC PkgConfig::LIBMODBUS
                      Threads::Threads)
