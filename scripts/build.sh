#!/usr/bin/env bash
# Configures and builds wetmix into build/ (or $WETMIX_BUILD). Extra args go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${WETMIX_BUILD:-$root/build}
werror=OFF; [[ -n "${CI:-}" ]] && werror=ON
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWETMIX_WERROR=$werror "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
