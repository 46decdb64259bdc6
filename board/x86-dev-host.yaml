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
rs485:
  port: ""
cameras:
  cam0: ""
  cam1: ""
