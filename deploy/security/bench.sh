#!/usr/bin/env bash
# What DDS Security costs: one rmpd-server and rmpd-loadgen on loopback, first without security, then
# with it (a PKI made by make-pki.sh in a temporary directory; loadgen as the operator): the
# trivial-request round trip (p50/p99 over N sequential requests) and the upload of OMPL.app's
# Apartment until the server reports it ready.
#
#   deploy/security/bench.sh [--overhead-requests N] [--apartment PATH/Apartment.cfg]   (after deploy/build.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${RMPD_BUILD_DIR:-$root/build}/bin"
domain="${RMPD_SECURITY_BENCH_DOMAIN:-95}"
requests=1000
apartment="$root/../shared/omplapp/3D/Apartment.cfg"
while [ $# -gt 0 ]; do
  case "$1" in
    --overhead-requests) requests="$2"; shift 2 ;;
    --apartment) apartment="$2"; shift 2 ;;
    *) echo "usage: $0 [--overhead-requests N] [--apartment FILE.cfg]" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d "${TMPDIR:-/tmp}/rmpd-security-bench.XXXXXX")"
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds-loopback.xml,<Discovery><Tag>rmpd-security-bench-$$</Tag></Discovery>"
server_pid=""
cleanup() {
  local status=$?
  [ -n "$server_pid" ] && kill -TERM "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null || true
  [ "$status" -ne 0 ] && echo "security bench: failed (exit $status); logs in $work" >&2 || rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
"$root/deploy/security/make-pki.sh" "$work/pki" >/dev/null
upload=()
[ -f "$apartment" ] && upload=(--apartment "$apartment")

run() {  # label, then the security arguments of server and loadgen (none, or an identity each)
  local label="$1" server_security="$2" client_security="$3"
  rm -rf "$work/state"
  # shellcheck disable=SC2086
  "$bin/rmpd-server" --domain "$domain" --threads 2 --state-dir "$work/state" --log-level warn $server_security \
    >>"$work/server.log" 2>&1 &
  server_pid=$!
  echo "== $label"
  # shellcheck disable=SC2086
  "$bin/rmpd-loadgen" --domain "$domain" $client_security --skip throughput,integrity \
    --overhead-requests "$requests" "${upload[@]}"
  kill -TERM "$server_pid"; wait "$server_pid" || true; server_pid=""
}
run "without DDS Security" "" ""
run "with DDS Security (server-1, operator)" "--security $work/pki/server-1" "--security $work/pki/operator"
