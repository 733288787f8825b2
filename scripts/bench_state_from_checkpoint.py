#!/usr/bin/env python3
"""Writes a wetmix checkpoint's particles as a bench state (bench/bench_state.hpp).

    scripts/bench_state_from_checkpoint.py CHECKPOINT.h5 STATE.data --case CASE.toml

So the side by side with LIGGGHTS (scripts/bench_peer.sh, FROM_CHECKPOINT=...) can start from any
moment of a real run, e.g. the full mixer turning with its charge settled (45 000 contacts), not
only from the shortened timeline's young state. The file is the LAMMPS/LIGGGHTS data file
bench_state.cpp writes (atom_style granular: id type diameter density x y z; Velocities: id vx vy
vz wx wy wz), particles in id order and renumbered from 1, types = material index + 1, the density
from the mass (m = rho 4/3 pi R^3, core/particles.hpp), the box the case's simulation.domain (the
box bench_case writes; LIGGGHTS's fixed boundaries drop atoms outside it). Contact history is not carried: both codes start it empty
from a state file and re-form it in the warm-up steps.
"""
import argparse
import math
import os
import sys
import tomllib

import h5py
import numpy as np


def case_domain(path):
    """[(lo, hi)] per axis from the case's simulation.domain = [[lo...], [hi...]]."""
    try:
        with open(path, "rb") as f:
            lo, hi = tomllib.load(f)["simulation"]["domain"]
        return [(float(lo[d]), float(hi[d])) for d in range(3)]
    except (OSError, tomllib.TOMLDecodeError, KeyError, ValueError, TypeError) as e:
        print(f"{path}: simulation.domain: {e}", file=sys.stderr)
        sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("state")
    ap.add_argument("--case", required=True, help="the case the checkpoint ran (its domain box)")
    a = ap.parse_args()
    try:
        f = h5py.File(a.checkpoint, "r")
    except OSError as e:
        print(f"{a.checkpoint}: {e}", file=sys.stderr)
        sys.exit(2)
    with f:
        p = f["particles"]
        order = np.argsort(p["id"][:], kind="stable")
        x, v, w = (p[k][:][order] for k in ("position", "velocity", "omega"))
        r, m, mat = (p[k][:][order] for k in ("radius", "mass", "material"))
        time, steps = float(f.attrs["time"]), int(f.attrs["step_count"])
        types = len(f["materials"])
    box = case_domain(a.case)
    density = m / (4.0 / 3.0 * math.pi * r**3)
    tmp = a.state + ".tmp"
    with open(tmp, "w") as out:
        out.write(f"wetmix bench state: time {time!r} steps {steps}\n\n")
        out.write(f"{len(r)} atoms\n{types} atom types\n\n")
        for d, (lo, hi) in zip("xyz", box):
            out.write(f"{lo!r} {hi!r} {d}lo {d}hi\n")
        out.write("\nAtoms\n\n")
        for i in range(len(r)):
            out.write("%d %d %.17g %.17g %.17g %.17g %.17g\n"
                      % (i + 1, mat[i] + 1, 2.0 * r[i], density[i], *x[i]))
        out.write("\nVelocities\n\n")
        for i in range(len(r)):
            out.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % (i + 1, *v[i], *w[i]))
    os.replace(tmp, a.state)
    print(f"{a.state}: {len(r)} particles at t = {time:.4f} s (step {steps})")


if __name__ == "__main__":
    main()
