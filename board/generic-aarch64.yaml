# Any 64-bit ARM board running a Debian 12 based OS, with the lights on a USB GPIO expander or
# the SoC's first GPIO chip, a USB CAN adapter (gs_usb) and a USB serial console.
board: generic-aarch64
gpio:
  # Status lights (docs/lights.md): running, degraded, fault are a stack light's green, amber
  # and red lamps, or an RGB light's green, blue and red channels; active-high unless the
  # configuration sets active_low. Wire them so that a pin's idle pull leaves its lamp dark.
  chip_label: ""          # empty: the first chip, /dev/gpiochip0
  lights: {running: 0, degraded: 1, fault: 2}
console:
  uart: /dev/ttyUSB1
  baud: 115200
can:
  interface: can0
  # Set up by the OS, not by handgridd (docs/can.md). restart_ms is what brings the controller
  # back after bus-off; without it the bus stays off until someone restarts it by hand:
  #   ip link set can0 type can bitrate 500000 restart-ms 100 && ip link set can0 up
  # or /etc/systemd/network/80-can0.network: [Match] Name=can0, [CAN] BitRate=500000,
  # RestartSec=100ms.
  bitrate: 500000
  restart_ms: 100
rs485:
  port: /dev/ttyUSB0
cameras:
  cam0: ""                # empty: match by the udev names /dev/handgrid-cam0 and -cam1
  cam1: ""
