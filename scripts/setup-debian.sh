#!/usr/bin/env bash
# Installs the Debian 12 packages autopath builds, runs and tests with; does nothing when they are all
# there. Idempotent: `dpkg-query` decides what is missing, and only that is installed.
# Assumes only Debian 12 with apt and a reachable package archive; `make check-fresh` proves it on a
# minimal root. This list is the project's one list of packages: `--list` prints it, one a line, and the
# ctest test package_list fails when CMake finds a library that the list does not install.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libqhull-dev            # libqhull-dev: mujoco's CMake target needs it (DEPENDENCIES trap 1)
  libeigen3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-dev
  coinor-libipopt-dev liblapack-dev libblas-dev   # ipopt.pc links -llapack -lblas; its -dev does not pull them
  libosmesa6-dev
  ffmpeg libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpugixml-dev libgeographiclib-dev
  libcairo2-dev libpng-dev libnanoflann-dev
  libplplot-dev plplot-driver-cairo     # the bench charts; the driver gives PLplot its pngcairo device
  libgtest-dev libgmock-dev libbenchmark-dev
  iproute2                              # `ip netns` for the DBW link test over a veth pair
  slurm-wlm munge                       # suite runs as Slurm job arrays: scripts/slurm-local.sh's private cluster
  chromium                              # the review page's test in headless Chromium (tests/suite/page_test.cc)
  libxml2-utils                         # xmllint: the suite's JUnit XML against tests/suite/data/junit.xsd
)

if [ "${1:-}" = --list ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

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
