#!/usr/bin/env python3
"""Real DKP solutions per operation mode, by msolve's real root isolation, for coordinate-wise
comparison with the Rust solver.

For each selected point of tests/data/dkp_msolve_counts.csv and each OM, solves
{F1 = a, F2 = b, F3 = c, N = 0} (rational form, shared/reference/model.md; equations from
dkp_model.py) with sqrt(3) as a variable s, s^2 = 3, keeping s > 0, every coefficient rational.
msolve returns isolating boxes (here to 64 bits); we write their midpoints as floats and the
largest half-width of any box. All real solutions are listed: q and -q (one pose) both appear.

Output: tests/data/dkp_msolve_solutions.jsonl, one JSON object per (point, OM):
  {"rho": ["3.9","3.24","3.24"], "om": 1, "unknowns": ["z","q2","q3","q4"],
   "real_solutions": 16, "poses": 8, "max_halfwidth": 1e-19, "solutions": [[z, q.., ..], ...]}
Checks while writing: residuals of all four equations < 1e-9 at every midpoint, solutions
pair up as (z, q) and (z, -q), and poses equals the count in dkp_msolve_counts.csv.

Selection (deterministic): the two Table 1 points, then from the remaining rows with a pose in
some OM, N evenly spaced ones, then 2 rows with no pose at all.
Usage: python3 scripts/xcheck/dkp_solutions.py [N]   (default 26, so 30 points)
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
from fractions import Fraction

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dkp_model as m  # noqa: E402
from dv_msolve import DATA, find_msolve  # noqa: E402

s = sp.Symbol("s")
TOKEN = re.compile(r"-?\d+(?:\s*/\s*2\^\d+)?|[\[\]]")


def parse_nested(text):
    """msolve's '[0, [1, [[[lo, hi], ...], ...]]]:' -> nested lists of Fractions."""
    stack, cur = [], None
    for tok in TOKEN.findall(text):
        if tok == "[":
            stack.append([])
        elif tok == "]":
            cur = stack.pop()
            if stack:
                stack[-1].append(cur)
        else:
            num, _, exp = tok.partition("/")
            val = Fraction(int(num.strip()))
            if exp:
                val /= 2 ** int(exp.split("^")[1])
            stack[-1].append(val)
    return cur


def system_text(om, rho):
    xs, (f1, f2, f3, n) = m.equations(om)
    r = [Fraction(x) for x in rho]
    a, b, d = r[0]**2, (r[1]**2 + r[2]**2) / 2, r[1]**2 - r[2]**2   # c = d / (2 s)
    eqs = [f1 - sp.Rational(a.numerator, a.denominator),
           f2 - sp.Rational(b.numerator, b.denominator),
           2 * s * f3 - sp.Rational(d.numerator, d.denominator), n, s**2 - 3]
    gens = list(xs) + [s]
    lines = []
    for e in eqs:
        p = sp.Poly(sp.expand(e), *gens)
        den = sp.ilcm(*[sp.Rational(c).q for c in p.coeffs()])
        lines.append(m.to_text((p * den).as_expr(), gens))
    return ",".join(map(str, gens)) + "\n0\n" + ",\n".join(lines) + "\n"


def solve(ms, om, rho):
    with tempfile.TemporaryDirectory() as tmp:
        fi, fo = os.path.join(tmp, "in.ms"), os.path.join(tmp, "out.ms")
        open(fi, "w").write(system_text(om, rho))
        subprocess.run([ms, "-p", "64", "-f", fi, "-o", fo], check=True, capture_output=True)
        out = open(fo).read()
    tree = parse_nested(out)
    if tree == [-1] or tree[0] != 0:
        assert tree == [-1] or tree[1][1] == [], out[:200]
        boxes = [] if tree == [-1] else tree[1][1]
    else:
        boxes = tree[1][1]
    sols, hw = [], 0.0
    for box in boxes:
        lo_s, hi_s = box[4]
        if lo_s <= 0:            # s = -sqrt(3): not our robot
            assert hi_s < 0
            continue
        mids = [float((lo + hi) / 2) for lo, hi in box[:4]]
        hw = max([hw] + [float((hi - lo) / 2) for lo, hi in box])
        sols.append(mids)
    return sols, hw


def check(om, rho, sols):
    xs, fs = m.equations(om)
    r = [float(Fraction(x)) for x in rho]
    target = [r[0]**2, (r[1]**2 + r[2]**2) / 2, (r[1]**2 - r[2]**2) / (2 * 3**0.5), 0.0]
    fns = [sp.lambdify(xs, f) for f in fs]
    for v in sols:
        res = max(abs(f(*v) - t) for f, t in zip(fns, target))
        assert res < 1e-9, (om, rho, v, res)
        assert any(abs(w[0] - v[0]) < 1e-12 and all(abs(x + y) < 1e-12 for x, y in
                                                     zip(v[1:], w[1:])) for w in sols), v


def main():
    n_sel = int(sys.argv[1]) if len(sys.argv) > 1 else 26
    rows = list(csv.DictReader(open(os.path.join(DATA, "dkp_msolve_counts.csv"))))
    table1 = rows[:2]
    posed = [r for r in rows[2:] if int(r["om1"]) + int(r["om2"]) > 0]
    empty = [r for r in rows[2:] if int(r["om1"]) + int(r["om2"]) == 0]
    step = len(posed) / n_sel
    sel = table1 + [posed[int(i * step)] for i in range(n_sel)] + empty[:2]
    ms = find_msolve()
    unknowns = {om: [str(x) for x in m.equations(om)[0]] for om in (1, 2)}
    with open(os.path.join(DATA, "dkp_msolve_solutions.jsonl"), "w") as f:
        for row in sel:
            rho = [row["rho1"], row["rho2"], row["rho3"]]
            for om in (1, 2):
                sols, hw = solve(ms, om, rho)
                check(om, rho, sols)
                assert len(sols) % 2 == 0 and len(sols) // 2 == int(row["om%d" % om]), \
                    (rho, om, len(sols), row)
                sols.sort()
                f.write(json.dumps({"rho": rho, "om": om, "unknowns": unknowns[om],
                                    "real_solutions": len(sols), "poses": len(sols) // 2,
                                    "max_halfwidth": hw,
                                    "solutions": sols}) + "\n")
                f.flush()
                print(rho, "OM%d" % om, len(sols) // 2, "poses", flush=True)


if __name__ == "__main__":
    main()
