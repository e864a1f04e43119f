#!/usr/bin/env bash
# Installs every Debian 12 package the project needs. Idempotent: when all
# packages are already installed it returns at once without touching apt.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libmujoco-dev libqhull-dev libeigen3-dev
  libosmesa6-dev libegl-dev libgl1-mesa-dri
  libopencv-dev libceres-dev
  libavformat-dev libavcodec-dev libavutil-dev libswscale-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  gnuplot-nox ffmpeg
  clang libclang-rt-dev
  openmpi-bin libopenmpi-dev chromium
  libmujoco-samples libsdpa-dev libdsdp-dev
  python3-dev pybind11-dev python3-numpy python3-pytest
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages (${missing[*]}); run as root to install them" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
