#!/usr/bin/env bash
# Configures and builds into build/ (Release). Used by test.sh and demo.sh. RMPD_WERROR=ON makes the
# project's warnings errors (test.sh sets it, so CI fails on a warning).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${RMPD_JOBS:-$(nproc)}"
# The viewer's npm packages (three.js, esbuild), exactly as locked; again only when the lock changed.
if [ ! -d "$root/viewer/node_modules" ] || [ "$root/viewer/package-lock.json" -nt "$root/viewer/node_modules/.package-lock.json" ]; then
  (cd "$root/viewer" && npm ci --no-audit --no-fund)
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DRMPD_WERROR="${RMPD_WERROR:-OFF}"
cmake --build "$root/build" -j "$jobs"
