# handgridd configuration. Installed as /etc/handgrid/handgrid.yaml; `handgridd --check-config FILE`
# validates a file without touching hardware, and `handgridd --config-reference` (docs/config.md)
# lists every key with its type, default and range. Empty values keep the default.

cameras:
  # Camera back end. `replay` plays a recording (handgrid-recording/1) as if it were live.
  backend: replay
  # Two frames form a pair when their capture times differ by at most this many microseconds.
  pairing_tolerance_us: 8333
  replay:
    # Recording folder, relative to this file. Empty: the simulated recording installed with
    # handgrid in share/handgrid/recordings/sim-default.
    recording:
    # Start again at the first frame after the last one.
    loop: true
    # `recorded` paces frames at their capture times; `max` runs as fast as the tracker can.
    speed: recorded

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

log:
  # Live hand-position lines per second on standard output (the journal under systemd); 0 = off.
  hand_positions_hz: 10
