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

# The libcamera back end, optional: Debian 12's libcamera (0.0.3) is older than a Pi's own.
option(HANDGRID_LIBCAMERA "Build the libcamera camera back end (libcamera-dev)" OFF)
if(HANDGRID_LIBCAMERA)
  pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET libcamera)
  target_sources(handgrid_drivers PRIVATE camera/libcamera/libcamera_camera.cpp)
  target_link_libraries(handgrid_drivers PRIVATE PkgConfig::LIBCAMERA)
  target_compile_definitions(handgrid_drivers PUBLIC HANDGRID_HAS_LIBCAMERA=1)
endif()
