#!/usr/bin/env bash
# The shipped-case benchmarks (bench/README.md, docs/performance.md): the mixer during rotation
# and the pebble angle-of-repose case during the lift, each on 1 and 2 threads, one line per run.
# Usage: scripts/bench.sh [steps=1000]      WETMIX_BUILD=build dir (default build)
# The first call prepares the states (minutes); later calls reuse them from $WETMIX_BUILD/bench_states.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WETMIX_BUILD:-build}
steps=${1:-1000}
states=$build/bench_states
mkdir -p "$states"
# Spinning at the barriers, as LIGGGHTS's MPI ranks poll: passive waiting puts the threads to
# sleep at every barrier and costs two threads 12-20 % on the mixer, 2x on the 740-pebble case,
# on free cores (docs/performance.md, session 20). On a busy machine set OMP_WAIT_POLICY=PASSIVE.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-ACTIVE}
# Each thread kept on its own core, as HPC users run OpenMP codes (and mpirun binds ranks):
# unbound, the scheduler moved the two threads between the vCPUs, ~4 % of a two-thread step
# (docs/performance.md, session 21). Places are hardware threads, spread: one per core on an SMT
# machine too, and libomp reads this VM's two vCPUs as one core's two threads (session 28).
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
bench=$build/bench/wetmix_bench_case
[[ -x $bench ]] || { echo "scripts/bench.sh: $bench missing (build first)" >&2; exit 2; }
uptime

# Mixer: pebbles at t = 0, sand at 0.06 s (the shipped case: 1 s), the shaft turning from 0.2 s
# (shipped: 7 s); timed from 0.35 s, the blades 43° into their turn.
"$bench" cases/mixer/case.toml --label mixer --state "$states/mixer.data" --until 0.35 \
  --set fill.sand.start=0.06 --set bodies.shaft.motion.0.start=0.2 \
  --steps "$steps" --threads 1,2

# Angle of repose: the tube lifted from 0.15 s (shipped: 0.5 s); timed from 0.2 s, mid-lift.
"$bench" cases/repose_pebble/case.toml --label repose_pebble --state "$states/repose_pebble.data" \
  --until 0.2 --set bodies.tube.motion.0.start=0.15 --set bodies.tube.motion.0.stop=1.15 \
  --steps "$((steps * 10))" --threads 1,2
