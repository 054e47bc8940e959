#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# Installs the Debian 12 packages MedialABC needs and builds it (Release) into build/.
# Idempotent: apt-get skips what is installed, CMake rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libvtk9-dev libcgal-dev libtet1.5-dev libeigen3-dev
          libgmp-dev libmpfr-dev libboost-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
          python3-vtk9 python3-numpy python3-pytest python3-jsonschema python3-matplotlib xvfb xauth poppler-utils
          qtbase5-dev libqt5opengl5-dev libvtk9-qt-dev libgl1-mesa-dri libinsighttoolkit5-dev
          libopenmesh-dev snakemake)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build -j"$(nproc)"
