#!/usr/bin/env bash
# Install tfsph's Debian 12 dependencies (if missing) and build it with CMake.
# Usage: tools/setup.sh [--debug] [--asan] [--no-install] [--build-dir DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_type=Release
asan=OFF
install=1
build_dir="$here/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --debug) build_type=Debug ;;
    --asan) asan=ON ;;
    --no-install) install=0 ;;
    --build-dir) shift; build_dir="$1" ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

packages=(
  build-essential cmake ninja-build pkg-config git
  openmpi-bin libopenmpi-dev
  petsc-dev
  libhdf5-openmpi-dev
  libeigen3-dev libyaml-cpp-dev
  libgtest-dev googletest libbenchmark-dev
  libtrilinos-zoltan-dev
  python3-numpy python3-h5py python3-matplotlib colord-data
)

if [ "$install" = 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup.sh: installing ${missing[*]}"
    sudo_cmd=""
    [ "$(id -u)" = 0 ] || sudo_cmd=sudo
    $sudo_cmd apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi

cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" -DTFSPH_ASAN="$asan"
cmake --build "$build_dir" -j "$(nproc)"
