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
# The multi-threaded tests again under ThreadSanitizer (clang 14 + Archer, ~2 min on 2 cores):
# kept in the test command so that a data race, or code clang cannot build, fails CI.
# WETMIX_SKIP_TSAN=1 leaves it out.
if [[ ${WETMIX_SKIP_TSAN:-0} != 1 ]]; then "$root/scripts/tsan.sh"; fi
