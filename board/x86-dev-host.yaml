# The development PC and the QEMU test VM: lights on a gpio-sim chip, CAN on vcan0, the console
# on standard input or a pty.
board: x86-dev-host
gpio:
  chip_label: gpio-sim.0-node0
  lights: {running: 0, degraded: 1, fault: 2}
console:
  uart: ""                # empty: standard input
  baud: 115200
can:
  interface: vcan0
  # vcan has no bit timing and never goes bus-off: `ip link add dev vcan0 type vcan` and
  # `ip link set vcan0 up` are its whole set-up (docs/can.md).
  bitrate: 0
  restart_ms: 0
rs485:
  port: ""
cameras:
  cam0: ""
  cam1: ""
