# One short simulated recording, made once before the tests that replay it (each test case runs
# in its own process, so they cannot share one made inside the test binary).
set(HANDGRID_PROGRAMS_RECORDING ${CMAKE_CURRENT_BINARY_DIR}/programs-recording)
add_test(NAME Programs.SimulateShortRecording
         COMMAND sh -c "rm -rf '${HANDGRID_PROGRAMS_RECORDING}' && '${HANDGRID_TEST_SIMULATOR}' simulate --out '${HANDGRID_PROGRAMS_RECORDING}' --seconds 1.5 --seed 7 --jpeg")
set_tests_properties(Programs.SimulateShortRecording PROPERTIES FIXTURES_SETUP programs_recording)

handgrid_add_test(handgrid_programs_tests SOURCES programs_test.cpp
                  LIBS handgrid_formats handgrid_test_program_run
                  PROPERTIES FIXTURES_REQUIRED programs_recording)
target_compile_definitions(handgrid_programs_tests PRIVATE
  HANDGRID_PROGRAMS_RECORDING="${HANDGRID_PROGRAMS_RECORDING}"
  HANDGRID_TEST_RUN_PREFIX="${HANDGRID_TEST_RUN_PREFIX}"
  HANDGRID_TEST_SIMULATOR="${HANDGRID_TEST_SIMULATOR}")
# The programs under test must be built before the tests run.
add_dependencies(handgrid_programs_tests handgrid handgridd)

handgrid_add_test(handgrid_evaluate_recording_tests SOURCES evaluate_recording_test.cpp
                  LIBS handgrid_formats handgrid_test_program_run
                  PROPERTIES FIXTURES_REQUIRED programs_recording)
target_compile_definitions(handgrid_evaluate_recording_tests PRIVATE
  HANDGRID_PROGRAMS_RECORDING="${HANDGRID_PROGRAMS_RECORDING}")
# The tool and the default model it decodes with must be built before the tests run.
add_dependencies(handgrid_evaluate_recording_tests handgrid)
if(TARGET handgrid_default_model)
  add_dependencies(handgrid_evaluate_recording_tests handgrid_default_model)
endif()
