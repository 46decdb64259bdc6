# The Modbus register map (unit tests) and the server against real masters on loopback:
# pymodbus (/usr/bin/python3), mbpoll over TCP, and RTU over a socat pty pair.
handgrid_add_test(handgrid_modbus_map_tests
  SOURCES register_map_test.cpp request_check_test.cpp client_allowlist_test.cpp known_state.cpp
  LIBS handgrid_drivers_modbus)
handgrid_add_test(handgrid_modbus_tcp_tests
  SOURCES modbus_tcp_test.cpp known_state.cpp peer_process.cpp
  LIBS handgrid_drivers_modbus)
handgrid_add_test(handgrid_modbus_rtu_tests
  SOURCES modbus_rtu_test.cpp known_state.cpp peer_process.cpp
  LIBS handgrid_drivers_modbus)
# The daemon's outputs: its ApplianceState, and handgridd itself served to real masters (needs
# the embedded recording and model the build renders and trains).
handgrid_add_test(handgrid_modbus_daemon_tests
  SOURCES appliance_state_builder_test.cpp modbus_config_test.cpp modbus_daemon_test.cpp
          peer_process.cpp
  LIBS handgrid_daemon)
add_dependencies(handgrid_modbus_daemon_tests handgridd)
