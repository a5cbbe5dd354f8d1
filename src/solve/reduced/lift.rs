//! From the reduced search (`reduced`) to the answer: poses lifted back to (z, q), with x, y and
//! a certified det A sign, and the schema-5 certificate.

use crate::solve::compiled::{Box4, CompiledPoly, PowerTable};
use super::{krawczyk_proves_bits, Box2, line_krawczyk, LineResult, Node1, Node2, Reduced2Result, ReducedSystem, Sol1, Sol2};
use super::form::ReducedForm;
use crate::solve::{exact, exact_into, PoseSolution};
use crate::cert::{DkpClaim, LineSolution, ReducedDkpCertificate, ReducedSolutionBox, TreeTokens, DKP_SCHEMA_V5};
use crate::interval::F64I;
use crate::robot::DkpSystem;
use rug::Rational;

/// x / y for intervals, None when y may vanish.
fn div(x: F64I, y: F64I) -> Option<F64I> {
    Some(x.mul(y.recip()?))
}

/// The chart-representative lift (u > 0) with z of sign `zs` of the points of a (W, U) box:
/// Some(box of (z, q)) when every step is defined.
fn lift_box(rs: &ReducedSystem, form: &ReducedForm, b: &[F64I; 2], zs: f64, ws: f64) -> Option<Box4> {
    let pw = super::Powers::new(b);
    let u = b[1].sqrt()?;
    let zabs = rs.zsq.eval(&pw).sqrt()?;
    let z = if zs > 0.0 { zabs } else { zabs.neg() };
    let p = z.mul(u);
    let v = div(rs.r1.eval(&pw).neg(), p.mul(rs.alpha_i))?;
    // c != 0: w is forced; c = 0: w = +-sqrt W (0 on the line W = 0)
    let w = if rs.c_zero {
        let r = b[0].sqrt()?;
        if ws > 0.0 { r } else { r.neg() }
    } else {
        div(rs.c, p.mul(rs.beta_i).add(v.mul(rs.m.eval(&pw))))?
    };
    let mut out = [F64I::ZERO; 4];
    out[0] = z;
    out[form.roles[0]] = u;
    out[form.roles[1]] = v;
    out[form.roles[2]] = w;
    Some(out)
}

/// D compiled once per system (a batch lifts poses of thousands of joint positions).
fn compiled_det(sys: &DkpSystem) -> std::sync::Arc<CompiledPoly> {
    static CACHE: std::sync::Mutex<Vec<(crate::poly::MPoly, std::sync::Arc<CompiledPoly>)>> = std::sync::Mutex::new(Vec::new());
    if let Ok(list) = CACHE.lock() {
        if let Some((_, c)) = list.iter().find(|(p, _)| *p == sys.jac_det) {
            return c.clone();
        }
    }
    let c = std::sync::Arc::new(CompiledPoly::new(&sys.jac_det, F64I::ZERO));
    if let Ok(mut list) = CACHE.lock() {
        if list.len() >= 8 {
            list.remove(0);
        }
        list.push((sys.jac_det.clone(), c.clone()));
    }
    c
}

/// Certified sign of det A over a box of (z, q) in the chart (u > 0 there): sign of D.
fn det_sign(d: &CompiledPoly, bx: &Box4) -> Option<i8> {
    let v = d.eval(&PowerTable::new(bx, &d.maxdeg()));
    if v.lo > 0.0 { Some(1) } else if v.hi < 0.0 { Some(-1) } else { None }
}

/// A tight box around the refined point that still passes Krawczyk (for reports), else the
/// solution box itself.
fn report_box(rs: &ReducedSystem, s: &Sol2) -> [F64I; 2] {
    for scale in [1e-10, 1e-8, 1e-6, 1e-4] {
        let r = |x: f64| scale * (1.0 + x.abs());
        let tight = [F64I::new(s.approx[0] - r(s.approx[0]), s.approx[0] + r(s.approx[0])), F64I::new(s.approx[1] - r(s.approx[1]), s.approx[1] + r(s.approx[1]))];
        if (0..2).all(|d| s.bx[d].lo <= tight[d].lo && tight[d].hi <= s.bx[d].hi) && krawczyk_proves_bits(rs, &tight, 53).is_some() {
            return tight;
        }
    }
    s.bx
}

