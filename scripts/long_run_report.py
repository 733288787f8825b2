#!/usr/bin/python3
"""The figures a run carried across sessions closes with (long_runs/README.md).

From long_runs/RUN/segments.csv: every segment and the totals (steps, wall time, steps/s,
particle-steps/s at the particle count at each segment's end: an upper bound for a segment
that holds a fill). From summary.json, once the run has finished, or else from the
checkpoint's run state: the analyses' time series (mixing index S_mh, kinetic energy) and the
sampler's S_mh, also over only the cells holding at least 10, 100 and 1000 grains (paper
eq. 13: the sample standard deviation of the cells' pebble mass ratios X_i).

Usage: scripts/long_run_report.py long_runs/RUN [--every SECONDS] [--json]
"""
import argparse
import csv
import json
import lzma
import math
import pathlib
import sys
import tempfile


def segments(folder):
    with open(folder / "segments.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    total_steps = sum(int(r["steps"]) for r in rows)
    total_wall = sum(float(r["wall_s"]) for r in rows)
    p_steps = sum(int(r["steps"]) * int(r["particles_at_end"]) for r in rows)
    return rows, {
        "segments": len(rows),
        "steps": total_steps,
        "wall_s": total_wall,
        "steps_per_s": total_steps / total_wall if total_wall > 0 else 0.0,
        "particle_steps_per_s": p_steps / total_wall if total_wall > 0 else 0.0,
        "t_to_s": float(rows[-1]["t_to_s"]) if rows else 0.0,
        "status": rows[-1]["status"] if rows else "none",
    }


def series_from_checkpoint(folder):
    """The run state's analysis series (docs/outputs.md), from checkpoint.h5[.xz]."""
    import h5py  # Debian's python3-h5py (scripts/setup.sh)

    plain, packed = folder / "checkpoint.h5", folder / "checkpoint.h5.xz"
    with tempfile.NamedTemporaryFile(suffix=".h5") as tmp:
        if not plain.exists():
            tmp.write(lzma.decompress(packed.read_bytes()))
            tmp.flush()
            plain = pathlib.Path(tmp.name)
        with h5py.File(plain, "r") as f:
            keys = [k.decode() if isinstance(k, bytes) else k for k in f["run/text_keys"][()]]
            text = f["run/text_values"][keys.index("run_state")]
    state = json.loads(text.decode() if isinstance(text, bytes) else text)
    return state["analysis_series"]


def smh_over(cells, min_particles):
    """Paper eq. 13 over the cells holding at least min_particles grains."""
    x = [c["pebble_mass_ratio"] for c in cells
         if c["pebble_mass_ratio"] is not None and c["particles"] >= min_particles]
    if len(x) < 2:
        return {"min_particles": min_particles, "cells": len(x), "smh": None}
    m = sum(x) / len(x)
    s = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))
    return {"min_particles": min_particles, "cells": len(x), "smh": s, "mean_ratio": m}


def thinned(series, name, every, key):
    """(time, value[key]) of one series, at most one point per `every` seconds."""
    s = series.get(name)
    if not s:
        return []
    out, next_t = [], -math.inf
    for t, v in zip(s["time"], s["value"]):
        if t >= next_t - 1e-3 * every:  # frame times fall within a step of the mark
            out.append((t, v.get(key)))
            next_t = t + every
    if out[-1][0] != s["time"][-1]:
        out.append((s["time"][-1], s["value"][-1].get(key)))
    return out


def report(folder, every):
    rows, totals = segments(folder)
    summary_path = folder / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else None
    if summary is not None:
        series = {k: v["series"] for k, v in summary.items() if isinstance(v, dict) and "series" in v}
    else:
        series = series_from_checkpoint(folder)
    out = {"run": folder.name, "totals": totals, "segments": rows,
           "mixing_index": thinned(series, "mixing_index", every, "smh"),
           "kinetic_energy": thinned(series, "kinetic_energy", every, "total")}
    if summary is not None and "sampler_smh" in summary:
        cells = summary["sampler_smh"]["cells"]
        out["sampler"] = {"smh": summary["sampler_smh"]["smh"],
                          "cells_used": summary["sampler_smh"]["cells_used"],
                          "particles_inside": summary["sampler_smh"]["particles_inside"],
                          "particles_outside": summary["sampler_smh"]["particles_outside"],
                          "by_min_particles": [smh_over(cells, n) for n in (1, 10, 100, 1000)]}
        out["summary"] = {k: summary.get(k) for k in
                          ("status", "time", "steps", "wall_time_s", "particle_steps_per_s")}
    return out


def fmt(v, spec=".4g"):
    return "—" if v is None else format(v, spec)


def print_text(r):
    t = r["totals"]
    print(f"{r['run']}: {t['segments']} segments to t = {t['t_to_s']:.4f} s, last {t['status']}")
    for s in r["segments"]:
        print(f"  {s['date']} {s['commit'][:7]} {float(s['t_from_s']):8.3f} → "
              f"{float(s['t_to_s']):8.3f} s  {int(s['steps']):>9} steps  {int(s['wall_s']):>6} s  "
              f"{s['steps_per_s']:>4} steps/s  {s['status']}")
    print(f"  total {t['steps']} steps in {t['wall_s']:.0f} s ({t['wall_s'] / 3600:.2f} h): "
          f"{t['steps_per_s']:.0f} steps/s, {t['particle_steps_per_s']:.3e} particle-steps/s")
    print("mixing index S_mh (time s, value):",
          ", ".join(f"{a:.2f} {fmt(b, '.3f')}" for a, b in r["mixing_index"]))
    if "sampler" in r:
        s = r["sampler"]
        print(f"sampler S_mh {fmt(s['smh'])} over {s['cells_used']} cells "
              f"({s['particles_inside']} grains inside, {s['particles_outside']} outside)")
        for b in s["by_min_particles"]:
            print(f"  cells with ≥ {b['min_particles']:>4} grains: {b['cells']:>2}, S_mh {fmt(b['smh'])}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=pathlib.Path)
    ap.add_argument("--every", type=float, default=1.0, help="series spacing in seconds")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    a = ap.parse_args()
    if not (a.folder / "segments.csv").exists():
        print(f"{a.folder / 'segments.csv'}: file: missing", file=sys.stderr)
        return 2
    r = report(a.folder, a.every)
    if a.json:
        json.dump(r, sys.stdout, indent=2)
        print()
    else:
        print_text(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
