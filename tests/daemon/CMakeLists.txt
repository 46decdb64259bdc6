handgrid_add_test(handgrid_daemon_tests
  SOURCES config_test.cpp handoff_test.cpp health_monitor_test.cpp service_notifier_test.cpp camera_reopen_test.cpp
          console_line_editor_test.cpp console_interpreter_test.cpp console_session_test.cpp
  LIBS handgrid_daemon)

# The data path on the simulated recording the build renders: native camera formats, field
# recording; and, in a binary of its own (it replaces the global operator new), the
# allocation-free steady state.
handgrid_add_test(handgrid_pipeline_tests
  SOURCES native_format_test.cpp field_recorder_test.cpp
  LIBS handgrid_daemon)
handgrid_add_test(handgrid_pipeline_allocation_tests
  SOURCES pipeline_allocation_test.cpp
  LIBS handgrid_daemon)
foreach(needed handgrid_default_recording handgrid_default_model)
  if(TARGET ${needed})
    add_dependencies(handgrid_pipeline_tests ${needed})
    add_dependencies(handgrid_pipeline_allocation_tests ${needed})
  endif()
endforeach()
