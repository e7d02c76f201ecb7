#!/usr/bin/env bash
# Installs the Debian 12 packages autopath builds and runs with; does nothing when they are all there.
# Idempotent: `dpkg-query` decides what is missing, and only that is installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libqhull-dev            # libqhull-dev: mujoco's CMake target needs it (DEPENDENCIES trap 1)
  libeigen3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-dev
  coinor-libipopt-dev
  libosmesa6-dev
  ffmpeg libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpugixml-dev libgeographiclib-dev
  libcairo2-dev libpng-dev libnanoflann-dev
  libplplot-dev plplot-driver-cairo     # the bench charts; the driver gives PLplot its pngcairo device
  libgtest-dev libgmock-dev libbenchmark-dev
  iproute2
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
