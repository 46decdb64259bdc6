# The tracker's skin calibration: learning, the skin model file and handgrid calibrate-skin.
handgrid_add_test(handgrid_skin_calibration_tests
  SOURCES
    skin_calibration_test.cpp
  LIBS handgrid_tracker handgrid_formats handgrid_sim_render handgrid_sim_motion
)

handgrid_add_test(handgrid_skin_model_file_tests
  SOURCES skin_model_file_test.cpp
  LIBS handgrid_formats
)

# Runs the tool on the short recording the tracking tests render.
handgrid_add_test(handgrid_calibrate_skin_command_tests
  SOURCES calibrate_skin_command_test.cpp
  LIBS handgrid_formats handgrid_test_program_run
  PROPERTIES FIXTURES_REQUIRED tracking_recording)
target_compile_definitions(handgrid_calibrate_skin_command_tests PRIVATE
  HANDGRID_TRACKING_RECORDING="${CMAKE_BINARY_DIR}/tests/tracking/tracking-recording")
add_dependencies(handgrid_calibrate_skin_command_tests handgrid)
