#!/usr/bin/env bash
# The VTK-only configuration: builds the module, the CLI and the tests against Debian's VTK 9.1
# (libvtk9-dev) with no ParaView present, and runs the tests (-DTQM_USE_PARAVIEW=OFF; no plugin).
#
# libvtk9-dev cannot be installed beside python3-paraview, which the main build needs, so this runs in
# a Debian 12 chroot of its own (debootstrap), kept in $TQM_VTK_CHROOT (default
# /var/tmp/tqm-vtk91-chroot) and reused by later runs. The tracked sources (git ls-files) and
# ../shared/data, when present, are copied in, so the chroot never sees the main build. Needs root (or
# sudo) and Debian's package archive.
set -euo pipefail

top=$(cd "$(dirname "$0")/.." && pwd)
root=${TQM_VTK_CHROOT:-/var/tmp/tqm-vtk91-chroot}
mirror=${TQM_DEBIAN_MIRROR:-http://deb.debian.org/debian}
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

packages=(build-essential cmake libvtk9-dev libeigen3-dev libsuitesparse-dev libboost-graph-dev
  libgtest-dev libgmock-dev python3-dev xvfb xauth libgl1-mesa-dri)

# /proc inside the chroot: Java's post-installation script (libvtk9-dev pulls in a JDK), Mesa and
# ctest read it.
mounted=""
mountProc() { # $1: the chroot
  if ! mountpoint -q "$1/proc"; then
    $sudo mount -t proc proc "$1/proc" && mounted="$1/proc"
  fi
}
unmountProc() {
  if [ -n "$mounted" ]; then $sudo umount "$mounted"; mounted=""; fi
}
trap unmountProc EXIT

if [ ! -d "$root" ]; then
  if ! command -v debootstrap >/dev/null; then
    $sudo apt-get install -y -q debootstrap
  fi
  # Made under another name and renamed when complete, so an interrupted run starts again cleanly.
  partial="$root.partial"
  unmountProc
  if mountpoint -q "$partial/proc"; then $sudo umount "$partial/proc"; fi
  $sudo rm -rf "$partial"
  echo "vtk-only: making a Debian 12 chroot in $root (once)"
  $sudo debootstrap --variant=minbase bookworm "$partial" "$mirror" >/dev/null
  mountProc "$partial"
  $sudo chroot "$partial" apt-get install -y -q --no-install-recommends "${packages[@]}" >/dev/null
  unmountProc
  $sudo mv "$partial" "$root"
fi
mountProc "$root"

# Fresh copies of the tracked sources and of the shared data.
$sudo rm -rf "$root/tqm"
$sudo mkdir -p "$root/tqm/p"
(cd "$top" && git ls-files -z | xargs -0 tar -cf - --) | $sudo tar -xf - -C "$root/tqm/p"
if [ -d "$top/../shared/data" ]; then
  $sudo mkdir -p "$root/tqm/shared"
  $sudo cp -r "$top/../shared/data" "$root/tqm/shared/"
fi

$sudo chroot "$root" /bin/bash -c '
  set -euo pipefail
  cd /tqm
  cmake -S p -B build -DTQM_USE_PARAVIEW=OFF -DTQM_BUILD_BENCHMARKS=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3 > configure.log || { cat configure.log; exit 1; }
  grep "TemplateQuadMeshing: VTK" configure.log
  cmake --build build -j2 > build.log 2>&1 || { tail -50 build.log; exit 1; }
  xvfb-run -a ctest --test-dir build --output-on-failure -j2'
