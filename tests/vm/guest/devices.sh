#!/usr/bin/env bash
# Guest-side set-up of the devices the VM tests drive, run by run-suite.sh inside the VM before
# any test. Each function creates one kind of device with the names the tests look for.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: devices.sh --modules DIR (inside the test VM, as root)
Creates vcan0 and vcan1, the gpio-sim chip handgrid-sim (lines light-running, light-degraded,
light-fault, button), two vivid cameras and the v4l2loopback cameras /dev/video10 to 14. DIR holds the
irq_sim, gpio-sim and v4l2loopback modules tests/vm/build-image.sh built.
USAGE
}

# Two virtual CAN buses, up, as a board's can0/can1 would be.
create_vcan() {
  modprobe can-raw
  modprobe vcan
  for bus in vcan0 vcan1; do
    ip link add dev "$bus" type vcan
    ip link set "$bus" up
  done
}

# One simulated GPIO chip labelled handgrid-sim with 8 lines: the board files' three status
# lights on offsets 0-2 and a push button on offset 3. gpio-sim is configured through configfs.
create_gpio_sim() {
  modprobe configfs
  mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config
  insmod "$modules/irq_sim.ko"
  insmod "$modules/gpio-sim.ko"
  local chip=/sys/kernel/config/gpio-sim/handgrid
  mkdir "$chip" "$chip/bank0"
  echo handgrid-sim >"$chip/bank0/label"
  echo 8 >"$chip/bank0/num_lines"
  local offset=0
  for name in light-running light-degraded light-fault button; do
    mkdir "$chip/bank0/line$offset"
    echo "$name" >"$chip/bank0/line$offset/name"
    offset=$((offset + 1))
  done
  echo 1 >"$chip/live"
}

# Two vivid capture-only cameras, like the board's two USB cameras.
create_vivid() {
  modprobe vivid n_devs=2 node_types=0x1,0x1
}

# Loopback cameras that a writer feeds and capture code reads: /dev/video10 for synthetic
# frames, /dev/video11 for one camera of a simulated recording, /dev/video12 and 13 for both
# cameras of one (YUYV), /dev/video14 for Motion-JPEG frames. One per test, because a node keeps
# the format of its first writer and turns capture-only after it.
create_loopback_camera() {
  modprobe videodev
  # Eight buffers (not two) give a reader the loaded guest delays room before the writer laps it.
  insmod "$modules/v4l2loopback.ko" devices=5 max_buffers=8 video_nr=10,11,12,13,14 \
    card_label=handgrid-loopback,handgrid-recording,handgrid-pair-cam0,handgrid-pair-cam1,handgrid-mjpeg \
    exclusive_caps=1,1,1,1,1
}

modules=""
case "${1:-}" in
  -h | --help) usage; exit 0 ;;
  --modules) modules=${2:?--modules needs a folder} ;;
  *) usage >&2; exit 2 ;;
esac
create_vcan
create_gpio_sim
create_vivid
create_loopback_camera
