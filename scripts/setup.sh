#!/usr/bin/env bash
# Installs every Debian package hydrofrac needs to build, test and plot. Idempotent: quiet
# and quick when everything is there already.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libzmq3-dev cppzmq-dev libflatbuffers-dev flatbuffers-compiler
  libhdf5-dev hdf5-tools libtomlplusplus-dev libcli11-dev
  libgtest-dev libbenchmark-dev libstb-dev libgmsh-dev
  python3 python3-numpy python3-matplotlib python3-h5py
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "hydrofrac setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "hydrofrac setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
