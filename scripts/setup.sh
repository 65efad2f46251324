#!/usr/bin/env bash
# Install lsgrain's build and test dependencies from Debian (12, bookworm) when missing.
# Runs apt-get only if a package is absent; needs root (or sudo). `--bench` adds the reference
# codes the benchmarks run beside ours (yade, for `lsgrain bench dem`); `--sanitize` adds clang and
# its sanitizer and libFuzzer runtimes (scripts/sanitize.sh).
set -euo pipefail
pkgs=(cmake make g++ pkg-config
      libopenvdb-dev libtbb-dev libeigen3-dev libassimp-dev libboost-iostreams-dev libimath-dev
      libcli11-dev nlohmann-json3-dev libtomlplusplus-dev catch2 zlib1g-dev
      python3 python3-numpy python3-matplotlib libopenvdb-tools python3-openvdb
      pybind11-dev python3-dev python3-pytest   # the Python module and its tests (docs/python.md)
      meshlab xvfb xauth   # the MeshLab APSS comparison (tests/cli/meshlab_apss.sh)
      liggghts libliggghts-dev openmpi-bin libopenmpi-dev   # lsgrain-liggghts and its tests (docs/scale-out.md)
      )
# VTK's own reader checks our .vtp snapshots (tests/test_dem_vtk.cpp). Debian's python3-vtk9
# conflicts with python3-paraview: where ParaView's Python is installed, its VTK is used instead.
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
installed python3-paraview || pkgs+=(python3-vtk9)
[ "${1:-}" = "--bench" ] && pkgs+=(yade)
[ "${1:-}" = "--sanitize" ] && pkgs+=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do installed "$p" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "lsgrain setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  # Never remove what the user has: apt would silently drop a conflicting package. Ask apt first
  # what it would remove, and stop with the names instead.
  removed=$(DEBIAN_FRONTEND=noninteractive $sudo apt-get install -s --no-install-recommends "${missing[@]}" | awk '/^Remv /{print $2}' | tr '\n' ' ')
  if [ -n "$removed" ]; then
    echo "lsgrain setup: error: installing ${missing[*]} would remove ${removed}; not done. Install the missing packages by hand, choosing what to keep." >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends --no-remove "${missing[@]}"
fi
