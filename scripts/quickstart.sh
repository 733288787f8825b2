#!/usr/bin/env bash
# The main job: install what is missing, build, run the quickstart mixer case.
# Writes runs/quickstart/{particles.h5,particles.xdmf,summary.json,frames/}.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
"$root/build/wetmix" run "$root/cases/quickstart/case.toml" --output "$root/runs/quickstart"
echo "quickstart: outputs in $root/runs/quickstart" >&2
