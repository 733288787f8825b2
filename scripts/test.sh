#!/usr/bin/env bash
# Install what is missing, build, run every test (ctest). Long benchmarks are not part of it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "${WETMIX_BUILD:-$root/build}"
# Passive waiting: ctest runs two tests at once on two cores, and spinning OpenMP
# threads would wait for cores the other test holds.
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE} OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} ctest --output-on-failure -j "$(nproc)" --timeout 900
