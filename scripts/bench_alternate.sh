#!/usr/bin/env bash
# Alternating A/B timing on a quiet machine (docs/performance.md, sessions 21-22): the mixer
# benchmark of scripts/bench_peer.sh (CDT physics, the 0.35 s state) run A B A B ..., N times
# each, on THREADS threads; prints every wall time and the min and median of each binary with
# their ratios B/A. Alternating spreads a slow minute of the host over both binaries; on a busy
# machine use scripts/bench_pair.sh (both at once) instead.
# Usage: scripts/bench_alternate.sh [N=5] [BIN_A] [BIN_B] [THREADS=1]
# STEPS (1000) and WARMUP (100) from the environment. The first run prepares the state when
# it is missing (minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
a=${2:-build/bench/wetmix_bench_case}
b=${3:-$a}
threads=${4:-1}
[[ $n =~ ^[1-9][0-9]*$ && $threads =~ ^[1-9][0-9]*$ ]] || {
  echo "scripts/bench_alternate.sh: N=$n THREADS=$threads" >&2; exit 2; }
for bin in "$a" "$b"; do
  [[ -x $bin ]] || { echo "scripts/bench_alternate.sh: $bin missing (build first)" >&2; exit 2; }
done
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-ACTIVE}
export OMP_PROC_BIND=${OMP_PROC_BIND:-close} OMP_PLACES=${OMP_PLACES:-cores}
state=${WETMIX_BUILD:-build}/bench_states/mixer.data
mkdir -p "$(dirname "$state")"
run() {  # binary -> wall seconds
  "$1" cases/mixer/case.toml --label mixer_cdt --state "$state" --until 0.35 \
    --set fill.sand.start=0.06 --set bodies.shaft.motion.0.start=0.2 \
    --time-set model.rolling_friction.model=cdt \
    --time-set interactions.sand-sand.restitution=0.051 \
    --time-set interactions.sand-wall.restitution=0.051 \
    --steps "${STEPS:-1000}" --warmup "${WARMUP:-100}" --threads "$threads" |
    sed -n 's/.* wall_s=\([^ ]*\).*/\1/p' | tail -1
}
ta=() tb=()
for ((k = 1; k <= n; ++k)); do
  ta+=("$(run "$a")") tb+=("$(run "$b")")
  echo "pair $k: A ${ta[-1]} s, B ${tb[-1]} s"
done
stats() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END {
  m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print v[1], m }'; }
read -r amin amed <<< "$(stats "${ta[@]}")"
read -r bmin bmed <<< "$(stats "${tb[@]}")"
awk -v a="$amin" -v b="$bmin" -v c="$amed" -v d="$bmed" -v t="$threads" -v n="$n" 'BEGIN {
  printf "threads=%s pairs=%s: A min %.3f median %.3f s, B min %.3f median %.3f s, B/A %.3f (min) %.3f (median)\n",
    t, n, a, c, b, d, b / a, d / c }'
