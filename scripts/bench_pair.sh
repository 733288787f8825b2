#!/usr/bin/env bash
# Paired A/B timing on a shared machine (docs/performance.md): the mixer benchmark of
# scripts/bench_peer.sh (CDT physics, one thread) run as two processes started at the same
# moment, N times; prints both CPU times and their ratio B/A per pair, and the median ratio.
# Paired runs see the same machine, so their ratio spreads by a few per cent where sequential
# runs of one binary spread by up to 2x. The two vCPUs need not be equal (on the build machine
# one ran every binary 7 % slower, docs/performance.md session 19): each process is pinned to
# one (taskset), A on vCPU 0 and B on 1 in odd pairs, swapped in even ones, and the geometric
# mean of B/A over the pairs cancels the vCPUs' difference when N is even.
# Usage: scripts/bench_pair.sh [N=5] [BIN_A] [BIN_B] ["ARGS_A"] ["ARGS_B"]
#   e.g. scripts/bench_pair.sh 5 build/bench/wetmix_bench_case build/bench/wetmix_bench_case \
#          "--scalar-contacts" ""          (the batch against the one-contact path)
# STEPS (600) and WARMUP (100) from the environment; the state is scripts/bench_peer.sh's, or
# STATE=file (e.g. scripts/bench_state_from_checkpoint.py's from a cases/mixer run) on the case's
# own timeline. PHYSICS=shipped times the case's own contact model (type A rolling friction)
# instead of the peer's CDT.
# ORDER=alternate (a quiet machine, docs/performance.md sessions 21-22): A B A B …, one at a
# time on THREADS threads (1) spinning at the barriers and bound to cores, as scripts/bench.sh
# runs; prints each wall time, then the min and median of each binary and B/A.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
a=${2:-build/bench/wetmix_bench_case}
b=${3:-$a}
args_a=${4:-}
args_b=${5:-}
state=${STATE:-${WETMIX_BUILD:-build}/bench_states/mixer.data}
[ -f "$state" ] || { echo "scripts/bench_pair.sh: $state missing (run scripts/bench_peer.sh once)" >&2; exit 2; }
order=${ORDER:-together}
[[ $order == together || $order == alternate ]] || { echo "scripts/bench_pair.sh: ORDER=$order" >&2; exit 2; }
threads=${THREADS:-1}
if [[ $order == alternate ]]; then
  export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-ACTIVE}
  export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}  # as bench.sh
else
  export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
fi
timeline=(--until 0.35 --set fill.sand.start=0.06 --set bodies.shaft.motion.0.start=0.2)
[[ -n ${STATE:-} ]] && timeline=(--until "$(sed -n '1s/.* time \([^ ]*\) .*/\1/p' "$state")")
physics=(--time-set model.rolling_friction.model=cdt
  --time-set interactions.sand-sand.restitution=0.051
  --time-set interactions.sand-wall.restitution=0.051)
[[ ${PHYSICS:-peer} == shipped ]] && physics=()
common=(cases/mixer/case.toml --label mixer --state "$state" "${timeline[@]}"
  ${physics[@]+"${physics[@]}"} --steps "${STEPS:-600}" --warmup "${WARMUP:-100}" --threads "$threads")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cpu() { sed -n 's/.* cpu_s=\([^ ]*\).*/\1/p' "$1" | tail -1; }
if [[ $order == alternate ]]; then
  wall() { sed -n 's/.* wall_s=\([^ ]*\).*/\1/p' "$1" | tail -1; }
  for i in $(seq "$n"); do
    # shellcheck disable=SC2086
    "$a" "${common[@]}" $args_a > "$tmp/a.txt" 2>&1
    # shellcheck disable=SC2086
    "$b" "${common[@]}" $args_b > "$tmp/b.txt" 2>&1
    wa=$(wall "$tmp/a.txt") wb=$(wall "$tmp/b.txt")
    echo "pair $i: A $wa s  B $wb s"
    echo "$wa $wb" >> "$tmp/walls.txt"
  done
  min_median() { sort -g | awk '{ v[NR] = $1 } END {
    print v[1], (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
  read -r amin amed <<< "$(awk '{ print $1 }' "$tmp/walls.txt" | min_median)"
  read -r bmin bmed <<< "$(awk '{ print $2 }' "$tmp/walls.txt" | min_median)"
  awk -v a="$amin" -v c="$amed" -v b="$bmin" -v d="$bmed" -v t="$threads" -v n="$n" 'BEGIN {
    printf "%d alternations, %d thread(s): A min %.3f median %.3f s, B min %.3f median %.3f s, " \
      "B/A %.3f (min) %.3f (median)\n", n, t, a, c, b, d, b / a, d / c }'
  exit 0
fi
pin() {  # vCPU [command...]: the command pinned to that vCPU where taskset and two vCPUs exist
  local c=$1
  shift
  if command -v taskset >/dev/null && [[ $(nproc) -ge 2 ]]; then taskset -c "$c" "$@"; else "$@"; fi
}
for i in $(seq "$n"); do
  cpu_a=$(((i + 1) % 2)) cpu_b=$((i % 2))
  # shellcheck disable=SC2086
  pin "$cpu_a" "$a" "${common[@]}" $args_a > "$tmp/a.txt" 2>&1 &
  # shellcheck disable=SC2086
  pin "$cpu_b" "$b" "${common[@]}" $args_b > "$tmp/b.txt" 2>&1
  wait
  ca=$(cpu "$tmp/a.txt") cb=$(cpu "$tmp/b.txt")
  awk -v a="$ca" -v b="$cb" -v i="$i" -v pa="$cpu_a" -v pb="$cpu_b" \
    'BEGIN { printf "pair %d: A %.3f s (vCPU %d)  B %.3f s (vCPU %d)  B/A %.3f\n", i, a, pa, b, pb, b / a }' |
    tee -a "$tmp/ratios.txt"
done
awk '{ print $NF }' "$tmp/ratios.txt" | sort -n |
  awk '{ r[NR] = $1; g += log($1) } END { m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2;
    printf "median B/A CPU time over %d pairs: %.3f; geometric mean %.3f%s\n", NR, m, exp(g / NR),
      NR % 2 ? " (odd N: the vCPUs weigh unequally)" : " (vCPUs swapped evenly)" }'
