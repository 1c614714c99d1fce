#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the demo need. Idempotent: does nothing
# (not even apt-get update) when all of them are present already.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libccd-dev libassimp-dev libeigen3-dev libqhull-dev
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler
  libspdlog-dev libgtest-dev
  ompl-demos
  iproute2
  chromium
  clang libclang-rt-14-dev
  liburdfdom-dev
  nlohmann-json3-dev
  libcli11-dev
)
# The viewer's build needs node and npm; any install of them will do (Debian's, or NodeSource's,
# which brings npm inside its nodejs package).
if ! command -v npm > /dev/null; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
