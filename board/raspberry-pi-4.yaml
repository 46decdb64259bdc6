# Raspberry Pi 4 Model B. The 40-pin header's GPIOs are lines of the chip labelled
# pinctrl-bcm2711; line offsets are BCM GPIO numbers.
board: raspberry-pi-4
gpio:
  # Status lights (docs/lights.md): running, degraded, fault are a stack light's green, amber
  # and red lamps, or an RGB light's green, blue and red channels; active-high unless the
  # configuration sets active_low. Wire them so that a pin's idle pull leaves its lamp dark.
  chip_label: pinctrl-bcm2711
  lights: {running: 17, degraded: 27, fault: 22}   # header pins 11, 13, 15
console:
  uart: /dev/ttyAMA0      # header pins 8 (TX) and 10 (RX); disable the login getty on it
  baud: 115200
can:
  interface: can0         # MCP2515 HAT (dtoverlay=mcp2515-can0)
  # Set up by the OS, not by handgridd (docs/can.md). restart_ms is what brings the controller
  # back after bus-off; without it the bus stays off until someone restarts it by hand:
  #   ip link set can0 type can bitrate 500000 restart-ms 100 && ip link set can0 up
  # or /etc/systemd/network/80-can0.network: [Match] Name=can0, [CAN] BitRate=500000,
  # RestartSec=100ms.
  bitrate: 500000
  restart_ms: 100
rs485:
  port: /dev/ttyUSB0      # USB RS-485 adapter for Modbus RTU
cameras:                  # USB port paths as udev reports them (ID_PATH)
  cam0: platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.1:1.0
  cam1: platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.2:1.0
