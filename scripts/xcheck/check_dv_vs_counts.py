#!/usr/bin/env python3
"""Consistency of the two cross-check data sets with each other: the msolve pose counts
(tests/data/dkp_msolve_counts.csv) can only differ between two joint points if the segment
joining them (in rho space) meets the discriminant variety (tests/data/dv_om*_u.txt) or a
serial boundary rho_i = 0. The segment never meets rho_i = 0 (all rho_i > 0), so for each
tested pair we count, exactly (Sturm, rational arithmetic), the real roots in [0, 1] of
DV(u(t)), u_i(t) = rho_i(t)^2; zero roots and different counts is a contradiction.

Pairs: each point with its K nearest neighbours. Prints per OM how many pairs were tested,
how many had no DV crossing, and the contradictions (should be none). For OM2 (whose DV is a
product of two quartics) it also reports which factor the count-changing segments cross.
Usage: python3 scripts/xcheck/check_dv_vs_counts.py [K]
"""
import csv
import os
import sys
from fractions import Fraction

import flint
import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dv_msolve import DATA, u1, u2, u3  # noqa: E402

t = sp.Symbol("t")


def load_dv(om):
    lines = [l for l in open(os.path.join(DATA, "dv_om%d_u.txt" % om)).read().splitlines() if l]
    assert len(lines) == 1
    p = sp.sympify(lines[0].replace("^", "**"), locals={"u1": u1, "u2": u2, "u3": u3})
    return [sp.Poly(g, u1, u2, u3) for g, _ in sp.factor_list(p)[1]]


def roots_on_segment(factor, p, q):
    """Real roots of factor(u(t)) in [0, 1], rho(t) = p + t (q - p), counted exactly: the
    polynomial in t is built over Z (rho in thousandths, homogenised), and flint's certified
    complex root isolation returns real roots with an exactly zero imaginary part."""
    d = factor.total_degree()
    P = [Fraction(x) * 1000 for x in p]
    Q = [Fraction(x) * 1000 for x in q]
    assert all(x.denominator == 1 for x in P + Q), "more than 3 decimals"
    U = [flint.fmpz_poly([int(a), int(b - a)]) ** 2 for a, b in zip(P, Q)]
    one = flint.fmpz_poly([10**6])
    f = flint.fmpz_poly([])
    for (i, j, k), coef in factor.terms():
        f += int(coef) * U[0]**i * U[1]**j * U[2]**k * one**(d - i - j - k)
    if f.is_zero():
        return None
    n = 0
    for c, _mult in f.complex_roots():
        if c.imag == 0:
            assert not (c.real.contains(0) or c.real.contains(1)), "root at an endpoint"
            n += bool(c.real > 0 and c.real < 1)
    return n


def main():
    k = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    rows = list(csv.DictReader(open(os.path.join(DATA, "dkp_msolve_counts.csv"))))
    pts = [(tuple(r[x] for x in ("rho1", "rho2", "rho3")), int(r["om1"]), int(r["om2"]))
           for r in rows]
    fl = [tuple(float(Fraction(x)) for x in p) for p, _, _ in pts]
    pairs = set()
    for i, a in enumerate(fl):
        near = sorted(range(len(fl)), key=lambda j: sum((x - y)**2 for x, y in zip(a, fl[j])))
        for j in near[1:k + 1]:
            pairs.add((min(i, j), max(i, j)))
    bad = 0
    for om in (1, 2):
        factors = load_dv(om)
        tested = free = changed = 0
        crossed_by_factor = [0] * len(factors)
        for i, j in sorted(pairs):
            (p, *ci), (q, *cj) = pts[i], pts[j]
            roots = [roots_on_segment(f, p, q) for f in factors]
            tested += 1
            if ci[om - 1] != cj[om - 1]:
                changed += 1
                for n, r in enumerate(roots):
                    crossed_by_factor[n] += bool(r)
            if all(r == 0 for r in roots):
                free += 1
                if ci[om - 1] != cj[om - 1]:
                    bad += 1
                    print("CONTRADICTION OM%d: %s (%d) -- %s (%d), no DV root on the segment"
                          % (om, p, ci[om - 1], q, cj[om - 1]))
        print("OM%d: %d pairs, %d without DV crossing, %d with a count change; "
              "count-changing segments crossing each factor (degrees %s): %s"
              % (om, tested, free, changed, [f.total_degree() for f in factors],
                 crossed_by_factor))
    print("contradictions:", bad)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
