handgrid_add_test(handgrid_daemon_tests
  SOURCES config_test.cpp handoff_test.cpp camera_reopen_test.cpp
  LIBS handgrid_daemon)
