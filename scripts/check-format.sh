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
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} file(s) not clang-format clean (fix: scripts/check-format.sh --fix):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
