#!/usr/bin/env bash
# Installs what is missing, builds into build/ and runs every test. Exit status is the tests'.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/install-deps.sh"
RMPD_WERROR="${RMPD_WERROR:-ON}" "$root/deploy/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${RMPD_TEST_JOBS:-2}" --timeout 600
# Then every fuzz target for 30 s under ASan and UBSan (tests/fuzz/README.md).
RMPD_FUZZ_SECONDS="${RMPD_FUZZ_SECONDS:-30}"
"$root/deploy/fuzz.sh" "$RMPD_FUZZ_SECONDS"
