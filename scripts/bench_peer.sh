#!/usr/bin/env bash
# wetmix and LIGGGHTS 3.8 side by side on the mixer during rotation (docs/performance.md):
# the same prepared state (bench/bench_state.hpp), meshes, materials, Hertz + history + CDT
# rolling friction, time step and skin; 1 and 2 threads (wetmix) / MPI ranks (LIGGGHTS).
# Usage: scripts/bench_peer.sh [steps=2000]   WETMIX_BUILD=build dir (default build)
#        REPEAT=n (default 3): rounds, each running wetmix and LIGGGHTS back to back at 1 and
#        at 2 threads/ranks, so that both codes see the same machine load (the "median" of an
#        even count is the lower middle run).
#        SKIN=metres (default 0.0015, the case's 0.3 × the smallest diameter): both codes' skin.
#        FROM_CHECKPOINT=checkpoint.h5 of a cases/mixer run (e.g. long_runs/mixer_r12's, its
#        charge settled and the shaft turning after 7 s): both codes start from its particles
#        (scripts/bench_state_from_checkpoint.py) on the case's own timeline, instead of from
#        the default state (the shortened timeline at 0.35 s, the sand still settling).
# Needs liggghts and mpirun (scripts/setup.sh --with-peer). Prints every run's particle-steps
# per wall second and per CPU second (rank 0 / all threads), then per thread count the best
# and the median run of each code and their ratios. On a shared (virtual) machine the same
# binary's time swings by up to 50 % between minutes: the best of interleaved runs is the
# figure to quote, the median shows the spread (docs/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WETMIX_BUILD:-build}
steps=${1:-2000}
warmup=${WARMUP:-200}
repeat=${REPEAT:-3}
work=$build/bench_peer
states=$build/bench_states
mkdir -p "$work" "$states"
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
for tool in "$bench" liggghts mpirun; do
  command -v "$tool" > /dev/null || { echo "scripts/bench_peer.sh: $tool missing" >&2; exit 2; }
done
[[ $repeat =~ ^[1-9][0-9]*$ ]] || { echo "scripts/bench_peer.sh: REPEAT=$repeat" >&2; exit 2; }
uptime

# The state of scripts/bench.sh (the shipped physics on a shortened timeline), timed with the
# peer's model: CDT rolling friction, e = 0.051 where the case has 0.05 (LIGGGHTS needs e > 0.05).
timeline=(--set fill.sand.start=0.06 --set bodies.shaft.motion.0.start=0.2)
state=$states/mixer.data
until=0.35
if [[ -n ${FROM_CHECKPOINT:-} ]]; then
  timeline=()
  state=$states/mixer_from_checkpoint.data
  /usr/bin/python3 scripts/bench_state_from_checkpoint.py "$FROM_CHECKPOINT" "$state" \
    --case cases/mixer/case.toml
  until=$(sed -n '1s/.* time \([^ ]*\) .*/\1/p' "$state")
fi
peer=(--time-set model.rolling_friction.model=cdt
  --time-set interactions.sand-sand.restitution=0.051
  --time-set interactions.sand-wall.restitution=0.051)
skin=${SKIN:-0.0015}  # default: the case's, 0.3 × the smallest diameter (docs/case-format.md)
peer+=(--time-set "simulation.skin=$skin")
period=1.25  # 48 rpm
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$2"; }
: > "$work/wetmix.txt"
: > "$work/liggghts.txt"

run_wetmix() {  # threads [steps warmup]; the first call also prepares the state
  "$bench" cases/mixer/case.toml --label mixer_cdt --state "$state" --until "$until" \
    ${timeline[@]+"${timeline[@]}"} "${peer[@]}" --steps "${2:-$steps}" --warmup "${3:-$warmup}" --threads "$1" \
    --export-meshes "$work/meshes" | tee -a "$work/wetmix.txt"
}

run_liggghts() {  # ranks
  local ranks=$1 load loop seconds atoms cpu rate
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -f "$work/cpu_$ranks.txt"
  mpirun --allow-run-as-root --oversubscribe -np "$ranks" liggghts -in bench/peer/mixer.in \
    -var state "$state" -var meshes "$work/meshes" -var dt "$dt" -var skin "$skin" \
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
    "load=$load wall_s=$seconds cpu_s=$cpu particle_steps_per_s=$rate" |
    tee -a "$work/liggghts.txt"
}

# A first, untimed run prepares the state and the meshes and tells the time step.
dt=$(field dt "$(run_wetmix 1 20 0 | tail -1)")
: > "$work/wetmix.txt"
for ((r = 1; r <= repeat; ++r)); do
  for n in 1 2; do
    run_wetmix "$n"
    run_liggghts "$n"
  done
done

# Per thread count: the best (shortest wall time) and the median run of each code.
summary() {  # file key n -> "best_rate median_rate best_cpu"
  grep " $2=$3 " "$1" | awk '{ for (k = 1; k <= NF; ++k) { split($k, kv, "=");
      if (kv[1] == "wall_s") w = kv[2]; if (kv[1] == "cpu_s") c = kv[2];
      if (kv[1] == "particle_steps_per_s") p = kv[2] } print w, c, p }' |
    sort -g | awk '{ w[NR] = $1; c[NR] = $2; p[NR] = $3 }
      END { m = int((NR + 1) / 2); printf "%s %s %s %s\n", p[1], p[m], c[1], NR }'
}
for n in 1 2; do
  read -r wb wm wc nw <<< "$(summary "$work/wetmix.txt" threads "$n")"
  read -r lb lm lc nl <<< "$(summary "$work/liggghts.txt" ranks "$n")"
  awk -v n="$n" -v wb="$wb" -v wm="$wm" -v lb="$lb" -v lm="$lm" -v wc="$wc" -v lc="$lc" \
    -v runs="$nw" 'BEGIN {
      printf "%d thread(s)/rank(s), %d runs each: wetmix best %.3e median %.3e, liggghts best %.3e median %.3e particle-steps/s\n", n, runs, wb, wm, lb, lm;
      printf "ratio wetmix/liggghts at %d thread(s)/rank(s): %.2f best vs best, %.2f median vs median", n, wb / lb, wm / lm;
      if (n == 1) printf ", %.2f by CPU time of the best runs", lc / wc; printf "\n" }'
done
