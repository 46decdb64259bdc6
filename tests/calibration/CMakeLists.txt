# Calibration: OpenCV's real stereo sample photographs (opencv-doc), the simulated workbench's
# rendered boards with known truth, and synthetic corner sets for the verdicts.
handgrid_add_test(handgrid_calibration_tests
  SOURCES
    calibration_aiming_test.cpp
    calibration_photos_test.cpp
    calibration_sim_test.cpp
    calibration_verdict_test.cpp
  LIBS handgrid_calibration handgrid_sim_render opencv_imgcodecs
)
