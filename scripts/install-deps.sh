#!/usr/bin/env bash
# Installs everything handgrid needs to build and test, from Debian 12's own packages only.
# Idempotent: when every package is already installed it touches nothing and needs no network.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: scripts/install-deps.sh [--help]
Installs the Debian 12 packages that build and test handgrid, listed by purpose in
scripts/packages/*.txt. Runs apt-get only for what is missing. Needs root (or sudo).
USAGE
}
case "${1:-}" in
  -h | --help) usage; exit 0 ;;
  "") ;;
  *) echo "install-deps.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
esac

# One list per purpose in scripts/packages/*.txt, one package a line, '#' starts a comment.
packages=()
for list in "$(dirname "$0")"/packages/*.txt; do
  while read -r line; do
    line=${line%%#*}
    for p in $line; do packages+=("$p"); done
  done < "$list"
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
# INITRD=No: the kernel of scripts/packages/vm.txt only boots the test VM, on tests/vm's own
# initramfs; without it Debian's kernel hook spends minutes building an initrd nothing uses.
"${sudo_cmd[@]}" env INITRD=No apt-get install -y -qq --no-install-recommends "${missing[@]}"
