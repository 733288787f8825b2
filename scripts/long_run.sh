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
header="date,commit,cpu,threads,t_from_s,t_to_s,steps,wall_s,steps_per_s,particles_at_end,status"
[[ -f $keep/segments.csv ]] || echo "$header" >"$keep/segments.csv"
# A segment whose machine was shut down before it ended left only its last snapshot's line.
if [[ -f $keep/segment_open.csv ]]; then
  sed 's/,open$/,cut_off/' "$keep/segment_open.csv" >>"$keep/segments.csv"
  rm "$keep/segment_open.csv"
fi
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | xargs | tr -d ,)

# Into long_runs/NAME: checkpoint CKPT (xz), the frames thinned, and the segment's line: into
# segments.csv when the segment ended, into segment_open.csv for a snapshot of a running one.
keep_state() {  # CKPT FRAMES STATUS [STAGE: a snapshot's own scratch folder]
  local ckpt=$1 frames=$2 status=$3 stage=${4:-$keep} wall=$(($(date +%s) - start))
  local t_to steps_to particles line
  # Staged then renamed: a snapshot killed mid-copy by the segment's end leaves no half file.
  xz -6 -c "$ckpt" >"$stage/checkpoint.h5.xz.part" && mv "$stage/checkpoint.h5.xz.part" "$keep/checkpoint.h5.xz"
  # A running segment's frames file is open for writing: its copy may fail, then the last kept.
  if /usr/bin/python3 "$root/scripts/thin_frames.py" "$frames" "$stage/particles.thin.h5" \
    --every "${FRAMES_EVERY:-7}"; then
    mv "$stage/particles.thin.h5" "$keep/particles.h5"
  elif [[ $status != open ]]; then
    return 1
  fi
  t_to=$(checkpoint_value "$ckpt" time)
  steps_to=$(checkpoint_value "$ckpt" step_count)
  particles=$(checkpoint_value "$ckpt" particles)
  line="$(date -u +%F),$COMMIT,$cpu,$THREADS,$t_from,$t_to,$((steps_to - steps_from)),$wall"
  line+=",$(((steps_to - steps_from) / (wall > 0 ? wall : 1))),$particles,$status"
  if [[ $status == open ]]; then
    echo "$line" >"$keep/segment_open.csv.part" && mv "$keep/segment_open.csv.part" "$keep/segment_open.csv"
  else
    echo "$line" >>"$keep/segments.csv"
    rm -f "$keep/segment_open.csv"
  fi
}

# Every SNAPSHOT_MINUTES (30) the newest checkpoint (wetmix writes it through a rename, so a copy
# is whole) goes into long_runs/NAME too: commit it, and a shut-down machine costs at most that.
snapshots() {
  local snap=$work/snapshot
  mkdir -p "$snap"
  while sleep "$((60 * ${SNAPSHOT_MINUTES:-30}))"; do
    [[ -f $out/checkpoint.h5 ]] || continue
    cp "$out/checkpoint.h5" "$snap/checkpoint.h5"
    cp "$out/particles.h5.tmp" "$snap/particles.h5" 2>/dev/null || continue
    keep_state "$snap/checkpoint.h5" "$snap/particles.h5" open "$snap" || true
    echo "long_run: snapshot at t = $(checkpoint_value "$snap/checkpoint.h5" time) s" >&2
  done
}

# Passive waiting: other work on the cores costs the run less. On cores left to the run,
# OMP_WAIT_POLICY=ACTIVE is 12-20 % faster on two threads (docs/performance.md, session 20).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
start=$(date +%s)
snapshots &
snapshots_pid=$!
set +e
timeout -s TERM -k 600 "${hours}h" "$src/build/wetmix" run "$src/$CASE" --output "$out" \
  --threads "$THREADS" "${sets[@]}" "${resume[@]}" 2>>"$work/run.log"
rc=$?
set -e
kill "$snapshots_pid" 2>/dev/null || true
wait "$snapshots_pid" 2>/dev/null || true
echo "long_run: wetmix ended with $rc after $(($(date +%s) - start)) s" >&2

frames=$out/particles.h5
[[ -f $frames ]] || frames=$out/particles.h5.tmp
case $rc in  # timeout's 124 after its SIGTERM; wetmix's 128 + 15 if another sent it
  0) status=finished ;;
  124 | 143) status=interrupted ;;
  *) status="failed($rc)" ;;  # the instability guard's checkpoint: see run.log
esac
keep_state "$out/checkpoint.h5" "$frames" "$status"
[[ -f $out/summary.json ]] && cp "$out/summary.json" "$keep/summary.json"
