# handgridd: configuration, threads and wiring. Thin: the work is in algorithms/ and drivers/.
add_library(handgrid_daemon
  config/config_schema.cpp
  config/live_config.cpp
  console/calibrate_capture.cpp
  console/calibrate_command.cpp
  console/calibrate_frame_tap.cpp
  console/cams_command.cpp
  console/command_interpreter.cpp
  console/console_session.cpp
  console/daemon_console.cpp
  console/grid_command.cpp
  console/line_editor.cpp
  console/record_command.cpp
  console/selftest_command.cpp
  daemon_setup.cpp
  log/daemon_log.cpp
  health/health_monitor.cpp
  outputs/appliance_state_builder.cpp
  outputs/outputs_runner.cpp
  pipeline/grid_top_view.cpp
  pipeline/tracking_pipeline.cpp
  recording/field_recorder.cpp
  systemd/service_notifier.cpp
)
handgrid_target_defaults(handgrid_daemon)
target_compile_definitions(handgrid_daemon PRIVATE HANDGRID_VERSION="${PROJECT_VERSION}")
target_link_libraries(handgrid_daemon PUBLIC handgrid_base handgrid_drivers handgrid_drivers_modbus
                      handgrid_can handgrid_drivers_gpio handgrid_tracker
                      handgrid_recognition handgrid_formats handgrid_calibration
                      yaml-cpp Threads::Threads)

add_executable(handgridd handgridd_main.cpp)
handgrid_target_defaults(handgridd)
target_compile_definitions(handgridd PRIVATE HANDGRID_VERSION="${PROJECT_VERSION}")
target_link_libraries(handgridd PRIVATE handgrid_daemon)
install(TARGETS handgridd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
