#!/usr/bin/env bash
# Builds the aarch64 cross-build sysroot from Debian 12's arm64 packages, without touching the
# host's package set: `dpkg --add-architecture arm64` would make apt remove the host's amd64
# OpenCV and yaml-cpp -dev packages (their arm64 twins conflict), so a separate apt run with its
# own state and cache resolves and downloads the arm64 packages and `dpkg-deb -x` unpacks them.
# Cached: rebuilt only when scripts/arm64-sysroot-packages.txt or this script changes.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: scripts/build-arm64-sysroot.sh [--out DIR] [--help]
Downloads the Debian 12 arm64 packages in scripts/arm64-sysroot-packages.txt (and their
dependencies) with apt and unpacks them into DIR (default: build/arm64-sysroot), ready for
toolchains/aarch64-linux-gnu.cmake and qemu-aarch64 -L DIR. Prints DIR on the last line.
Needs network access to the Debian mirror in /etc/apt/sources.list.d/debian.sources only on
the first run or after the package list changed.
USAGE
}

here=$(cd "$(dirname "$0")" && pwd)
out="$here/../build/arm64-sysroot"
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --out) out=$2; shift 2 ;;
    *) echo "build-arm64-sysroot.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$(dirname "$out")"
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
list="$here/arm64-sysroot-packages.txt"
stamp="$out/.handgrid-sysroot-stamp"
want=$(cat "$list" "$0" | sha256sum | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  echo "arm64 sysroot up to date"
  echo "$out"
  exit 0
fi

packages=()
while read -r line; do
  line=${line%%#*}
  for p in $line; do packages+=("$p"); done
done < "$list"

# apt's own state for arm64 only, beside the sysroot; the host's dpkg database is never read, so
# apt resolves every dependency down to libc6 and downloads it all.
apt_dir="$out.apt"
rm -rf "$apt_dir"
mkdir -p "$apt_dir"/{state/lists/partial,cache/archives/partial,sources.d}
: > "$apt_dir/status"
cp /etc/apt/sources.list.d/debian.sources "$apt_dir/sources.d/"
apt_opts=(
  -o APT::Architecture=arm64 -o APT::Architectures::=arm64
  -o Dir::State="$apt_dir/state" -o Dir::State::status="$apt_dir/status"
  -o Dir::Cache="$apt_dir/cache"
  -o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt_dir/sources.d"
  -o Debug::NoLocking=1 -o APT::Install-Recommends=false
)
echo "arm64 sysroot: apt update (arm64 package lists)"
apt-get "${apt_opts[@]}" -qq update
echo "arm64 sysroot: resolving and downloading ${#packages[@]} packages and their dependencies"
apt-get "${apt_opts[@]}" -qq -y --download-only install "${packages[@]}"

rm -rf "$out.new"
mkdir -p "$out.new"
debs=("$apt_dir"/cache/archives/*.deb)
echo "arm64 sysroot: unpacking ${#debs[@]} packages"
n=0
for deb in "${debs[@]}"; do
  dpkg-deb -x "$deb" "$out.new"
  n=$((n + 1))
  if [ $((n % 50)) -eq 0 ]; then echo "arm64 sysroot: unpacked $n/${#debs[@]}"; fi
done

# Debian 12 keeps libc in /lib, /usr/lib merged on real systems: give the sysroot the same view.
for d in lib lib64 bin sbin; do
  if [ -d "$out.new/$d" ] && [ ! -L "$out.new/$d" ]; then
    mkdir -p "$out.new/usr/$d"
    cp -a "$out.new/$d/." "$out.new/usr/$d/"
    rm -rf "${out:?}.new/$d"
  fi
  [ -e "$out.new/usr/$d" ] && ln -sfn "usr/$d" "$out.new/$d"
done

# Absolute symlinks (libfoo.so -> /lib/aarch64-linux-gnu/libfoo.so.1) would point into the host;
# make each relative to its own place in the sysroot.
while IFS= read -r -d '' link; do
  target=$(readlink "$link")
  case "$target" in
    /*) ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$out.new$target")" "$link" ;;
  esac
done < <(find "$out.new" -type l -print0)

# update-alternatives creates libblas.so.3 and liblapack.so.3 at install time; nothing installs
# here, so point them at the providers that were unpacked (ATLAS first, as on the host).
multiarch="$out.new/usr/lib/aarch64-linux-gnu"
for lib in blas lapack; do
  for provider in atlas "$lib" openblas-pthread; do
    if [ -e "$multiarch/$provider/lib$lib.so.3" ]; then
      ln -sfn "$provider/lib$lib.so.3" "$multiarch/lib$lib.so.3"
      ln -sfn "$provider/lib$lib.so" "$multiarch/lib$lib.so"
      break
    fi
  done
done

rm -rf "$out" "$apt_dir"
mv "$out.new" "$out"
echo "$want" > "$stamp"
echo "arm64 sysroot: $(du -sh "$out" | cut -f1) in $out"
echo "$out"
