#!/usr/bin/env bash
# Installs every build and test dependency of sinew from Debian's packages.
# Safe to run again: when everything is present it does nothing.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libtinyxml2-dev
  coinor-libipopt-dev coinor-libclp-dev
  libgtest-dev libbenchmark-dev
  libimgui-dev libglfw3-dev libgl-dev libstb-dev
  xvfb xauth libgl1-mesa-dri
  python3-matplotlib python3-numpy
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-pandas python3-dask python3-distributed
  libmujoco-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