/// The poses over each solution (chart representative u > 0): z > 0 and z < 0, and for c = 0
/// also both signs of w; two per root of the line W = 0.
pub fn poses(sys: &DkpSystem, form: &ReducedForm, rs: &ReducedSystem, res: &Reduced2Result, line: Option<&LineResult>) -> Vec<PoseSolution> {
    let d = compiled_det(sys);
    let mut out = Vec::new();
    let mut push = |approx: [f64; 2], rb: [F64I; 2], fallback: [F64I; 2], ws_list: &[f64]| {
        for &zs in &[1.0, -1.0] {
            for &ws in ws_list {
                let pt = [F64I::point(approx[0]), F64I::point(approx[1])];
                let c: [f64; 4] = match lift_box(rs, form, &pt, zs, ws) {
                    Some(b) => std::array::from_fn(|i| b[i].mid()),
                    None => continue,
                };
                let bx = lift_box(rs, form, &rb, zs, ws).or_else(|| lift_box(rs, form, &fallback, zs, ws));
                let det_a_sign = bx.as_ref().and_then(|b| det_sign(&d, b));
                let bx = bx.unwrap_or([F64I::ENTIRE; 4]);
                let x = crate::robot::algebra::eval_f64(&sys.x, &c);
                let y = crate::robot::algebra::eval_f64(&sys.y, &c);
                out.push(PoseSolution { unknowns: c, quaternion: sys.om.quaternion(&c), x, y, det_a_sign, bx });
            }
        }
    };
    let ws_2d: &[f64] = if rs.c_zero { &[1.0, -1.0] } else { &[1.0] };
    for s in &res.sols {
        push(s.approx, report_box(rs, s), s.bx, ws_2d);
    }
    for s in line.map(|l| l.sols.as_slice()).unwrap_or(&[]) {
        let tight = [F64I::ZERO, line_report_interval(rs, s)];
        push([0.0, s.approx], tight, [F64I::ZERO, s.iv], &[1.0]);
    }
    out.sort_by(|a, b| b.unknowns[0].total_cmp(&a.unknowns[0]).then(a.unknowns[1].total_cmp(&b.unknowns[1])));
    out
}

/// A tight interval around a refined root of the line that passes the 1D Krawczyk test.
fn line_report_interval(rs: &ReducedSystem, s: &Sol1) -> F64I {
    for scale in [1e-10, 1e-8, 1e-6, 1e-4] {
        let r = scale * (1.0 + s.approx.abs());
        let t = F64I::new(s.approx - r, s.approx + r);
        if !(s.iv.lo <= t.lo && t.hi <= s.iv.hi) {
            continue;
        }
        let d = rs.line_d.eval(&super::Powers::new(&[F64I::ZERO, t])).mid();
        if d != 0.0 && line_krawczyk(rs, t, s.approx, 1.0 / d).interior_of(t) {
            return t;
        }
    }
    s.iv
}

/// `(lo + hi) / 2` when it is exactly an f64 (checked with the error term of TwoSum), else None.
fn exact_midpoint(lo: f64, hi: f64) -> Option<f64> {
    let (a, b) = (0.5 * lo, 0.5 * hi);
    if a * 2.0 != lo || b * 2.0 != hi {
        return None;
    }
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s.is_finite() && err == 0.0).then_some(s)
}

fn is_midpoint(iv: F64I, x: f64) -> bool {
    exact_midpoint(iv.lo, iv.hi) == Some(x)
}

fn push_numbers(t: &mut String, xs: &[f64]) {
    for (i, v) in xs.iter().enumerate() {
        if i > 0 {
            t.push(',');
        }
        exact_into(t, *v);
    }
}

/// The 2D tree as schema-5 tokens in one string: the boxes are replayed (preorder, as the
/// checker does) so that a point equal to its box's exact midpoint can be left out.
fn tree_string(res: &Reduced2Result) -> String {
    let mut t = String::with_capacity(4 * res.tree.len() + 64);
    let mut stack: Vec<Box2> = vec![[F64I::new(0.0, 1.0), F64I::new(0.0, 1.0)]];
    for n in &res.tree {
        let b = stack.pop().unwrap_or([F64I::new(0.0, 1.0), F64I::new(0.0, 1.0)]);
        if !t.is_empty() {
            t.push(' ');
        }
        let centred = |c: &[f64; 2]| is_midpoint(b[0], c[0]) && is_midpoint(b[1], c[1]);
        match n {
            Node2::Split { dim, at } => {
                let d = *dim as usize;
                t.push('s');
                t.push(if d == 0 { '0' } else { '1' });
                if !is_midpoint(b[d], *at) {
                    t.push(':');
                    exact_into(&mut t, *at);
                }
                let (mut lo, mut hi) = (b, b);
                lo[d] = F64I::new(b[d].lo, *at);
                hi[d] = F64I::new(*at, b[d].hi);
                stack.push(hi);
                stack.push(lo);
            }
            Node2::OutsideV => t.push('v'),
            Node2::OutsideZ => t.push('z'),
            Node2::Excluded(k) => t.push_str(if *k == 0 { "e0" } else { "e1" }),
            Node2::Structured(k) => t.push_str(if *k == 0 { "t0" } else { "t1" }),
            Node2::Centred { eq, center } | Node2::Taylor { eq, center } => {
                t.push(if matches!(n, Node2::Centred { .. }) { 'c' } else { 'h' });
                t.push(if *eq == 0 { '0' } else { '1' });
                if !centred(center) {
                    t.push(':');
                    push_numbers(&mut t, center);
                }
            }
            Node2::Krawczyk { center, y } => {
                t.push_str("n:");
                if !centred(center) {
                    push_numbers(&mut t, center);
                    t.push(',');
                }
                push_numbers(&mut t, &[y[0][0], y[0][1], y[1][0], y[1][1]]);
            }
            Node2::Covered(j) => {
                t.push('l');
                t.push_str(&j.to_string());
            }
            Node2::Unresolved => t.push('u'),
        }
    }
    t
}

