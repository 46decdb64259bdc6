# The tracker's accuracy floor on a short simulated recording, rendered once before the test.
set(HANDGRID_TRACKING_RECORDING ${CMAKE_CURRENT_BINARY_DIR}/tracking-recording)
add_test(NAME Tracking.SimulateShortRecording
         COMMAND sh -c "rm -rf '${HANDGRID_TRACKING_RECORDING}' && '${HANDGRID_TEST_SIMULATOR}' simulate --out '${HANDGRID_TRACKING_RECORDING}' --seconds 1.5 --seed 102 --rig 1 --skin-tone 3 --jpeg")
set_tests_properties(Tracking.SimulateShortRecording PROPERTIES FIXTURES_SETUP tracking_recording)

handgrid_add_test(handgrid_tracking_accuracy_tests
  SOURCES tracking_accuracy_floor_test.cpp
  LIBS handgrid_tracker handgrid_formats
  PROPERTIES FIXTURES_REQUIRED tracking_recording)
target_compile_definitions(handgrid_tracking_accuracy_tests PRIVATE
  HANDGRID_TRACKING_RECORDING="${HANDGRID_TRACKING_RECORDING}")
add_dependencies(handgrid_tracking_accuracy_tests handgrid)
