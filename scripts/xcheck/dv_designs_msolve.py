#!/usr/bin/env python3
"""Reference DVs of designs other than g = h = 1, by msolve's elimination (not a dependency of
rps3): the equations of the design are derived from the geometry (msolve_designs.py), D is their
Jacobian determinant (sympy), and msolve -e 4 eliminates the four unknowns from
(F1 - a, F2 - b, F3 - c, N, D). The result, in u = rho^2 (to_u of dv_msolve.py), is written to
tests/data/dv_design_<g>_<h>_om<k>_u.txt; tests/elim/dv_designs.rs compares rps3's DV with it.
Usage: python3 scripts/xcheck/dv_designs_msolve.py G H OM [OM ...]
"""
import os, subprocess, sys, tempfile, time
import sympy as sp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dkp_model as m  # noqa: E402
import msolve_designs as d  # noqa: E402
from dv_msolve import parse_basis, primitive, to_u, u1, u2, u3  # noqa: E402

DATA = os.path.join(HERE, "..", "..", "tests", "data")


def integer(e, gens):
    """e with its denominators cleared (msolve reads integer coefficients)."""
    return sp.Poly(e, *gens).clear_denoms()[1].as_expr()


def dv(g, h, om):
    xs, F, n = d.rational_form(g, h, om)
    det = sp.expand(sp.Matrix(F + [n]).jacobian(sp.Matrix(xs)).det(method="berkowitz"))
    gens = list(xs) + [m.a, m.b, m.c]
    eqs = [integer(e, gens) for e in (F[0] - m.a, F[1] - m.b, F[2] - m.c, n, det)]
    txt = ",".join(map(str, gens)) + "\n0\n" + ",\n".join(m.to_text(e, gens) for e in eqs) + "\n"
    with tempfile.TemporaryDirectory() as tmp:
        fi, fo = os.path.join(tmp, "in.ms"), os.path.join(tmp, "out.ms")
        open(fi, "w").write(txt)
        subprocess.run([m.find_msolve(), "-e", "4", "-t", "1", "-f", fi, "-o", fo], check=True, capture_output=True)
        out = open(fo).read()
    return [to_u(primitive(e, (m.a, m.b, m.c)).as_expr()) for e in parse_basis(out)]


def main():
    g, h = sys.argv[1], sys.argv[2]
    for om in map(int, sys.argv[3:]):
        t = time.time()
        basis = dv(g, h, om)
        name = "dv_design_%s_%s_om%d_u.txt" % (g.replace("/", "o"), h.replace("/", "o"), om)
        with open(os.path.join(DATA, name), "w") as f:
            f.write("\n".join(m.to_text(p.as_expr(), (u1, u2, u3)) for p in basis) + "\n")
        print("g = %s, h = %s, OM%d: %d generator(s), %.1f s -> tests/data/%s" % (g, h, om, len(basis), time.time() - t, name))


if __name__ == "__main__":
    main()
