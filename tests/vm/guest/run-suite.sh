#!/usr/bin/env bash
# PID 1 of the test VM once the host's root is mounted: sets up the devices, runs every case of
# every test binary listed in RESULTS/suite.env as its own process, and records each case's
# output and exit status in RESULTS/<binary>/<case>.{log,rc} for tests/vm/vm-result.sh to report.
# Powers the VM off when done, whatever happened, so QEMU exits.
set -euo pipefail

case "${1:-}" in
  -h | --help)
    echo "Usage: run-suite.sh RESULTS (as PID 1 inside the test VM, started by its /init)"
    echo "RESULTS/suite.env sets HANDGRID_VM_MODULES and the array HANDGRID_VM_TESTS."
    exit 0 ;;
esac
results=${1:?run-suite.sh needs the results folder}
here=$(dirname "$0")

power_off() {
  sync
  umount "$results" || true
  busybox poweroff -f
}
trap power_off EXIT

export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/tmp LANG=C.UTF-8
# devtmpfs has no /dev/fd links, which bash's process substitution needs.
ln -s /proc/self/fd /dev/fd
mkdir -p /dev/pts /dev/shm
mount -t devpts devpts /dev/pts
mount -t tmpfs tmpfs /dev/shm

# shellcheck source=/dev/null
source "$results/suite.env"
echo "vm: setting up devices at $(cut -d" " -f1 /proc/uptime) s"
if ! "$here/devices.sh" --modules "$HANDGRID_VM_MODULES" >"$results/devices.log" 2>&1; then
  echo "vm: device set-up failed:"
  cat "$results/devices.log"
  exit 1
fi

# gtest lists suites as "Suite." with their cases indented below, comments after '#'.
cases_of_listing() {
  local suite="" line
  while IFS= read -r line; do
    line=${line%%#*}
    line=${line%"${line##*[![:space:]]}"}
    case "$line" in
      "  "*) echo "$suite${line#  }" ;;
      *) suite=$line ;;
    esac
  done
}

for binary in "${HANDGRID_VM_TESTS[@]}"; do
  out="$results/$(basename "$binary")"
  mkdir -p "$out"
  if ! listing=$("$binary" --gtest_list_tests 2>&1); then
    echo "vm: $binary cannot list its tests inside the VM:"
    echo "$listing"
    exit 1
  fi
  while read -r test_case; do
    file="$out/${test_case//\//_}"
    status=0
    timeout --kill-after=5 "$HANDGRID_VM_CASE_TIMEOUT" "$binary" --gtest_filter="$test_case" \
      </dev/null >"$file.log" 2>&1 || status=$?
    echo "$status" >"$file.rc"
    echo "vm: $test_case exit $status at $(cut -d" " -f1 /proc/uptime) s"
  done < <(cases_of_listing <<<"$listing")
done
echo "vm: done at $(cut -d" " -f1 /proc/uptime) s"
touch "$results/suite.done"
