#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan, UBSan) into build-fuzz/ and fuzzes
# each for SECONDS (default 30), all at once (RMPD_FUZZ_JOBS: how many at a time; the 10-minute runs
# of docs/fuzzing.md ran two at a time). A finding fails its test and is written to
# build-fuzz/fuzz/findings/; copy it to tests/fuzz/regressions/<target>/ once fixed (tests/fuzz/README.md).
#   deploy/fuzz.sh [SECONDS] [TARGET-REGEX]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-30}"
only="${2:-.}"
"$root/deploy/install-deps.sh"
# -O1 and line tables only: what libFuzzer's documentation suggests, and the quickest build that
# still gives sanitizer reports with source lines.
cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRMPD_FUZZ=ON -DRMPD_FUZZ_SECONDS="$seconds" > /dev/null
cmake --build "$root/build-fuzz" -j "${RMPD_JOBS:-$(nproc)}" --target rmpd-fuzz-all
cd "$root/build-fuzz"
ctest --output-on-failure -j "${RMPD_FUZZ_JOBS:-6}" -R "fuzz\.($only)"
