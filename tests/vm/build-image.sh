#!/usr/bin/env bash
# Builds what the test VM boots, once, into a cache folder: the busybox initramfs that mounts the
# host's root over 9p, and the kernel modules Debian's kernel lacks (gpio-sim, v4l2loopback).
# Rebuilds only when an input changed, so every later ctest run starts the VM at once.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: tests/vm/build-image.sh --cache DIR [--help]
Builds into DIR: kernel-release (the /boot kernel the VM boots), initramfs.cpio.gz and
modules/{irq_sim,gpio-sim,v4l2loopback}.ko built against that kernel's headers.
Needs the packages of scripts/packages/vm.txt (scripts/install-deps.sh installs them).
USAGE
}

cache=""
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --cache) cache=${2:?--cache needs a folder}; shift 2 ;;
    *) echo "build-image.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -n "$cache" ] || { usage >&2; exit 2; }

here=$(cd "$(dirname "$0")" && pwd)
fail() {
  echo "vm image: $*" >&2
  echo "vm image: install the test VM's packages with scripts/install-deps.sh (scripts/packages/vm.txt)" >&2
  exit 1
}

# The newest /boot kernel that also has its modules and headers installed.
release=""
for image in $(ls /boot/vmlinuz-* 2>/dev/null | sort -V -r); do
  candidate=${image#/boot/vmlinuz-}
  if [ -d "/lib/modules/$candidate/kernel" ] && [ -e "/lib/modules/$candidate/build/Makefile" ]; then
    release=$candidate
    break
  fi
done
[ -n "$release" ] || fail "no /boot/vmlinuz-* with matching /lib/modules/*/kernel and headers"
[ -r "/boot/vmlinuz-$release" ] || fail "/boot/vmlinuz-$release is not readable"
command -v cpio >/dev/null || fail "cpio is missing"
[ -x /bin/busybox ] || fail "/bin/busybox (busybox-static) is missing"
# The initramfs has no libraries: a dynamically linked busybox (package busybox) cannot run there.
! ldd /bin/busybox >/dev/null 2>&1 || fail "/bin/busybox is dynamically linked; install busybox-static"
loopback_src=$(ls -d /usr/src/v4l2loopback-* 2>/dev/null | sort -V | tail -n 1)
[ -n "$loopback_src" ] || fail "no /usr/src/v4l2loopback-* (package v4l2loopback-dkms)"

# Modules the initramfs loads before it can reach the host's root: virtio, 9p and overlayfs.
boot_modules=(virtio_pci 9pnet_virtio 9p overlay)

# Two parts, each rebuilt only when its inputs changed: the modules take most of the time.
fingerprint() { md5sum | cut -d' ' -f1; }
modules_stamp=$( (echo "$release $loopback_src"; cat "$here"/kmod/*) | fingerprint)
initramfs_stamp=$( (echo "$release"; cat "$0" "$here/guest/initramfs-init.sh"; md5sum /bin/busybox) |
                  fingerprint)
if [ "$(cat "$cache/modules.stamp" 2>/dev/null)" = "$modules_stamp" ] &&
   [ "$(cat "$cache/initramfs.stamp" 2>/dev/null)" = "$initramfs_stamp" ]; then
  echo "vm image: up to date in $cache (kernel $release)"
  exit 0
fi
mkdir -p "$cache"
start=$(date +%s)

# Out-of-tree modules, built with the kernel's own kbuild; their .ko land in modules/.
if [ "$(cat "$cache/modules.stamp" 2>/dev/null)" != "$modules_stamp" ]; then
  rm -rf "$cache/modules" "$cache/kbuild" "$cache/modules.stamp"
  mkdir -p "$cache/modules" "$cache/kbuild/v4l2loopback"
  cp "$here"/kmod/* "$cache/kbuild/"
  cp "$loopback_src"/*.c "$loopback_src"/*.h "$loopback_src/Makefile" "$cache/kbuild/v4l2loopback/"
  for dir in "$cache/kbuild" "$cache/kbuild/v4l2loopback"; do
    timeout 600 make -s -C "/lib/modules/$release/build" M="$dir" -j"$(nproc)" modules \
      >"$dir/build.log" 2>&1 || { cat "$dir/build.log" >&2; fail "building the modules in $dir failed"; }
  done
  cp "$cache"/kbuild/*.ko "$cache"/kbuild/v4l2loopback/*.ko "$cache/modules/"
  echo "$modules_stamp" >"$cache/modules.stamp"
fi

# The initramfs: static busybox, the boot modules in load order, and our /init.
root="$cache/initramfs"
rm -rf "$root" "$cache/initramfs.stamp"
mkdir -p "$root"/{bin,dev,proc,sys,lower,upper,newroot}
cp /bin/busybox "$root/bin/busybox"
for applet in sh mount mkdir insmod switch_root poweroff cat; do
  ln -s busybox "$root/bin/$applet"
done
: >"$root/modules.order"
for module in "${boot_modules[@]}"; do
  while read -r verb path _; do
    [ "$verb" = insmod ] || continue
    grep -qxF "$path" "$root/modules.order" && continue
    mkdir -p "$root$(dirname "$path")"
    cp "$path" "$root$path"
    echo "$path" >>"$root/modules.order"
  done < <(modprobe -S "$release" --show-depends "$module" ||
           fail "modprobe cannot resolve boot module $module for $release")
done
install -m 0755 "$here/guest/initramfs-init.sh" "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) >"$cache/initramfs.cpio.gz"
echo "$initramfs_stamp" >"$cache/initramfs.stamp"

echo "$release" >"$cache/kernel-release"
echo "vm image: built in $(($(date +%s) - start)) s into $cache (kernel $release," \
  "initramfs $(du -k "$cache/initramfs.cpio.gz" | cut -f1) KiB)"
