#!/usr/bin/env bash
# Installs the Debian packages wetmix needs, only those that are missing.
# Usage: scripts/setup.sh [--with-peer] [--with-tsan]   (--with-peer adds LIGGGHTS for bench/;
# --with-tsan clang 14 for scripts/tsan.sh; OpenMPI is always there: compare over mpirun; LLVM's
# libomp too: the OpenMP runtime of the build, CMakeLists.txt)
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config
  libeigen3-dev libassimp-dev libembree-dev libosmesa6-dev libpng-dev libhdf5-dev
  libgtest-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev gnuplot-nox
  openmpi-bin libopenmpi-dev libomp-14-dev
  python3-h5py xz-utils)  # scripts/thin_frames.py and long_run.sh: runs carried across sessions
for option in "$@"; do
  case $option in
    --with-peer) packages+=(liggghts) ;;
    --with-tsan) packages+=(clang-14) ;;
    *) echo "setup: unknown option $option (--with-peer, --with-tsan)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
