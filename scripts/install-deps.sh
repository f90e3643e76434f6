#!/usr/bin/env bash
# Installs the Debian packages packsim builds and runs with (Debian 12). Needs root or sudo.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev libassimp-dev libtomlplusplus-dev libcli11-dev
  nlohmann-json3-dev libgtest-dev libnanoflann-dev voro++-dev
  libqhull-dev                # src/geometry/convex_hull.cpp: the containers' hulls
  libbenchmark-dev
  libosmesa6-dev libpng-dev   # render/: offscreen OpenGL (no display or GPU) and PNG
  gnuplot-nox ffmpeg          # run time only: packsim figures, the MP4 of [render] frames
  pybind11-dev python3-dev python3-numpy   # python/: the packsim module (docs/python.md)
  python3-pytest python3-matplotlib        # its tests and examples/nb_sweep.py
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages are installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
