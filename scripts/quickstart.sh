#!/usr/bin/env bash
# The main job: install what is missing, build, run the quickstart mixer case.
# Writes runs/quickstart/{particles.h5,particles.xdmf,summary.json,frames/}.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
# OpenMP threads that spin at barriers lose whole scheduler slices when another job holds
# a core (the quickstart took 15 min instead of about one on a 2-core machine with one core
# busy); passive waiting costs two threads 12-20 % on free cores (docs/performance.md).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
"$root/build/wetmix" run "$root/cases/quickstart/case.toml" --output "$root/runs/quickstart"
echo "quickstart: outputs in $root/runs/quickstart" >&2
