# The development PC and the QEMU test VM: lights on a gpio-sim chip, CAN on vcan0, the console
# on standard input or a pty.
board: x86-dev-host
gpio:
  # Status lights (docs/lights.md): running, degraded, fault are a stack light's green, amber
  # and red lamps, or an RGB light's green, blue and red channels; active-high unless the
  # configuration sets active_low. Wire them so that a pin's idle pull leaves its lamp dark.
  chip_label: handgrid-sim    # the label tests/vm/guest/devices.sh gives its gpio-sim chip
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
