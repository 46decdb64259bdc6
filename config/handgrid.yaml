# handgridd configuration. Installed as /etc/handgrid/handgrid.yaml; `handgridd --check-config FILE`
# validates a file without touching hardware, and `handgridd --config-reference` (docs/config.md)
# lists every key with its type, default and range. Empty values keep the default.

# The board this runs on: board/NAME.yaml (installed in share/handgrid/board) gives the lights'
# chip and lines, the console UART, the CAN interface and the RS-485 port; every key set below
# overrides the board's value. raspberry-pi-4, raspberry-pi-5, generic-aarch64, x86-dev-host;
# empty for none (this development file sets everything itself).
board: ""

cameras:
  # Camera back end. `replay` plays a recording (handgrid-recording/1) as if it were live;
  # `v4l2` captures the two USB cameras below (docs/cameras.md).
  backend: replay
  # Two frames form a pair when their capture times differ by at most this many microseconds.
  pairing_tolerance_us: 8333
  # A camera with no frame for this many milliseconds (or whose device fails) is lost: the
  # other camera tracks alone, positions flagged one-camera, health degraded, until the lost
  # camera's frames pair again. Keep it below health.stall_timeout_ms.
  lost_after_ms: 250
  replay:
    # Recording folder, relative to this file. Empty: the simulated recording installed with
    # handgrid in share/handgrid/recordings/sim-default.
    recording:
    # Start again at the first frame after the last one.
    loop: true
    # `recorded` paces frames at their capture times; `max` runs as fast as the tracker can.
    speed: recorded
    # Diagnostic: stop delivering after this many frames per camera, as a hung camera driver
    # would, to see the stall fault, the lights and the systemd watchdog act. 0 = never.
    hold_after_frames: 0
    # Diagnostic: which camera holds (all, cam0 or cam1); one camera holding shows the
    # one-camera tracking and the degraded state.
    hold_camera: all
    # Diagnostic: milliseconds a hold lasts before the camera delivers again, as a replugged
    # one would. 0 = it holds for good.
    hold_for_ms: 0
  # The two USB cameras (backend: v4l2), cam0 and cam1 in the calibration's order. `handgrid
  # cams` lists what each camera offers.
  v4l2:
    # The rig's calibration.yaml, relative to this file; its image size is the cameras'.
    # Empty: calibration.yaml beside this file.
    calibration:
    cam0:
      # A stable name: /dev/v4l/by-id/..., /dev/v4l/by-path/... or the udev name.
      device: /dev/handgrid-cam0
      # yuyv (uncompressed) or mjpeg (a fifth of the USB bandwidth), size and rate.
      format: yuyv
      width: 640
      height: 480
      fps: 30
      # Tried in order when the mode above cannot stream: two cameras on one USB 2 bus cannot
      # both send uncompressed 640x480 (VIDIOC_STREAMON: No space left on device).
      fallback: mjpeg 640x480@30
      # Turn automatic white balance, exposure and gain off after settle_ms, at the values they
      # reached (logged); skin segmentation needs colours that do not drift.
      lock_controls: true
      settle_ms: 3000
      # No frame for this long: the camera is lost and reopened with back-off.
      stall_timeout_ms: 2000
    cam1:
      device: /dev/handgrid-cam1
      format: yuyv
      width: 640
      height: 480
      fps: 30
      fallback: mjpeg 640x480@30
      lock_controls: true
      settle_ms: 3000
      stall_timeout_ms: 2000

# The volume of interest in the world frame of docs (origin at the desk's left front corner,
# x to the worker's right, y away from the worker, z up), in metres.
grid:
  origin_m: [0.3, -0.1, 0.0]
  size_m: [1.1, 0.5, 0.3]
  # Cell size; 0.05 gives the paper's 22 x 11 x 7 = 1694 cells.
  step_m: 0.05
  # Side of the cube that stands for a hand when cells are projected into the cameras.
  hand_cube_m: 0.05

tracker:
  # Images are halved this many times before skin segmentation (0 = full 640x480).
  scale_level: 1
  # Skin probability above which a pixel counts as skin.
  skin_threshold: 0.4
  # Cells whose likelihood is below this global prior are not hand candidates.
  cell_prior: 0.05
  # Skin model learned by `handgrid calibrate-skin`, relative to this file. Empty: the built-in
  # model of light to dark skin under indoor light.
  skin_model: ""
  # Where the worker's arms start (shoulders), world frame, metres: each hand is the end of its
  # arm's skin farthest from its shoulder.
  left_shoulder_m: [0.66, -0.25, 0.35]
  right_shoulder_m: [1.04, -0.25, 0.35]
  # Added to every reported hand position: from where the hand cube fits the skin to the palm.
  palm_offset_m: [0.003, 0.007, 0.008]

