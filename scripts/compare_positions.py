#!/usr/bin/env python3
"""Compares two position dumps of wetmix_bench_case --dump-positions (x y z per line, id
order): prints the largest and the RMS difference and how many particles differ at all."""
import math
import sys


def read(path):
    with open(path) as f:
        return [tuple(float(v) for v in line.split()) for line in f]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: compare_positions.py A B")
    a, b = read(sys.argv[1]), read(sys.argv[2])
    if len(a) != len(b):
        sys.exit(f"different particle counts: {len(a)} and {len(b)}")
    worst, total, differ = 0.0, 0.0, 0
    for pa, pb in zip(a, b):
        d = math.dist(pa, pb)
        worst = max(worst, d)
        total += d * d
        differ += d > 0.0
    rms = math.sqrt(total / len(a)) if a else 0.0
    print(f"particles={len(a)} differing={differ} max_m={worst:.3e} rms_m={rms:.3e}")


if __name__ == "__main__":
    main()
