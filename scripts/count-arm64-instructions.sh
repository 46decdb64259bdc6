#!/usr/bin/env bash
# Counts the aarch64 instructions the tracking pipeline executes per frame pair and per input
# pixel, under qemu-aarch64 with an instruction-counting TCG plugin (tools/instruction-count/).
# Counts, unlike times, do not depend on what else the machine runs. Two runs differ only in how
# many rounds they track the same in-memory frames, so start-up, reading and decoding cancel.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: scripts/count-arm64-instructions.sh --build DIR --recording REC [--frames N] [--help]
  --build DIR      an aarch64 build (cmake --preset aarch64-release) with handgrid_pipeline_probe
  --recording REC  a handgrid-recording/1 folder (e.g. from `handgrid simulate --jpeg`)
  --frames N       frame pairs per round (default 30)
Builds the plugin once into DIR/qemu-plugin (the header comes from Debian's qemu source
package, fetched by an apt run of its own), then prints instructions per frame pair and per
input pixel for the float reference and the integer path.
USAGE
}

build="" recording="" frames=30
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --build) build=$2; shift 2 ;;
    --recording) recording=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    *) echo "count-arm64-instructions.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -n "$build" ] && [ -n "$recording" ] || { usage >&2; exit 2; }
build=$(cd "$build" && pwd)
probe="$build/bin/handgrid_pipeline_probe"
[ -x "$probe" ] || { echo "no $probe: build the aarch64-release preset first" >&2; exit 1; }
sysroot=$(sed -n 's/^HANDGRID_ARM64_SYSROOT:PATH=//p' "$build/CMakeCache.txt")
here=$(cd "$(dirname "$0")" && pwd)

plugin_dir="$build/qemu-plugin"
plugin="$plugin_dir/libinsn_count.so"
if [ ! -f "$plugin" ]; then
  mkdir -p "$plugin_dir"
  if [ ! -f "$plugin_dir/qemu-plugin.h" ]; then
    # deb-src of the host's Debian mirror, in an apt state of its own: the host's sources and
    # package set stay as they are.
    apt_dir="$plugin_dir/apt"
    mkdir -p "$apt_dir"/{state/lists/partial,cache/archives/partial,sources.d}
    : > "$apt_dir/status"
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources \
      > "$apt_dir/sources.d/debian-src.sources"
    opts=(-o Dir::State="$apt_dir/state" -o Dir::State::status="$apt_dir/status"
          -o Dir::Cache="$apt_dir/cache" -o Dir::Etc::SourceList=/dev/null
          -o Dir::Etc::SourceParts="$apt_dir/sources.d" -o Debug::NoLocking=1)
    echo "count: fetching Debian's qemu source package for qemu-plugin.h"
    apt-get "${opts[@]}" -qq update
    (cd "$apt_dir" && apt-get "${opts[@]}" -qq --download-only source qemu)
    tarball=$(ls "$apt_dir"/qemu_*.orig.tar.* | head -1)
    member=$(tar -tf "$tarball" | grep '/include/qemu/qemu-plugin.h$' | head -1)
    tar -xOf "$tarball" "$member" > "$plugin_dir/qemu-plugin.h"
    rm -rf "$apt_dir"
  fi
  gcc -O2 -shared -fPIC -Wall -Wextra -Werror -I"$plugin_dir" \
    -o "$plugin" "$here/../tools/instruction-count/insn_count_plugin.c"
fi

pixels_per_pair=$(/usr/bin/python3 - "$recording" <<'PY'
import sys, yaml
info = yaml.safe_load(open(sys.argv[1] + "/recording.yaml"))
print(info["width"] * info["height"] * len(info["cameras"]))
PY
)

count() {  # rounds, extra probe arguments
  setarch -R qemu-aarch64 -L "$sysroot" \
    -E LD_LIBRARY_PATH=/usr/lib/aarch64-linux-gnu:/usr/lib/aarch64-linux-gnu/atlas \
    -plugin "$plugin" -d plugin "$probe" "$recording" "$frames" "$@" 2>&1 >/dev/null |
    sed -n 's/^instructions //p'
}

for path in float fixed; do
  extra=()
  [ "$path" = fixed ] && extra=(--fixed-point)
  one=$(count 1 "${extra[@]}")
  three=$(count 3 "${extra[@]}")
  /usr/bin/python3 - "$path" "$one" "$three" "$frames" "$pixels_per_pair" <<'PY'
import sys
path, one, three, frames, pixels = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
per_pair = (three - one) / (2 * frames)
print(f"{path:5s}: {per_pair:,.0f} aarch64 instructions per frame pair, "
      f"{per_pair / pixels:.2f} per input pixel ({pixels} pixels per pair)")
PY
done