recognition:
  # Recognise both hands' assembly steps from the tracked positions.
  enabled: true
  # Model file written by `handgrid train`, relative to this file. Empty: the model installed
  # with handgrid, trained on the simulated workbench (share/handgrid/tower-task.model.yaml).
  model:
  # Longest delay, in seconds, from a frame to its decided actions.
  max_latency_s: 0.3

# Table zones of this workbench in the world frame, metres, named as the model was trained.
# These are the simulated workbench's; measure your own desk's boxes.
zones:
  - {name: cube_vendor, min: [1.08, 0.12, 0.0], max: [1.38, 0.40, 0.20]}
  - {name: bolt_box, min: [0.30, -0.04, 0.0], max: [0.58, 0.20, 0.20]}
  - {name: tower, min: [0.72, 0.06, 0.0], max: [0.98, 0.32, 0.35]}

log:
  # Live hand-position lines per second on standard output (the journal under systemd); 0 = off.
  hand_positions_hz: 10
  # Least severe messages logged: error, warning, info or debug (console: `log level`).
  level: info

# The health state machine (state, reason and fault bits on the lights, Modbus, CAN, console).
health:
  # No frame pair tracked for this long, in milliseconds, is a fault (tracking stalled).
  stall_timeout_ms: 1000
  # Seconds after start the cameras have to deliver before that is a fault; booting until then.
  boot_grace_s: 10

# The robot controller's link over Modbus (docs/modbus.md has the register map and wiring).
outputs:
  modbus:
    tcp:
      enabled: true
      # Development: this machine only, on an unprivileged port. On the board set the address
      # to 0.0.0.0 (or the robot cell's interface) and the port to 502, the Modbus standard.
      address: 127.0.0.1
      port: 1502
      # Seconds a client may stay silent, or stuck in the middle of a request, before it is
      # disconnected.
      idle_timeout_s: 60
      # Clients served at once.
      max_clients: 8
      # Who may write commands and the heartbeat: IPv4 addresses or networks, e.g.
      # [192.168.10.5, 10.0.0.0/24]. Everyone may read; an empty list lets nobody write.
      write_allowlist: [127.0.0.1]
    rtu:
      # The same registers as an RTU slave on an RS-485 serial port.
      enabled: false
      device: /dev/ttyS1
      baud: 19200
      # none, even (the Modbus default) or odd; with none the standard asks for 2 stop bits.
      parity: even
      stop_bits: 1
      # This appliance's address on the line, 1 to 247.
      slave_id: 1
      # true: the UART driver switches the transceiver's direction (kernel RS-485 mode).
      rs485: false
      # Accept commands and the heartbeat from the RTU master.
      allow_writes: true
    # Seconds the controller may go without writing the heartbeat register, once it has
    # written it, before the appliance reports a fault; 0 turns the check off.
    heartbeat_timeout_s: 2
  can:
    # Hand positions, actions and status on CAN, commands from the controller; every frame and
    # signal is in config/handgrid.dbc (installed as share/handgrid/handgrid.dbc), docs/can.md.
    enabled: false
    # SocketCAN interface; bring it up with restart-ms so the bus recovers from bus-off:
    #   ip link set can0 type can bitrate 500000 restart-ms 100 && ip link set can0 up
    interface: can0
    # Identifier of HG_Status; the others follow at their offsets (the DBC is written for 256).
    id_base: 256
    fd: false
  lights:
    # The status lights on GPIO (patterns: docs/lights.md). The board file names the chip and
    # lines; this development host has none.
    enabled: false
    # stack: green/amber/red lamps; rgb: one light with red, green and blue channels.
    kind: stack
    chip: handgrid-sim
    # Each lamp's line: an offset on the chip, or a line name.
    green: light-running
    amber: light-degraded
    red: light-fault
    blue: light-degraded
    # true when a lamp lights with its pin low (relay boards).
    active_low: false
    slow_blink_ms: 1000
    fast_blink_ms: 250

recording:
  # Field recordings of both cameras, started and stopped on the console (`record start|stop`,
  # after `unlock`): each a handgrid-recording/1 folder rec-<UTC time> in `directory` that
  # `handgrid track` and the replay read (docs/cameras.md). Empty: no recording. The service can
  # write below /var/lib/handgrid only.
  directory: ""
  # A recording stops before its images exceed max_bytes, and before the filesystem has less
  # than min_free_bytes free, so that it never fills the disk.
  max_bytes: 4294967296
  min_free_bytes: 1073741824
  encoding: jpeg

console:
  # The diagnostics console (type `help`): a UART such as /dev/ttyAMA0 (Raspberry Pi), /dev/ttyS0
  # or a USB gadget port /dev/ttyGS0; `stdin` for this terminal; empty for none. 8N1.
  device: ""
  baud: 115200
  # PIN for `unlock`, which commands that change anything need; set one on the board.
  pin: ""
