#!/usr/bin/python3
"""Copies a wetmix particles.h5 (or .tmp) keeping only some frames, renumbered 0, 1, ... in time
order, with every attribute and the /bodies, /case and /materials groups (docs/outputs.md).

A run carried from session to session in git (scripts/long_run.sh) keeps the first frame at
each multiple of --every seconds and the last one, which `wetmix run --resume` needs at the
checkpoint time; FrameWriter numbers what it appends after the kept frames (frame_writer.cpp), so a thinned file
resumes like the full one. Needs Debian's python3-h5py."""
import argparse
import math
import os

import h5py


def copy_attributes(src, dst):
    for key in src.attrs:  # with the stored type: wetmix reads fixed-length strings
        dst.attrs.create(key, src.attrs[key], dtype=src.attrs.get_id(key).dtype)


def kept_frames(frames, every):
    # A frame without `step` was cut short by a crash (frame_writer.cpp writes it last).
    done = [(n, g) for n, g in frames.items() if "step" in g.attrs]
    by_time = sorted(done, key=lambda kv: kv[1].attrs["time"])
    keep, interval = [], None
    for k, (name, g) in enumerate(by_time):
        # The first frame of each interval [j every, (j + 1) every); a frame falls on the step
        # nearest its output time, up to a step before it: 1e-3 every is far more than a step
        # and far less than the frames' spacing.
        j = math.floor(float(g.attrs["time"]) / every + 1e-3) if every > 0 else k
        if j != interval or k == len(by_time) - 1:
            keep.append(name)
        interval = j
    return keep


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source")
    ap.add_argument("target")
    ap.add_argument("--every", type=float, default=7.0, help="keep frames at multiples of this (s)")
    a = ap.parse_args()
    tmp = a.target + ".part"
    with h5py.File(a.source, "r") as src, h5py.File(tmp, "w") as dst:
        copy_attributes(src, dst)
        for name in src:
            if name != "frames":
                src.copy(src[name], dst, name=name)
        out = dst.create_group("frames")
        copy_attributes(src["frames"], out)
        keep = kept_frames(src["frames"], a.every)
        for k, name in enumerate(keep):
            src.copy(src["frames"][name], out, name=f"{k:05d}")
        print(f"kept {len(keep)} of {len(src['frames'])} frames")
    os.replace(tmp, a.target)  # never a half-written file under the target's name


if __name__ == "__main__":
    main()
