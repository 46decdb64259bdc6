# Device drivers behind one small interface per kind of device. camera/: the Camera interface,
# frame pairing, and the replay, V4L2 and (optional) libcamera back ends; mjpeg/ decodes the
# cameras' Motion-JPEG with libjpeg-turbo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBJPEG REQUIRED IMPORTED_TARGET libjpeg)

add_library(handgrid_drivers
  camera/camera_state.cpp
  camera/frame_pairer.cpp
  camera/replay/replay_camera.cpp
  camera/mjpeg/mjpeg_decoder.cpp
  camera/v4l2/capture_mode.cpp
  camera/v4l2/control_lock.cpp
  camera/v4l2/v4l2_camera.cpp
  camera/v4l2/v4l2_device.cpp
  camera/v4l2/v4l2_listing.cpp
)
handgrid_target_defaults(handgrid_drivers)
target_link_libraries(handgrid_drivers PUBLIC handgrid_formats opencv_core Threads::Threads
                      PRIVATE opencv_imgproc PkgConfig::LIBJPEG)

# The libcamera back end, built whenever pkg-config finds libcamera (-DHANDGRID_LIBCAMERA=OFF
# leaves it out): Debian 12's libcamera (0.0.3) is older than a Pi's own.
pkg_check_modules(LIBCAMERA QUIET IMPORTED_TARGET libcamera)
option(HANDGRID_LIBCAMERA "Build the libcamera camera back end (libcamera-dev)" ${LIBCAMERA_FOUND})
if(HANDGRID_LIBCAMERA)
  pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET libcamera)
  target_sources(handgrid_drivers PRIVATE camera/libcamera/libcamera_camera.cpp)
  target_link_libraries(handgrid_drivers PRIVATE PkgConfig::LIBCAMERA)
  target_compile_definitions(handgrid_drivers PUBLIC HANDGRID_HAS_LIBCAMERA=1)
endif()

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
