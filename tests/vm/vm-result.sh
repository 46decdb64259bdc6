#!/usr/bin/env bash
# CTest's "emulator" for the VM test binaries: gtest_discover_tests lists each binary's cases on
# the host as usual, and each case's CTest test reports what the case did inside the VM (its log
# and exit status, left by run-vm.sh) instead of running it on a host that lacks the drivers.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: tests/vm/vm-result.sh RESULTS BINARY --gtest_list_tests
       tests/vm/vm-result.sh RESULTS BINARY --gtest_filter=SUITE.CASE [gtest options]
The first lists the cases on the host; the second prints RESULTS/BINARY/SUITE.CASE.log and exits
with the case's status inside the VM, or fails when the VM run (CTest test vm.suite) left none.
USAGE
}
case "${1:-}" in
  -h | --help) usage; exit 0 ;;
esac
[ $# -ge 3 ] || { usage >&2; exit 2; }
results=$1
binary=$2
shift 2

test_case=""
for arg in "$@"; do
  case "$arg" in
    --gtest_list_tests) exec "$binary" "$@" ;;
    --gtest_filter=*) test_case=${arg#--gtest_filter=} ;;
  esac
done
[ -n "$test_case" ] || { usage >&2; exit 2; }

file="$results/$(basename "$binary")/${test_case//\//_}"
if [ ! -f "$file.rc" ]; then
  echo "vm-result: no result for $test_case of $(basename "$binary") in $results:" >&2
  echo "vm-result: the VM suite (CTest test vm.suite) did not run it; see that test's output" >&2
  exit 1
fi
cat "$file.log"
status=$(cat "$file.rc")
[ "$status" -ne 124 ] || echo "vm-result: $test_case timed out inside the VM" >&2
exit "$status"
