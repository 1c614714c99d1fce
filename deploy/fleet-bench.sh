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
# --netns (root): the servers in one network namespace, rmpd-loadgen and the CLI in another, joined
# by a veth pair (10.232.0.1 and .2, made and removed here), on deploy/cyclonedds-lan.xml pinned
# to each side's interface: real cross-host DDS traffic instead of loopback.
#
#   ./deploy/fleet-bench.sh [--netns] [--cpu-seconds S] [--overhead-requests N]  (after ./deploy/build.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${RMPD_BUILD_DIR:-$root/build}/bin"
domain="${RMPD_FLEET_DOMAIN:-96}"
cpu_seconds=20
overhead_requests=1000
netns=0
while [ $# -gt 0 ]; do
  case "$1" in
    --cpu-seconds) cpu_seconds="$2"; shift 2 ;;
    --overhead-requests) overhead_requests="$2"; shift 2 ;;
    --netns) netns=1; shift ;;
    *) echo "usage: $0 [--netns] [--cpu-seconds S] [--overhead-requests N]" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d "${TMPDIR:-/tmp}/rmpd-fleet.XXXXXX")"
declare -A pids=()
server_side=()   # the command prefix that runs a server (in its namespace)
client_side=()
server_config=()
client_config=()
if [ "$netns" -eq 1 ]; then
  ns_srv="rmpd-fleet-$$-srv"; ns_cli="rmpd-fleet-$$-cli"
  ip netns add "$ns_srv"; ip netns add "$ns_cli"
  ip link add "rf$$s" type veth peer name "rf$$c"
  ip link set "rf$$s" netns "$ns_srv"; ip link set "rf$$c" netns "$ns_cli"
  ip -n "$ns_srv" addr add 10.232.0.1/24 dev "rf$$s"; ip -n "$ns_cli" addr add 10.232.0.2/24 dev "rf$$c"
  for ns in "$ns_srv" "$ns_cli"; do ip -n "$ns" link set lo up; done
  ip -n "$ns_srv" link set "rf$$s" up; ip -n "$ns_cli" link set "rf$$c" up
  for side in s c; do
    sed -e "s|<NetworkInterface autodetermine=\"true\"/>|<NetworkInterface name=\"rf$$$side\"/>|" \
        -e "s|<Discovery>|<Discovery><Tag>rmpd-fleet-$$</Tag>|" "$root/deploy/cyclonedds-lan.xml" >"$work/lan-$side.xml"
  done
  server_side=(ip netns exec "$ns_srv"); client_side=(ip netns exec "$ns_cli")
  server_config=(--config "$work/lan-s.xml"); client_config=(--config "$work/lan-c.xml")
else
  export CYCLONEDDS_URI="file://$root/deploy/cyclonedds-loopback.xml,<Discovery><Tag>rmpd-fleet-$$</Tag></Discovery>"
fi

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
  if [ "$netns" -eq 1 ]; then ip netns del "$ns_srv" 2>/dev/null || true; ip netns del "$ns_cli" 2>/dev/null || true; fi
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
    "${server_side[@]}" "$bin/rmpd-server" --domain "$domain" "${server_config[@]}" --threads 1 --cores 1 \
      --state-dir "$work/$id" --server-id "$id" --queue-capacity 4096 --log-level warn >>"$work/$id.log" 2>&1 &
    pids[$id]=$!
  done
  # Every server listed, and a join delay (1 s) more.
  for _ in $(seq 1 100); do
    [ "$("${client_side[@]}" "$bin/rmpd" --domain "$domain" "${client_config[@]}" status --json 2>/dev/null |
         grep -o '"server_id"' | wc -l)" -eq "$1" ] && break
    sleep 0.2
  done
  sleep 1.5
}

loadgen() { "${client_side[@]}" "$bin/rmpd-loadgen" --domain "$domain" "${client_config[@]}" "$@"; }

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
