#!/usr/bin/env bash
# Boots Debian's kernel in QEMU on the initramfs build-image.sh made, runs the given GoogleTest
# binaries inside against real kernel drivers (vcan, gpio-sim, vivid, v4l2loopback), and leaves
# each case's log and exit status in the results folder. Exits non-zero only when the VM itself
# failed (no boot, timeout, incomplete run); failed cases are reported by tests/vm/vm-result.sh.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: tests/vm/run-vm.sh --cache DIR --results DIR [--timeout S] [--case-timeout S] BINARY...
  --cache DIR         what tests/vm/build-image.sh built
  --results DIR       emptied, then filled with console.log, devices.log and BINARY/CASE.{log,rc}
  --timeout S         seconds the whole VM may run before it is killed (default 240)
  --case-timeout S    seconds one test case may run inside the VM (default 60)
BINARY paths must be absolute and the same on the host and in the guest (the guest sees the
host's root read-only). QEMU uses KVM where the CPU offers it, TCG otherwise.
USAGE
}

cache=""
results=""
vm_timeout=240
case_timeout=60
binaries=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --cache) cache=${2:?--cache needs a folder}; shift 2 ;;
    --results) results=${2:?--results needs a folder}; shift 2 ;;
    --timeout) vm_timeout=${2:?--timeout needs seconds}; shift 2 ;;
    --case-timeout) case_timeout=${2:?--case-timeout needs seconds}; shift 2 ;;
    -*) echo "run-vm.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
    *) binaries+=("$1"); shift ;;
  esac
done
[ -n "$cache" ] && [ -n "$results" ] && [ ${#binaries[@]} -gt 0 ] || { usage >&2; exit 2; }

here=$(cd "$(dirname "$0")" && pwd)
fail() {
  echo "vm: $*" >&2
  exit 1
}
command -v qemu-system-x86_64 >/dev/null ||
  fail "qemu-system-x86_64 is missing: run scripts/install-deps.sh (scripts/packages/vm.txt)"
[ -f "$cache/kernel-release" ] && [ -f "$cache/initramfs.cpio.gz" ] ||
  fail "no VM image in $cache: the CTest fixture vm.image (tests/vm/build-image.sh) builds it"
release=$(cat "$cache/kernel-release")
kernel=/boot/vmlinuz-$release
[ -r "$kernel" ] || fail "$kernel is gone: rebuild the image (ctest -R vm.image)"
# The kernel command line and the 9p mount points cannot quote, so no path may have a space.
for path in "$results" "$here" "$cache" "${binaries[@]}"; do
  case "$path" in
    /*" "* | *" "*) fail "path '$path' has a space, which the VM's command line cannot carry" ;;
    /*) ;;
    *) fail "path '$path' is not absolute" ;;
  esac
done
for binary in "${binaries[@]}"; do
  [ -x "$binary" ] || fail "test binary $binary does not exist (build first)"
done

# A nested-virtualisation PVM host shows /dev/kvm but runs no stock kernel on it: TCG there.
accel="tcg,thread=multi"
if [ -w /dev/kvm ] && grep -qwE 'vmx|svm' /proc/cpuinfo && [ ! -d /sys/module/kvm_pvm ]; then
  accel=kvm
fi

rm -rf "$results"
mkdir -p "$results"
{
  echo "HANDGRID_VM_MODULES=$cache/modules"
  echo "HANDGRID_VM_CASE_TIMEOUT=$case_timeout"
  echo "HANDGRID_VM_TESTS=(${binaries[*]})"
} >"$results/suite.env"

echo "vm: booting $kernel (accel $accel, timeout ${vm_timeout} s) for ${#binaries[@]} test binaries"
start=$(date +%s)
status=0
timeout --kill-after=10 "$vm_timeout" qemu-system-x86_64 \
  -nodefaults -no-user-config -no-reboot -display none \
  -machine pc -accel "$accel" -cpu max -smp 2 -m 1536 \
  -kernel "$kernel" -initrd "$cache/initramfs.cpio.gz" \
  -append "console=ttyS0 quiet panic=-1 handgrid.results=$results handgrid.run=$here/guest/run-suite.sh" \
  -chardev "file,id=console,path=$results/console.log" -serial chardev:console \
  -fsdev local,id=hostroot,path=/,security_model=none,readonly=on,multidevs=remap \
  -device virtio-9p-pci,fsdev=hostroot,mount_tag=hostroot \
  -fsdev "local,id=results,path=$results,security_model=none" \
  -device virtio-9p-pci,fsdev=results,mount_tag=results \
  </dev/null || status=$?
elapsed=$(($(date +%s) - start))

echo "----- VM console -----"
cat "$results/console.log" 2>/dev/null || true
echo "----- end of VM console -----"
if [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; then
  fail "the VM was killed after ${vm_timeout} s: it hung or ran too slowly (console above)"
fi
[ "$status" -eq 0 ] || fail "qemu-system-x86_64 exited with status $status (console above)"
[ -f "$results/suite.done" ] || fail "the VM stopped before running every test (console above)"

passed=$(grep -lx 0 "$results"/*/*.rc 2>/dev/null | wc -l)
total=$(ls "$results"/*/*.rc 2>/dev/null | wc -l)
echo "vm: ran $total test cases in ${elapsed} s: $passed passed, $((total - passed)) failed"
