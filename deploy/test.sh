#!/usr/bin/env bash
# Installs what is missing, builds into build/ and runs every test, then fuzzes every parser for 30 s
# (tests/fuzz/README.md). Exit status is the tests'.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/install-deps.sh"
RMPD_WERROR="${RMPD_WERROR:-ON}" "$root/deploy/build.sh"
# The fuzzers' clang build runs beside the tests at the lowest priority, so that it takes the CPU the
# tests leave idle (their servers wait on the network much of the time) and slows none of them.
mkdir -p "$root/build-fuzz"
nice -n 19 "$root/deploy/fuzz.sh" --build-only > "$root/build-fuzz/build.log" 2>&1 &
fuzzBuild=$!
status=0
(cd "$root/build" && ctest --output-on-failure -j "${RMPD_TEST_JOBS:-2}" --timeout 600) || status=$?
if ! wait "$fuzzBuild"; then
  cat "$root/build-fuzz/build.log" >&2
  echo "test.sh: the fuzzers' build failed" >&2
  exit 1
fi
[ "$status" -eq 0 ] || exit "$status"
"$root/deploy/fuzz.sh" "${RMPD_FUZZ_SECONDS:-30}"
