# Raspberry Pi 5. The header's GPIOs sit on the RP1 south-bridge, a different chip with a
# different label than the Pi 4's; the BCM GPIO numbers are still the line offsets.
board: raspberry-pi-5
gpio:
  # Status lights (docs/lights.md): running, degraded, fault are a stack light's green, amber
  # and red lamps, or an RGB light's green, blue and red channels; active-high unless the
  # configuration sets active_low. Wire them so that a pin's idle pull leaves its lamp dark.
  chip_label: pinctrl-rp1
  lights: {running: 17, degraded: 27, fault: 22}
console:
  uart: /dev/ttyAMA0      # header pins 8 and 10 (dtparam=uart0); ttyAMA10 is the debug header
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
  cam0: platform-1000120000.pcie-pci-0000:01:00.0-usb-0:1:1.0
  cam1: platform-1000120000.pcie-pci-0000:01:00.0-usb-0:2:1.0
