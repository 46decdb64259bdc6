#!/usr/bin/env bash
# Fails, listing the files, when any C++ file of ours differs from what clang-format makes of it.
set -euo pipefail
case "${1:-}" in
  -h | --help)
    echo "Usage: scripts/check-format.sh [--fix]"
    echo "Checks every tracked or new C++ file against .clang-format; --fix rewrites them."
    exit 0 ;;
esac
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' |
                     while read -r f; do [ -f "$f" ] && echo "$f"; done)
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One clang-format run over every file: its diagnostics name each file that would change.
mapfile -t bad < <(clang-format --dry-run "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: .*-Wclang-format-violations.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} file(s) not clang-format clean (fix: scripts/check-format.sh --fix):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
