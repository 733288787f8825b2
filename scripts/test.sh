#!/usr/bin/env bash
# Install what is missing, build, run every test (ctest). Long benchmarks are not part of it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "${WETMIX_BUILD:-$root/build}"
OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} ctest --output-on-failure -j "$(nproc)" --timeout 900
