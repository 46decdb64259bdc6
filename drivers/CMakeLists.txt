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
