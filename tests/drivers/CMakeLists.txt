handgrid_add_test(handgrid_drivers_tests
  SOURCES frame_pairer_test.cpp replay_camera_test.cpp mjpeg_decoder_test.cpp
          capture_mode_test.cpp reopen_backoff_test.cpp
  LIBS handgrid_drivers opencv_imgcodecs opencv_imgproc)
handgrid_add_test(handgrid_drivers_gpio_tests
  SOURCES gpio/light_pattern_test.cpp gpio/status_lights_config_test.cpp
          gpio/status_lights_test.cpp gpio/fake_gpio_lines.cpp
  LIBS handgrid_drivers_gpio)

add_subdirectory(can)
add_subdirectory(modbus)
