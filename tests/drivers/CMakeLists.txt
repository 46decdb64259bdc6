handgrid_add_test(handgrid_drivers_tests
  SOURCES frame_pairer_test.cpp replay_camera_test.cpp
  LIBS handgrid_drivers)
add_subdirectory(modbus)
