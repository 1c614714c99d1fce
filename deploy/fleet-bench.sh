#!/usr/bin/env bash
# The fleet's scale-out measurement on this machine (loopback, a domain and discovery tag of its
# own), every figure from rmpd-loadgen against real rmpd-server processes:
#   1. one server: trivial-request round trip (overhead), then CPU-bound throughput on wallhole;
#   2. two servers: the same CPU-bound throughput (the ratio to 1. is the scale-out);
#   3. three servers: the same round trip, then 2,000 pipelined requests from 8 clients, each
#      answered once, the servers' requests_served adding up to 2,000;
#   4. three servers, one killed with SIGKILL a third of the way into 2,000 requests.
# Each server has one worker thread and one core (--threads 1 --cores 1): on a 2-core machine two
# servers are two cores' worth of planning.
#
#   ./deploy/fleet-bench.sh [--cpu-seconds S] [--overhead-requests N]    (after ./deploy/build.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${RMPD_BUILD_DIR:-$root/build}/bin"
domain="${RMPD_FLEET_DOMAIN:-96}"
cpu_seconds=20
overhead_requests=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --cpu-seconds) cpu_seconds="$2"; shift 2 ;;
    --overhead-requests) overhead_requests="$2"; shift 2 ;;
    *) echo "usage: $0 [--cpu-seconds S] [--overhead-requests N]" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d "${TMPDIR:-/tmp}/rmpd-fleet.XXXXXX")"
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds-loopback.xml,<Discovery><Tag>rmpd-fleet-$$</Tag></Discovery>"
declare -A pids=()

stop_all() {
  for id in "${!pids[@]}"; do
    kill -TERM "${pids[$id]}" 2>/dev/null || true
  done
  wait 2>/dev/null || true
  pids=()
}
cleanup() {
  local status=$?
  stop_all
  [ "$status" -ne 0 ] && echo "fleet-bench: failed (exit $status); logs in $work" >&2 || rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

start_fleet() {
  stop_all
  for i in $(seq 1 "$1"); do
    local id="fleet-$i"
    mkdir -p "$work/$id"
    "$bin/rmpd-server" --domain "$domain" --threads 1 --cores 1 --state-dir "$work/$id" --server-id "$id" \
      --queue-capacity 4096 --log-level warn >>"$work/$id.log" 2>&1 &
    pids[$id]=$!
  done
  # Every server listed, and a join delay (1 s) more.
  for _ in $(seq 1 100); do
    [ "$("$bin/rmpd" --domain "$domain" status --json 2>/dev/null | grep -o '"server_id"' | wc -l)" -eq "$1" ] && break
    sleep 0.2
  done
  sleep 1.5
}

loadgen() { "$bin/rmpd-loadgen" --domain "$domain" "$@"; }

echo "== 1 server"
start_fleet 1
loadgen --skip throughput,integrity --overhead-requests "$overhead_requests" \
  --cpu-scene wallhole --cpu-clients 4 --cpu-seconds "$cpu_seconds"
echo "== 2 servers"
start_fleet 2
loadgen --skip overhead,throughput,integrity --cpu-scene wallhole --cpu-clients 4 --cpu-seconds "$cpu_seconds"
echo "== 3 servers"
start_fleet 3
loadgen --skip throughput --overhead-requests "$overhead_requests" --integrity-requests 2000 --integrity-clients 8
echo "== 3 servers, fleet-2 killed (SIGKILL) a third of the way in"
start_fleet 3
# A budget that outlasts the failover (lease 3 s, settle 0.5 s): the requests the dead server held
# are planned again, not answered SERVER_LOST.
loadgen --skip overhead,throughput --budget 10 --integrity-requests 2000 --integrity-clients 8 --kill-pid "${pids[fleet-2]}"
unset 'pids[fleet-2]'
