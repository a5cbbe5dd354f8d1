#!/usr/bin/env python3
"""Check Singular's elimination (dv_singular.sing, /tmp/dv_om*_singular.txt) against msolve's
(tests/data/dv_om*_reference.txt): equal up to a nonzero rational factor, generator by generator.
Also re-derives dv_om*_u.txt from the reference and checks it matches the stored file.
Usage: python3 scripts/xcheck/compare_dv.py"""
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dkp_model as m  # noqa: E402
from dv_msolve import DATA, to_u, u1, u2, u3  # noqa: E402

loc = {"a": m.a, "b": m.b, "c": m.c, "u1": u1, "u2": u2, "u3": u3}


def read(path):
    txt = open(path).read().replace("^", "**").replace("\n", " ").strip()
    return [sp.sympify(p, locals=loc) for p in txt.split(",") if p.strip()] \
        if "," in txt else [sp.sympify(l.replace("^", "**"), locals=loc)
                            for l in open(path).read().splitlines() if l.strip()]


ok = True
for om in (1, 2):
    ref = read(os.path.join(DATA, "dv_om%d_reference.txt" % om))
    sing = read("/tmp/dv_om%d_singular.txt" % om)
    same = len(ref) == len(sing) and all(
        sp.Poly(r, m.a, m.b, m.c).primitive()[1] in
        (sp.Poly(s, m.a, m.b, m.c).primitive()[1], -sp.Poly(s, m.a, m.b, m.c).primitive()[1])
        for r, s in zip(ref, sing))
    stored_u = read(os.path.join(DATA, "dv_om%d_u.txt" % om))
    same_u = [to_u(r) for r in ref] == [sp.Poly(s, u1, u2, u3) for s in stored_u]
    print("OM%d: msolve == Singular: %s; u-form reproducible: %s" % (om, same, same_u))
    ok = ok and same and same_u
sys.exit(0 if ok else 1)
