#!/usr/bin/env bash
# Install lsgrain's build and test dependencies from Debian (12, bookworm) when missing.
# Runs apt-get only if a package is absent; needs root (or sudo). `--bench` adds the reference
# codes the benchmarks run beside ours (yade, for `lsgrain bench dem`).
set -euo pipefail
pkgs=(cmake make g++ pkg-config
      libopenvdb-dev libtbb-dev libeigen3-dev libassimp-dev libboost-iostreams-dev libimath-dev
      libcli11-dev nlohmann-json3-dev libtomlplusplus-dev catch2
      python3 python3-numpy python3-matplotlib libopenvdb-tools python3-openvdb
      meshlab xvfb xauth   # the MeshLab APSS comparison (tests/cli/meshlab_apss.sh)
      python3-vtk9)        # VTK's own reader checks our .vtp snapshots (tests/test_dem_vtk.cpp)
[ "${1:-}" = "--bench" ] && pkgs+=(yade)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "lsgrain setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
