#!/usr/bin/env bash
# Installs the Debian 12 packages that TemplateQuadMeshing builds, tests and renders with.
# Idempotent: packages already present are left alone. Needs root (or sudo).
#
# The main configuration builds against ParaView 5.11's own VTK (9.2), so that the module, the CLI, the tests
# and the ParaView plugin share one VTK. Debian's libvtk9-dev cannot be installed beside python3-paraview, so
# it is deliberately not in this list.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config
  # ParaView SDK with its VTK 9.2, and what its CMake config needs but does not pull in
  paraview paraview-dev python3-paraview python3-dev
  mpi-default-dev libdouble-conversion-dev liblz4-dev liblzma-dev libutfcpp-dev libexpat1-dev
  libfreetype-dev libglew-dev libgl2ps-dev libpng-dev libjpeg-dev libtiff-dev zlib1g-dev libxml2-dev
  libx11-dev libxt-dev libgl-dev
  # numerics and graphs
  libeigen3-dev libsuitesparse-dev libboost-graph-dev
  # optimised BLAS for CHOLMOD's supernodal factorization; serial, so results do not depend on threads
  libopenblas0-serial
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # offscreen rendering
  xvfb xauth libgl1-mesa-dri mesa-utils
)

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
