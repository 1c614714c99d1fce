#!/usr/bin/env bash
# The main job, end to end on one machine: installs what is missing, builds, starts an rmpd-server on
# loopback (its own temporary state dir), uploads the built-in `wallhole` scene, plans through it with
# 4 parallel cRMPD instances, prints the result, draws the path (out/wallhole.svg: top and side views
# of the environment, the robot's path and a few of its poses; out/wallhole.html: the same in 3D, the
# robot animated along it) and stops the server on exit.
#
#   ./deploy/demo.sh              # domain 77; RMPD_DEMO_DOMAIN=N to choose another
#   ./deploy/demo.sh --no-build   # reuse the binaries of $RMPD_BUILD_DIR (default build/)
#   ./deploy/demo.sh --secure     # the same with DDS Security on (a PKI made by deploy/security/make-pki.sh
#                                 # in the temporary directory; the server as server-1, the upload as the
#                                 # operator, the plan as client-1); --no-build and --secure combine
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
domain="${RMPD_DEMO_DOMAIN:-77}"
out="$root/out"
build_dir="${RMPD_BUILD_DIR:-$root/build}"

build=1
secure=0
for arg in "$@"; do
  case "$arg" in
    --no-build) build=0 ;;
    --secure) secure=1 ;;
    *) echo "usage: $0 [--no-build] [--secure]" >&2; exit 2 ;;
  esac
done
if [ "$build" -eq 1 ]; then
  "$root/deploy/install-deps.sh"
  "$root/deploy/build.sh"
  build_dir="$root/build"
fi

bin="$build_dir/bin"
work="$(mktemp -d "${TMPDIR:-/tmp}/rmpd-demo.XXXXXX")"
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds-loopback.xml"
server_pid=""

stop_server() {
  local status=$?
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  if [ "$status" -ne 0 ] && [ -f "$work/server.log" ]; then
    echo "demo: failed (exit $status); the server's log:" >&2
    tail -n 40 "$work/server.log" >&2
  fi
  rm -rf "$work"
  exit "$status"
}
trap stop_server EXIT
trap 'exit 130' INT TERM

mkdir -p "$out"
server_security=()
operator=()
robot=()
if [ "$secure" -eq 1 ]; then
  echo "== DDS Security: identities in $work/pki"
  "$root/deploy/security/make-pki.sh" "$work/pki"
  server_security=(--security "$work/pki/server-1")
  operator=(--security "$work/pki/operator")
  robot=(--security "$work/pki/client-1")
fi
echo "== starting rmpd-server on loopback, DDS domain $domain"
"$bin/rmpd-server" --domain "$domain" --threads 2 --state-dir "$work/state" "${server_security[@]}" \
  >"$work/server.log" 2>&1 &
server_pid=$!
"$bin/rmpd" --domain "$domain" "${operator[@]}" status --wait 30

echo "== uploading builtin:wallhole"
"$bin/rmpd" --domain "$domain" "${operator[@]}" scene put builtin:wallhole --wait 60

echo "== planning on wallhole with 4 parallel instances"
"$bin/rmpd" --domain "$domain" "${robot[@]}" plan --scene wallhole --instances 4 --time 20 --seed 1 \
  --out "$out/wallhole.path"

"$bin/rmpd-render" builtin:wallhole "$out/wallhole.path" "$out/wallhole.svg" \
  --title "wallhole: rmpd plan --instances 4 (seed 1)"
"$bin/rmpd" view builtin:wallhole "$out/wallhole.path" --out "$out/wallhole.html"
echo "== wrote $out/wallhole.svg (picture of the path), $out/wallhole.html (3D viewer: open it in a browser,"
echo "   no network needed) and $out/wallhole.path (OMPL matrix format)"