/// The schema-5 certificate of a finished reduced search.
pub fn certificate(sys: &DkpSystem, form: &ReducedForm, rho: &[Rational; 3], res: &Reduced2Result, line: Option<&LineResult>) -> ReducedDkpCertificate {
    let tree = TreeTokens::Joined(tree_string(res));
    let pair = |i: F64I| [exact(i.lo), exact(i.hi)];
    let solutions = res
        .sols
        .iter()
        .map(|s| ReducedSolutionBox {
            bx: [pair(s.bx[0]), pair(s.bx[1])],
            center: [exact(s.center[0]), exact(s.center[1])],
            precond: [[exact(s.y[0][0]), exact(s.y[0][1])], [exact(s.y[1][0]), exact(s.y[1][1])]],
        })
        .collect();
    let names = sys.om.unknowns();
    ReducedDkpCertificate {
        schema: DKP_SCHEMA_V5.to_string(),
        g: sys.design.g.to_string(),
        h: sys.design.h.to_string(),
        rho: std::array::from_fn(|i| rho[i].to_string()),
        om: sys.om.number(),
        unknowns: std::array::from_fn(|i| names[i].to_string()),
        roles: std::array::from_fn(|k| names[form.roles[k]].to_string()),
        equations: crate::cert::dkp_reduced::REDUCED_EQUATIONS.iter().map(|s| s.to_string()).collect(),
        domain: [["0".into(), "1".into()], ["0".into(), "1".into()]],
        solutions,
        tree,
        line_tree: line.map(|l| TreeTokens::Joined(line_tree_string(l))),
        line_solutions: line.map(|l| l.sols.iter().map(|s| LineSolution { interval: pair(s.iv), center: exact(s.center), precond: exact(s.y) }).collect()),
        claim: real_count(res, line).map(|n| DkpClaim { real_solutions: n, poses: n / 2 }).unwrap_or(DkpClaim { real_solutions: 0, poses: 0 }),
    }
}

/// Real solutions: 4 per box (c != 0), or 8 per box and 4 per root of the line (c = 0).
pub fn real_count(res: &Reduced2Result, line: Option<&LineResult>) -> Option<usize> {
    match line {
        None => Some(4 * res.sols.len()),
        Some(l) => Some(8 * res.sols.len() + 4 * l.sols.len()),
    }
}

/// The line tree as schema-5 tokens in one string (intervals replayed as in `tree_string`).
fn line_tree_string(l: &LineResult) -> String {
    let mut t = String::with_capacity(6 * l.tree.len() + 16);
    let mut stack: Vec<F64I> = vec![F64I::new(0.0, 1.0)];
    for n in &l.tree {
        let u = stack.pop().unwrap_or(F64I::new(0.0, 1.0));
        if !t.is_empty() {
            t.push(' ');
        }
        match n {
            Node1::Split(at) => {
                t.push('s');
                if !is_midpoint(u, *at) {
                    t.push(':');
                    exact_into(&mut t, *at);
                }
                stack.push(F64I::new(*at, u.hi));
                stack.push(F64I::new(u.lo, *at));
            }
            Node1::OutsideZ => t.push('z'),
            Node1::Structured => t.push('t'),
            Node1::Centred(m) => {
                t.push('c');
                if !is_midpoint(u, *m) {
                    t.push(':');
                    exact_into(&mut t, *m);
                }
            }
            Node1::Krawczyk(m, y) => {
                t.push_str("n:");
                if !is_midpoint(u, *m) {
                    exact_into(&mut t, *m);
                    t.push(',');
                }
                exact_into(&mut t, *y);
            }
            Node1::Covered(j) => {
                t.push('l');
                t.push_str(&j.to_string());
            }
            Node1::Unresolved => t.push('u'),
        }
    }
    t
}
