#!/usr/bin/env bash
# Installs the Debian bookworm packages VesselMorph builds, tests and runs with (only the
# missing ones; nothing when all are present).
set -euo pipefail

packages=(
  cmake g++ make git
  paraview paraview-dev python3-paraview python3-numpy
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools libqt5xmlpatterns5-dev
  libhdf5-openmpi-dev libnetcdf-dev libopenmpi-dev openmpi-bin libgdal-dev libboost-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libtheora-dev libglew-dev libgl2ps-dev
  libutfcpp-dev libdouble-conversion-dev liblz4-dev liblzma-dev libeigen3-dev libexpat1-dev
  libfreetype-dev libjpeg-dev libpng-dev libtiff-dev zlib1g-dev libxml2-dev libx11-dev libxt-dev
  libgl-dev python3-dev python3-mpi4py nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libcgal-dev libtet1.5-dev
  xvfb xauth mesa-utils libgl1-mesa-dri
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
