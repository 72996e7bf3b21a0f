#!/usr/bin/env bash
# Installs the Debian 12 packages mrpt_gbaram needs and builds it in ./build.
# Runs apt-get as root, or through sudo when not root.
# Two settings for .ci/run (users leave them unset):
#   GBARAM_EXTRA_PACKAGES  more Debian packages for the same apt-get call;
#   GBARAM_BUILD_TARGETS   build only these targets (default: everything).
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake g++ make pkg-config lld \
  libmrpt-slam-dev libmrpt-maps-dev libmrpt-obs-dev libmrpt-graphslam-dev \
  libmrpt-io-dev libmrpt-img-dev libmrpt-opengl-dev libmrpt-hwdrivers-dev libmrpt-gui-dev \
  mrpt-common \
  libeigen3-dev libboost-graph-dev libgtest-dev libbenchmark-dev zlib1g-dev \
  libcli11-dev nlohmann-json3-dev libceres-dev \
  mrpt-apps python3-networkx graphviz \
  xvfb xauth libgl1-mesa-dri libegl-mesa0 ${GBARAM_EXTRA_PACKAGES:-} > /dev/null
# lld: the linker (cmake/Linker.cmake; 5 times faster than GNU ld here).
# xvfb, xauth (xvfb-run) and Mesa's software OpenGL / EGL: the gbaram-view
# tests open its window on a virtual X server and render offscreen.
# mrpt-apps (rawlog-edit, observations2map, ros-map-yaml2mrpt) and
# python3-networkx, graphviz (neato): the tests open the outputs with the tools the README names.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
targets=()
for t in ${GBARAM_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build build -j"$(nproc)" "${targets[@]}"
