#!/bin/sh
# /init of the test VM's initramfs (busybox sh). Mounts the host's root read-only over 9p under a
# tmpfs overlay, so every host-built, dynamically linked program runs unchanged, mounts the
# writable results share at the host's path of it, and hands PID 1 to the guest suite runner.
# The kernel command line names both: handgrid.results=DIR handgrid.run=SCRIPT.
set -eu

case "${1:-}" in
  -h | --help)
    echo "Usage: /init (as the test VM's PID 1); reads handgrid.results= and handgrid.run="
    echo "from /proc/cmdline. Built into the initramfs by tests/vm/build-image.sh."
    exit 0 ;;
esac

fail() {
  echo "vm init: $*"
  poweroff -f
}

mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev

while read -r module; do
  insmod "$module" || fail "cannot load $module"
done </modules.order

results=""
run=""
for arg in $(cat /proc/cmdline); do
  case "$arg" in
    handgrid.results=*) results=${arg#*=} ;;
    handgrid.run=*) run=${arg#*=} ;;
  esac
done
[ -n "$results" ] && [ -n "$run" ] || fail "kernel command line lacks handgrid.results= or handgrid.run="

# A large msize moves binaries and libraries in few, big 9p requests; cache=loose lets the guest
# keep what it read, since nothing on the host changes the tree while the tests run.
mount -t 9p -o trans=virtio,version=9p2000.L,ro,msize=512000,cache=loose hostroot /lower ||
  fail "cannot mount the host root (9p tag hostroot)"
mount -t tmpfs -o size=1g,mode=0755 upper /upper
mkdir /upper/data /upper/work
mount -t overlay -o lowerdir=/lower,upperdir=/upper/data,workdir=/upper/work overlay /newroot ||
  fail "cannot mount the overlay root"
mkdir -p "/newroot$results"
mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 results "/newroot$results" ||
  fail "cannot mount the results share (9p tag results) at $results"

mount --move /proc /newroot/proc
mount --move /sys /newroot/sys
mount --move /dev /newroot/dev
exec switch_root /newroot /bin/bash "$run" "$results"
