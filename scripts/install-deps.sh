#!/bin/sh
# Installs the Debian bookworm packages MRNav needs to build, test and render.
# Idempotent: does nothing when every package is already present.
# Never installs python3-vtk9 or libvtk9-dev: they conflict with python3-paraview.
set -eu

PACKAGES="
  build-essential cmake make git pkg-config clang-format
  clang libclang-rt-14-dev
  paraview paraview-dev python3-paraview python3-mpi4py python3-numpy python3-scipy
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  qtbase5-dev libqt5opengl5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  libhdf5-openmpi-dev libopenmpi-dev openmpi-bin libutfcpp-dev libdouble-conversion-dev
  libogg-dev libtheora-dev libboost-dev libexpat1-dev libfreetype-dev
  libgdal-dev libgl2ps-dev libglew-dev libjpeg-dev liblz4-dev liblzma-dev
  libxml2-dev libnetcdf-dev libgl-dev libpng-dev libtiff-dev libx11-dev
  libxt-dev zlib1g-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libavdevice-dev libswresample-dev
  libprotobuf-dev protobuf-compiler libpugixml-dev libopenigtlink-dev libjsoncpp-dev libcgns-dev libsqlite3-dev libproj-dev
  xvfb xauth x11-apps x11-utils imagemagick
"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-deps: all Debian packages present"
  exit 0
fi

echo "install-deps: installing:$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
  else
    echo "install-deps: need root or sudo to install:$missing" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# shellcheck disable=SC2086
$SUDO apt-get install -y -q --no-install-recommends $missing
