# Calibration: OpenCV's real stereo sample photographs (opencv-doc), the simulated workbench's
# rendered boards with known truth, and synthetic corner sets for the verdicts.
handgrid_add_test(handgrid_calibration_tests
  SOURCES
    board_movement_test.cpp
    calibration_aiming_test.cpp
    calibration_charuco_test.cpp
    calibration_photos_test.cpp
    calibration_sim_test.cpp
    calibration_verdict_test.cpp
  LIBS handgrid_calibration handgrid_sim_render opencv_imgcodecs
)

handgrid_add_test(handgrid_calibration_cli_tests
  SOURCES calibration_cli_test.cpp
  LIBS opencv_core handgrid_test_program_run
)
# The program under test must be built before the tests run.
add_dependencies(handgrid_calibration_cli_tests handgrid)

# Live capture through the Camera interface, fed by a simulated camera (daemon/console).
handgrid_add_test(handgrid_calibration_live_tests
  SOURCES calibration_live_test.cpp
  LIBS handgrid_daemon handgrid_sim_render
)

# The serial console's calibrate and selftest commands, fed rendered frames through the frame tap.
handgrid_add_test(handgrid_calibration_console_tests
  SOURCES calibration_console_test.cpp
  LIBS handgrid_daemon handgrid_sim_render
)
