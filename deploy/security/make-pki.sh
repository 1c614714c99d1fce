#!/usr/bin/env bash
# Writes the DDS Security material of one rmpd deployment (openssl only; Cyclone's built-in
# PKI-DH authentication, access control and AES-GCM crypto plugins use it):
#   DIR/ca/                     the identity CA and the permissions CA (kept: re-running adds identities
#                               without invalidating those already issued)
#   DIR/governance.xml, .p7s    every rmpd topic access-controlled and encrypted, discovery and
#                               liveliness protected, no unauthenticated participant
#   DIR/permissions.xml, .p7s   one grant per identity, the roles below
#   DIR/<name>/                 one identity each: identity.pem, identity_key.pem, identity_ca.pem,
#                               permissions_ca.pem, governance.p7s, permissions.p7s
# Roles: server-K reads requests, cancels, scenes, claims and statuses and writes results (in any
# client's partition), statuses, claims and scenes (it re-publishes what it holds); client-K writes
# its requests and cancels in its own partition only (rmpd.request.client-K: servers ignore a request
# or cancel for another client) and reads statuses and only the results in its own partition
# (rmpd.client.client-K: no robot reads another's paths); operator is a client that may also
# publish Scenes. A client's id on the wire is its identity's name (rmpd --security DIR/client-1).
#
#   deploy/security/make-pki.sh DIR [--servers N] [--clients N]     (defaults: 1 server, 2 clients)
# Revoking an identity: remove its grant (re-run with fewer --clients, or edit permissions.xml and
# re-sign it as below) and hand every remaining participant the new permissions.p7s.
set -euo pipefail
dir="${1:?usage: make-pki.sh DIR [--servers N] [--clients N]}"
shift
servers=1
clients=2
while [ $# -gt 0 ]; do
  case "$1" in
    --servers) servers="$2"; shift 2 ;;
    --clients) clients="$2"; shift 2 ;;
    *) echo "make-pki.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
command -v openssl >/dev/null || { echo "make-pki.sh: openssl is not installed" >&2; exit 1; }
mkdir -p "$dir/ca"
ca="$dir/ca"
days=3650

make_ca() {  # name
  [ -f "$ca/$1.pem" ] && return
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days "$days" \
    -subj "/CN=rmpd $1/O=rmpd" -keyout "$ca/$1_key.pem" -out "$ca/$1.pem" 2>/dev/null
}
make_ca identity_ca
make_ca permissions_ca

names=()
for i in $(seq 1 "$servers"); do names+=("server-$i"); done
for i in $(seq 1 "$clients"); do names+=("client-$i"); done
names+=(operator)

topics() { for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done; }
rule() {  # publish|subscribe partition topics...: one rule element of a grant
  local kind="$1" partition="$2"; shift 2
  echo "        <$kind>"
  echo "          <topics>"; topics "$@"; echo "          </topics>"
  if [ -n "$partition" ]; then echo "          <partitions><partition>$partition</partition></partitions>"; fi
  echo "        </$kind>"
}
grant() {  # name
  local name="$1"
  cat <<GRANT
    <grant name="$name">
      <subject_name>CN=$name,O=rmpd</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2035-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
GRANT
  case "$name" in
    server-*)
      rule publish "" rmpd_ServerStatus rmpd_Claim rmpd_Scene
      rule publish "rmpd.client.*" rmpd_PlanResult rmpd_PlanFeedback
      rule subscribe "" rmpd_Scene rmpd_Claim rmpd_ServerStatus
      rule subscribe "rmpd.request.*" rmpd_PlanRequest rmpd_Cancel ;;
    *)
      # Its requests and cancels only in its own partition: servers take that as who sent them.
      rule publish "rmpd.request.$name" rmpd_PlanRequest rmpd_Cancel
      if [ "$name" = operator ]; then rule publish "" rmpd_Scene; fi
      rule subscribe "" rmpd_ServerStatus
      rule subscribe "rmpd.client.$name" rmpd_PlanResult rmpd_PlanFeedback ;;
  esac
  cat <<GRANT
      </allow_rule>
      <default>DENY</default>
    </grant>
GRANT
}

cat >"$dir/governance.xml" <<'GOV'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>rmpd_*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
GOV
{
  cat <<'HEAD'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
HEAD
  for name in "${names[@]}"; do grant "$name"; done
  echo "  </permissions>"
  echo "</dds>"
} >"$dir/permissions.xml"

sign() {  # document
  openssl smime -sign -in "$dir/$1.xml" -text -out "$dir/$1.p7s" \
    -signer "$ca/permissions_ca.pem" -inkey "$ca/permissions_ca_key.pem"
}
sign governance
sign permissions

for name in "${names[@]}"; do
  out="$dir/$name"
  mkdir -p "$out"
  if [ ! -f "$out/identity.pem" ]; then
    openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj "/CN=$name/O=rmpd" \
      -keyout "$out/identity_key.pem" -out "$out/identity.csr" 2>/dev/null
    openssl x509 -req -in "$out/identity.csr" -CA "$ca/identity_ca.pem" -CAkey "$ca/identity_ca_key.pem" \
      -CAcreateserial -days "$days" -out "$out/identity.pem" 2>/dev/null
    rm -f "$out/identity.csr"
    chmod 600 "$out/identity_key.pem"
  fi
  cp "$ca/identity_ca.pem" "$out/identity_ca.pem"
  cp "$ca/permissions_ca.pem" "$out/permissions_ca.pem"
  cp "$dir/governance.p7s" "$dir/permissions.p7s" "$out/"
done
echo "make-pki.sh: identities ${names[*]} in $dir"
