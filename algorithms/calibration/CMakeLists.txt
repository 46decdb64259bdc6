# Camera calibration after mounting: board detection (chessboard, ChArUco with OpenCV's aruco
# module from libopencv-contrib-dev), view selection, intrinsic fit and verdict,
# extrinsics in the desk frame, aiming check. Pure computation; front ends (the CLI, the serial
# console) feed it images and show its progress.
add_library(handgrid_calibration STATIC
  aiming.cpp
  board.cpp
  board_movement.cpp
  board_text.cpp
  charuco_detection.cpp
  corner_detection.cpp
  coverage.cpp
  edge_profile.cpp
  extrinsics.cpp
  intrinsic_session.cpp
  intrinsic_verdict.cpp
  intrinsics.cpp
  steady_board.cpp
  view_selection.cpp
)
handgrid_target_defaults(handgrid_calibration)
# handgrid_tracker carries the shared DLT triangulation the corner agreement uses.
target_link_libraries(handgrid_calibration PUBLIC handgrid_algorithms handgrid_tracker
                      opencv_core opencv_imgproc opencv_calib3d opencv_aruco)
