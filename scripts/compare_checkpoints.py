#!/usr/bin/python3
"""Compares two wetmix checkpoints (docs/outputs.md) bit for bit: every dataset's shape, type and
bytes, every attribute but wetmix_version, and the run state but its wall_seconds. Prints what
differs; exit 0 if nothing, 1 if something, 2 if a file cannot be read. long_runs/ moves a run's
COMMIT on only to a binary whose checkpoint, from the same start to the same periodic
checkpoint, compares equal so."""
import json
import sys

import h5py
import numpy as np


def contents(f):
    items = {}
    f.visititems(lambda name, obj: items.__setitem__(name, obj[()])
                 if isinstance(obj, h5py.Dataset) else None)
    return items


def run_state(text):
    """A checkpoint's run state without wall_seconds, the one value no rerun repeats."""
    try:
        state = json.loads(text)
    except (ValueError, TypeError):
        return text
    if isinstance(state, dict):
        state.pop("wall_seconds", None)
    return state


def differences(a, b):
    out = []
    keys = (set(a.attrs) | set(b.attrs)) - {"wetmix_version"}
    for key in sorted(keys):
        if key not in a.attrs or key not in b.attrs or not np.array_equal(a.attrs[key], b.attrs[key]):
            out.append(f"attribute {key}: {a.attrs.get(key)} against {b.attrs.get(key)}")
    da, db = contents(a), contents(b)
    for name in sorted(set(da) | set(db)):
        if name not in da or name not in db:
            out.append(f"{name}: only in {'the first' if name in da else 'the second'}")
            continue
        x, y = np.asarray(da[name]), np.asarray(db[name])
        if x.shape != y.shape or x.dtype != y.dtype:
            out.append(f"{name}: shape/type {x.shape} {x.dtype} against {y.shape} {y.dtype}")
        elif x.dtype.kind == "O":
            if [run_state(v) for v in x.ravel()] != [run_state(v) for v in y.ravel()]:
                out.append(f"{name}: differs")
        elif x.tobytes() != y.tobytes():  # bytes, so -0.0 against +0.0 and NaN payloads count
            count = int(np.count_nonzero(x.view(np.uint8) != y.view(np.uint8)))
            out.append(f"{name}: {count} bytes differ")
    return out


def main():
    if len(sys.argv) != 3:
        print("usage: compare_checkpoints.py A.h5 B.h5", file=sys.stderr)
        return 2
    try:
        with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
            diff = differences(a, b)
    except OSError as e:
        print(f"compare_checkpoints.py: {e}", file=sys.stderr)
        return 2
    for line in diff:
        print(line)
    print("checkpoints equal" if not diff else f"{len(diff)} differences")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
