handgrid_add_test(handgrid_daemon_tests
  SOURCES config_test.cpp handoff_test.cpp health_monitor_test.cpp service_notifier_test.cpp camera_reopen_test.cpp
          console_line_editor_test.cpp console_interpreter_test.cpp console_session_test.cpp
  LIBS handgrid_daemon)
