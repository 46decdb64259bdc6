handgrid_add_test(handgrid_drivers_tests
  SOURCES frame_pairer_test.cpp replay_camera_test.cpp mjpeg_decoder_test.cpp
          capture_mode_test.cpp reopen_backoff_test.cpp
  LIBS handgrid_drivers opencv_imgcodecs opencv_imgproc)
