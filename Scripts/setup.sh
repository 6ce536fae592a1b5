#!/usr/bin/env bash
# Installs every Debian package Mesh2Fab needs to build and test (idempotent,
# fast when everything is present), then configures and builds in ./build.
#
#   Scripts/setup.sh            install packages, configure, build
#   Scripts/setup.sh --deps     install packages only
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${MESH2FAB_BUILD_DIR:-$here/build}"

packages=(
  cmake g++ make pkg-config
  paraview paraview-dev python3-paraview
  libeigen3-dev libceres-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  nlohmann-json3-dev libcairo2-dev fonts-dejavu-core libcli11-dev libgtest-dev libbenchmark-dev
  xvfb xauth
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  libhdf5-openmpi-dev libnetcdf-dev libgdal-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev libtheora-dev
  libglew-dev libgl2ps-dev libdouble-conversion-dev libutfcpp-dev
  liblz4-dev liblzma-dev libtiff-dev libjpeg-dev libpng-dev libxml2-dev
  libexpat1-dev libfreetype-dev libopenmpi-dev python3-dev
  libx11-dev libgl-dev zlib1g-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "mesh2fab setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo_cmd=""
  if [ "$(id -u)" != "0" ]; then sudo_cmd="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "mesh2fab setup: all Debian packages present"
fi

if [ "${1:-}" = "--deps" ]; then
  exit 0
fi

cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}"
cmake --build "$build_dir" -j"$(nproc)"
