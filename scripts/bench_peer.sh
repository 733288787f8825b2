#!/usr/bin/env bash
# wetmix and LIGGGHTS 3.8 side by side on the mixer during rotation (docs/performance.md):
# the same prepared state (bench/bench_state.hpp), meshes, materials, Hertz + history + CDT
# rolling friction, time step and skin; 1 and 2 threads (wetmix) / MPI ranks (LIGGGHTS).
# Usage: scripts/bench_peer.sh [steps=2000]   WETMIX_BUILD=build dir (default build)
# Needs liggghts and mpirun (scripts/setup.sh --with-peer). Prints, per code and thread count,
# particle-steps per wall second and per CPU second (rank 0 / all threads), and the ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WETMIX_BUILD:-build}
steps=${1:-2000}
warmup=${WARMUP:-200}
work=$build/bench_peer
states=$build/bench_states
mkdir -p "$work" "$states"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
bench=$build/bench/wetmix_bench_case
for tool in "$bench" liggghts mpirun; do
  command -v "$tool" > /dev/null || { echo "scripts/bench_peer.sh: $tool missing" >&2; exit 2; }
done
uptime

# The state of scripts/bench.sh (the shipped physics on a shortened timeline), timed with the
# peer's model: CDT rolling friction, e = 0.051 where the case has 0.05 (LIGGGHTS needs e > 0.05).
timeline=(--set fill.sand.start=0.06 --set bodies.shaft.motion.0.start=0.2)
peer=(--time-set model.rolling_friction.model=cdt
  --time-set interactions.sand-sand.restitution=0.051
  --time-set interactions.sand-wall.restitution=0.051)
"$bench" cases/mixer/case.toml --label mixer_cdt --state "$states/mixer.data" --until 0.35 \
  "${timeline[@]}" "${peer[@]}" --steps "$steps" --warmup "$warmup" --threads 1,2 \
  --export-meshes "$work/meshes" | tee "$work/wetmix.txt"

field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$2"; }
dt=$(field dt "$(sed -n 1p "$work/wetmix.txt")")
skin=0.0015  # the case's default skin, 0.3 × the smallest diameter (docs/case-format.md)
period=1.25  # 48 rpm

for ranks in 1 2; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -f "$work/cpu_$ranks.txt"
  mpirun --allow-run-as-root --oversubscribe -np "$ranks" liggghts -in bench/peer/mixer.in \
    -var state "$states/mixer.data" -var meshes "$work/meshes" -var dt "$dt" -var skin "$skin" \
    -var period "$period" -var warmup "$warmup" -var steps "$steps" \
    -var cpumark bench/peer/cpu_mark.sh -var cpufile "$work/cpu_$ranks.txt" \
    -log "$work/liggghts_$ranks.log" -screen "$work/liggghts_$ranks.screen"
  # The timed run's "Loop time of T on P procs for N steps with A atoms".
  loop=$(grep "^Loop time" "$work/liggghts_$ranks.log" | tail -1)
  seconds=$(awk "{print \$4}" <<< "$loop")
  atoms=$(sed -n "s/.* with \([0-9]*\) atoms.*/\1/p" <<< "$loop")
  cpu=$(awk 'NR == 1 {a = $1} NR == 2 {printf "%.3f", $1 - a}' "$work/cpu_$ranks.txt")
  rate=$(awk -v a="$atoms" -v n="$steps" -v s="$seconds" 'BEGIN{printf "%.3e", a*n/s}')
  echo "bench=mixer_cdt code=liggghts particles=$atoms ranks=$ranks dt=$dt steps=$steps" \
    "load=$load wall_s=$seconds cpu_s_rank0=$cpu particle_steps_per_s=$rate" |
    tee -a "$work/liggghts.txt"
  ours=$(sed -n "${ranks}p" "$work/wetmix.txt")
  awk -v a="$(field particle_steps_per_s "$ours")" -v b="$rate" -v n="$ranks" \
    -v ca="$(field cpu_s "$ours")" -v cb="$cpu" \
    'BEGIN { printf "ratio wetmix/liggghts at %d thread(s)/rank(s): %.2f by wall time", n, a / b;
             if (n == 1) printf ", %.2f by CPU time", cb / ca; printf "\n" }'
done
