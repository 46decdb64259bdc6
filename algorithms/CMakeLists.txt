# Pure computation: no I/O, no globals, no threads. Depends on OpenCV core/imgproc/calib3d and
# Eigen only.
add_library(handgrid_algorithms
  core/action.cpp
  geometry/camera_model.cpp
)
handgrid_target_defaults(handgrid_algorithms)
target_link_libraries(handgrid_algorithms PUBLIC opencv_core opencv_imgproc opencv_calib3d
                      opencv_video Eigen3::Eigen)
add_subdirectory(tracker)
add_subdirectory(recognition)
add_subdirectory(calibration)
