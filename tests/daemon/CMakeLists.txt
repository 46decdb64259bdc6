handgrid_add_test(handgrid_daemon_tests
  SOURCES config_test.cpp handoff_test.cpp health_monitor_test.cpp service_notifier_test.cpp camera_reopen_test.cpp
          console_line_editor_test.cpp console_interpreter_test.cpp console_session_test.cpp
          outputs_health_test.cpp config_reload_test.cpp grid_view_test.cpp cams_command_test.cpp
          skin_model_config_test.cpp
  LIBS handgrid_daemon)

# handgridd itself on the short recording the Programs.SimulateShortRecording fixture makes
# (tests/cli/CMakeLists.txt).
handgrid_add_test(handgrid_daemon_process_tests
  SOURCES handgridd_process_test.cpp
  PROPERTIES FIXTURES_REQUIRED programs_recording)
target_compile_definitions(handgrid_daemon_process_tests PRIVATE
  HANDGRID_PROGRAMS_RECORDING="${PROJECT_BINARY_DIR}/tests/cli/programs-recording")
add_dependencies(handgrid_daemon_process_tests handgridd)

# The data path on the simulated recording the build renders: native camera formats, field
# recording; and, in a binary of its own (it replaces the global operator new), the
# allocation-free steady state.
handgrid_add_test(handgrid_pipeline_tests
  SOURCES native_format_test.cpp field_recorder_test.cpp one_camera_lost_test.cpp
  LIBS handgrid_daemon)
handgrid_add_test(handgrid_pipeline_allocation_tests
  SOURCES pipeline_allocation_test.cpp
  LIBS handgrid_daemon handgrid_test_counting_new)
foreach(needed handgrid_default_recording handgrid_default_model)
  if(TARGET ${needed})
    add_dependencies(handgrid_pipeline_tests ${needed})
    add_dependencies(handgrid_pipeline_allocation_tests ${needed})
  endif()
endforeach()
