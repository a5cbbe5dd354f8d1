#!/usr/bin/env python3
"""Discriminant variety of the 3-RPS DKP per operation mode, by msolve's elimination.

For each OM: derive D = det Jacobian of (F1, F2, F3, N) w.r.t. the OM's unknowns with sympy
(from the rational form in shared/reference/model.md, see dkp_model.py), made primitive (D/48),
write the system {F1 - a, F2 - b, F3 - c, N, D} in the variables (unknowns..., a, b, c) and run
`msolve -e 4` (eliminate the first block of 4 variables, grevlex in each block, over Q by
multi-modular lifting). The result is the Groebner basis of the elimination ideal in Q[a, b, c].

Writes tests/data/dv_om{1,2}_reference.txt (the basis in a, b, c, one polynomial per line,
made primitive with a positive leading coefficient) and tests/data/dv_om{1,2}_u.txt (the same
after a = u1, b = (u2 + u3)/2, c^2 = (u2 - u3)^2/12, primitive in Z[u1, u2, u3]; requires the
polynomial to be even in c, which is checked). Prints timings and a summary.

Usage: python3 scripts/xcheck/dv_msolve.py [--msolve PATH] [--threads N]
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile
import time

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dkp_model as m  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "tests", "data")
u1, u2, u3 = sp.symbols("u1 u2 u3")


find_msolve = m.find_msolve


def msolve_input(om):
    xs, (f1, f2, f3, n) = m.equations(om)
    d = sp.Poly(m.jacobian_det(om), *xs).primitive()[1].as_expr()
    gens = list(xs) + [m.a, m.b, m.c]
    eqs = [f1 - m.a, f2 - m.b, f3 - m.c, n, d]
    return ",".join(map(str, gens)) + "\n0\n" + ",\n".join(m.to_text(e, gens) for e in eqs) + "\n"


def parse_basis(out):
    """msolve's output '[p1,\n p2,...]:' after '#' comment lines -> list of sympy exprs."""
    body = "".join(l for l in out.splitlines() if not l.startswith("#")).strip()
    assert body.startswith("[") and body.endswith("]:"), body[:200]
    polys = [p.strip() for p in body[1:-2].split(",") if p.strip()]
    loc = {"a": m.a, "b": m.b, "c": m.c}
    return [sp.sympify(p.replace("^", "**"), locals=loc) for p in polys]


def primitive(expr, gens):
    p = sp.Poly(expr, *gens).primitive()[1]
    if p.LC(order="grevlex") < 0:
        p = -p
    return p


def to_u(poly_abc):
    """a = u1, b = (u2+u3)/2, c^2 = (u2-u3)^2/12 (poly even in c), primitive in Z[u1,u2,u3]."""
    p = sp.Poly(poly_abc, m.a, m.b, m.c)
    assert all(e[2] % 2 == 0 for e in p.monoms()), "not even in c"
    w = sp.Symbol("w")  # w = c^2
    pw = sum(coef * m.a**i * m.b**j * w**(k // 2) for (i, j, k), coef in p.terms())
    pu = sp.expand(pw.subs({m.a: u1, m.b: (u2 + u3) / 2, w: (u2 - u3)**2 / 12}))
    num, _den = sp.fraction(sp.together(pu))
    return primitive(sp.expand(num), (u1, u2, u3))


def summary(p):
    return "total degree %d, degrees (%s) in (%s), %d terms" % (
        p.total_degree(), ", ".join(str(p.degree(g)) for g in p.gens),
        ", ".join(map(str, p.gens)), len(p.terms()))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--msolve", default=None)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    ms = args.msolve or find_msolve()
    print("msolve:", ms, subprocess.run([ms, "-V"], capture_output=True, text=True).stdout.strip())
    for om in (1, 2):
        t0 = time.time()
        txt = msolve_input(om)
        t1 = time.time()
        with tempfile.TemporaryDirectory() as tmp:
            fi, fo = os.path.join(tmp, "in.ms"), os.path.join(tmp, "out.ms")
            open(fi, "w").write(txt)
            c0 = os.times()
            subprocess.run([ms, "-e", "4", "-t", str(args.threads), "-f", fi, "-o", fo],
                           check=True, capture_output=True)
            c1 = os.times()
            out = open(fo).read()
        t2 = time.time()
        basis = [primitive(e, (m.a, m.b, m.c)) for e in parse_basis(out)]
        sq = [sp.factor_list(p.as_expr()) for p in basis]
        ref = [m.to_text(p.as_expr(), (m.a, m.b, m.c)) for p in basis]
        with open(os.path.join(DATA, "dv_om%d_reference.txt" % om), "w") as f:
            f.write("\n".join(ref) + "\n")
        us = [to_u(p.as_expr()) for p in basis]
        with open(os.path.join(DATA, "dv_om%d_u.txt" % om), "w") as f:
            f.write("\n".join(m.to_text(p.as_expr(), (u1, u2, u3)) for p in us) + "\n")
        t3 = time.time()
        print("OM%d: sympy D + input %.2f s; msolve -e 4 wall %.2f s (child cpu %.2f s); "
              "post-processing %.2f s" % (om, t1 - t0, t2 - t1,
                                          (c1.children_user + c1.children_system)
                                          - (c0.children_user + c0.children_system), t3 - t2))
        print("  basis length %d" % len(basis))
        for p, fl, pu in zip(basis, sq, us):
            print("  (a,b,c):", summary(p))
            print("     factors over Q:", [(sp.Poly(g, m.a, m.b, m.c).total_degree(), e)
                                           for g, e in fl[1]])
            print("  (u):    ", summary(pu))


if __name__ == "__main__":
    main()
