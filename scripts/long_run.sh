#!/usr/bin/env bash
# Carries a run too long for one working session (the paper-scale mixer: ~10 h on 2 cores) from
# session to session through git: long_runs/NAME/ holds the checkpoint, the frames thinned to
# FRAMES_EVERY s (7 unless run.env says) plus the last (scripts/thin_frames.py), summary.json once
# finished, a line per segment.
#
#   scripts/long_run.sh NAME HOURS      continue long_runs/NAME for at most HOURS of wall time
#
# long_runs/NAME/run.env fixes the run: COMMIT (the wetmix every segment is built from, so a resumed
# segment is bit-identical to an uninterrupted run, docs/outputs.md "The resume contract"), CASE,
# THREADS, SETS (--set overrides, space-separated) and optionally FRAMES_EVERY. The segment ends
# with SIGTERM at HOURS, which writes a checkpoint; then its state is copied back into
# long_runs/NAME for the commit.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
name=${1:?usage: long_run.sh NAME HOURS}
hours=${2:?usage: long_run.sh NAME HOURS}
keep=$root/long_runs/$name
# shellcheck source=/dev/null
source "$keep/run.env"
work=${WETMIX_LONG_WORK:-/tmp/wetmix_long/$name}
src=$work/src
out=$work/out
mkdir -p "$work" "$out"
"$root/scripts/setup.sh"  # a fresh machine: the Debian packages, python3-h5py and xz included

# The run's own wetmix, built once per machine from COMMIT (again when run.env moves COMMIT on).
built=$(git -C "$src" rev-parse HEAD 2>/dev/null || true)
if [[ ! -x $src/build/wetmix || $built != "$COMMIT" ]]; then
  rm -rf "$src"
  git -C "$root" worktree prune
  git -C "$root" worktree add --detach "$src" "$COMMIT" >/dev/null
  cmake -S "$src" -B "$src/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$src/build" -j "$(nproc)" --target wetmix >/dev/null
fi

resume=()
# The checkpoint is kept xz-compressed: its unused wall slots and pair histories are mostly
# zeros (the mixer's 19.9 MB -> 4.2 MB at t = 7.8 s).
if [[ -f $keep/checkpoint.h5.xz && ! -f $out/checkpoint.h5 ]]; then
  xz -dc "$keep/checkpoint.h5.xz" >"$out/checkpoint.h5.part" && mv "$out/checkpoint.h5.part" "$out/checkpoint.h5"
  cp "$keep/particles.h5" "$out/particles.h5"
fi
[[ -f $out/checkpoint.h5 ]] && resume=(--resume)
sets=()
for s in $SETS; do sets+=(--set "$s"); done

checkpoint_value() {  # time, step_count or the particle count of checkpoint FILE; 0 if none
  [[ -f $1 ]] || { echo 0; return; }
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    key = sys.argv[2]
    print(len(f["particles"]["id"]) if key == "particles" else f.attrs[key])
PY
}
t_from=$(checkpoint_value "$out/checkpoint.h5" time)
steps_from=$(checkpoint_value "$out/checkpoint.h5" step_count)
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}  # other work on the cores costs it less
start=$(date +%s)
set +e
timeout -s TERM -k 600 "${hours}h" "$src/build/wetmix" run "$src/$CASE" --output "$out" \
  --threads "$THREADS" "${sets[@]}" "${resume[@]}" 2>>"$work/run.log"
rc=$?
set -e
wall=$(($(date +%s) - start))
echo "long_run: wetmix ended with $rc after $wall s" >&2

# Back into git: the checkpoint, thinned frames, summary, and the segment's line.
frames=$out/particles.h5
[[ -f $frames ]] || frames=$out/particles.h5.tmp
xz -6 -c "$out/checkpoint.h5" >"$keep/checkpoint.h5.xz.part" && mv "$keep/checkpoint.h5.xz.part" "$keep/checkpoint.h5.xz"
/usr/bin/python3 "$root/scripts/thin_frames.py" "$frames" "$keep/particles.h5" --every "${FRAMES_EVERY:-7}"
[[ -f $out/summary.json ]] && cp "$out/summary.json" "$keep/summary.json"
t_to=$(checkpoint_value "$out/checkpoint.h5" time)
steps_to=$(checkpoint_value "$out/checkpoint.h5" step_count)
particles=$(checkpoint_value "$out/checkpoint.h5" particles)
case $rc in  # timeout's 124 after its SIGTERM; wetmix's 128 + 15 if another sent it
  0) status=finished ;;
  124 | 143) status=interrupted ;;
  *) status="failed($rc)" ;;  # the instability guard's checkpoint: see run.log
esac
[[ -f $keep/segments.csv ]] ||
  echo "date,commit,cpu,threads,t_from_s,t_to_s,steps,wall_s,steps_per_s,particles_at_end,status" >"$keep/segments.csv"
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | xargs | tr -d ,)
echo "$(date -u +%F),$COMMIT,$cpu,$THREADS,$t_from,$t_to,$((steps_to - steps_from)),$wall,$(((steps_to - steps_from) / (wall > 0 ? wall : 1))),$particles,$status" >>"$keep/segments.csv"
