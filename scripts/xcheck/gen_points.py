#!/usr/bin/env python3
"""Deterministic joint-space sample points for the DKP pose-count cross-check.

Writes tests/data/dkp_points.csv (header rho1,rho2,rho3; decimal strings with at most three
decimals, so every value is an exact rational the msolve tool reads as such).

Groups (in this order in the file):
  table1     the two Table 1 points of the paper, exactly: (3.90,3.24,3.24) and (3.79,3.24,3.24)
  uniform    150 points uniform in [0.5, 6]^3
  region     150 points uniform in [2.5, 4.5]^3, where 4 and 8 poses per OM occur
  slice      50 points on the paper's slice rho1 = 3, rho2, rho3 in [1, 6]
  symmetric  50 points with rho2 = rho3: rho1, rho2 in [0.5, 6] (25) and in [2.5, 4.5] (25)

Values are drawn as integers in thousandths from random.Random(SEED).random() only (its output
is stable across CPython versions, unlike randrange/uniform details), so the file is reproducible.
Usage: python3 scripts/xcheck/gen_points.py [out.csv]   (default tests/data/dkp_points.csv)
"""
import csv
import os
import random
import sys

SEED = 20261213


def milli(rng, lo, hi):
    """An integer number of thousandths, uniform in [lo, hi] (lo, hi in units)."""
    lo_m, hi_m = round(lo * 1000), round(hi * 1000)
    return lo_m + min(int(rng.random() * (hi_m - lo_m + 1)), hi_m - lo_m)


def dec(m):
    """Thousandths as a decimal string with trailing zeros trimmed ("3.9", "3.24", "4")."""
    s = "%d.%03d" % divmod(m, 1000)
    return s.rstrip("0").rstrip(".")


def points():
    rng = random.Random(SEED)
    seen, out = set(), []

    def add(triple):
        if triple not in seen:
            seen.add(triple)
            out.append(triple)

    add((3900, 3240, 3240))
    add((3790, 3240, 3240))
    groups = [
        (150, lambda: tuple(milli(rng, 0.5, 6) for _ in range(3))),
        (150, lambda: tuple(milli(rng, 2.5, 4.5) for _ in range(3))),
        (50, lambda: (3000, milli(rng, 1, 6), milli(rng, 1, 6))),
    ]
    for n, draw in groups:
        target = len(out) + n
        while len(out) < target:
            add(draw())
    for n, lo, hi in [(25, 0.5, 6), (25, 2.5, 4.5)]:
        target = len(out) + n
        while len(out) < target:
            r1, r2 = milli(rng, lo, hi), milli(rng, lo, hi)
            add((r1, r2, r2))
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "tests", "data",
                                                               "dkp_points.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["rho1", "rho2", "rho3"])
        for p in points():
            w.writerow([dec(m) for m in p])


if __name__ == "__main__":
    main()
