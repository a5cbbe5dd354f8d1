//! Singular points of a DV slice curve S(x, y) = 0 (x = u2, y = u3 for rho1 fixed), with
//! rational isolating boxes, and their classification (cusp / node / isolated point).
//!
//! Method (what is exact and what is not):
//! 1. The x-coordinates of the singular points are real roots of
//!    gx = sqfree(gcd(Res_y(S, S_y), Res_y(S_x, S_y))), the y-coordinates real roots of
//!    gy = sqfree(gcd(Res_x(S, S_x), Res_x(S_y, S_x))): exact resultants over Z and exact real
//!    root isolation (`roots`), so every singular point with x, y > 0 has its coordinates among
//!    these algebraic numbers (exact).
//! 2. Pairing: a pair (alpha, beta) of such roots is *rejected* when interval evaluation (exact
//!    rational endpoints) of S, S_x or S_y on the refined box excludes 0 (rigorous). A pair that
//!    survives refinement to 2^-bits is kept; that it is a singular point is then not proven
//!    exactly (a coincidence of unrelated roots within 2^-bits is not excluded).
//! 3. Kind, from H = S_xx S_yy - S_xy^2 (the Hessian determinant): H < 0 on the box: node (two
//!    real branches cross); H > 0: isolated real point; 0 in H(box) and alpha a root of
//!    gcd(gx, Res_y(S_y, H)) and beta a root of gcd(gy, Res_x(S_x, H)) (exact tests): cusp
//!    (degenerate singular point, H = 0: the fibre has a triple solution); otherwise undecided.
//!    That a *real pose* lies above a cusp is not checked by `singular_points`. `slice_cusps`
//!    finds one with an f64 search (`preimage`: numerical evidence, residual < 1e-7) and then
//!    tries to certify the real triple point with a Krawczyk test on the cusp system
//!    (`cusp_cert`, MPFR intervals): `SliceCusp::certified` (see that module for the statement).

use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use crate::roots::algebraic::{real_roots, AlgebraicReal};
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// Kind of a singular point of a plane curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SingularKind {
    Cusp,
    Node,
    Isolated,
    Undecided,
}

/// A singular point of the slice curve in the positive quadrant.
#[derive(Clone, Debug)]
pub struct SingularPoint {
    /// Isolating boxes of the coordinates (u_j, u_k).
    pub x: (Rational, Rational),
    pub y: (Rational, Rational),
    /// Their defining polynomials' roots (exact algebraic numbers).
    pub x_exact: AlgebraicReal,
    pub y_exact: AlgebraicReal,
    pub kind: SingularKind,
    /// One line on how the kind was decided.
    pub why: String,
}

fn to_upoly(p: &MPoly, var: usize) -> UPoly {
    let p = if p.is_zero() { p.clone() } else { p.primitive_part() };
    let deg = p.degree_in(var).unwrap_or(0) as usize;
    let mut c = vec![Integer::new(); deg + 1];
    for (e, q) in p.terms() {
        c[e[var] as usize] = q.numer().clone();
    }
    UPoly::from_coeffs(c)
}

/// gcd of univariates, treating zero as neutral.
fn ugcd(a: &UPoly, b: &UPoly) -> UPoly {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    a.gcd(b)
}

/// Interval [lo, hi] of p over the box (all coordinates > 0 assumed: monotone powers).
fn eval_box(p: &MPoly, bx: &[(Rational, Rational); 2]) -> (Rational, Rational) {
    let mut lo = Rational::new();
    let mut hi = Rational::new();
    for (e, c) in p.terms() {
        let mut mlo = Rational::from(1);
        let mut mhi = Rational::from(1);
        for (i, &k) in e.iter().enumerate() {
            for _ in 0..k {
                mlo *= &bx[i].0;
                mhi *= &bx[i].1;
            }
        }
        if *c >= 0 {
            lo += Rational::from(c * &mlo);
            hi += Rational::from(c * &mhi);
        } else {
            lo += Rational::from(c * &mhi);
            hi += Rational::from(c * &mlo);
        }
    }
    (lo, hi)
}

fn excludes_zero(iv: &(Rational, Rational)) -> Option<Ordering> {
    if iv.0 > 0 {
        Some(Ordering::Greater)
    } else if iv.1 < 0 {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// Singular points of S(x, y) = 0 with x > 0 and y > 0, classified. `bits`: the final box
/// width is 2^-bits.
pub fn singular_points(s: &MPoly, bits: u32) -> Vec<SingularPoint> {
    assert_eq!(s.nvars(), 2);
    let sx = s.derivative(0);
    let sy = s.derivative(1);
    let sxx = sx.derivative(0);
    let syy = sy.derivative(1);
    let sxy = sx.derivative(1);
    let h = &(&sxx * &syy) - &(&sxy * &sxy);
    let gx = ugcd(&to_upoly(&s.resultant(&sy, 1), 0), &to_upoly(&sx.resultant(&sy, 1), 0));
    let gy = ugcd(&to_upoly(&s.resultant(&sx, 0), 1), &to_upoly(&sy.resultant(&sx, 0), 1));
    if gx.is_zero() || gy.is_zero() || gx.degree() == Some(0) || gy.degree() == Some(0) {
        return Vec::new();
    }
    let gx = gx.square_free_part();
    let gy = gy.square_free_part();
    let cx = ugcd(&gx, &to_upoly(&sy.resultant(&h, 1), 0));
    let cy = ugcd(&gy, &to_upoly(&sx.resultant(&h, 0), 1));
    let positive = |v: Vec<AlgebraicReal>| -> Vec<AlgebraicReal> {
        v.into_iter().filter(|r| r.signum() == Ordering::Greater).collect()
    };
    let mut xs = positive(real_roots(&gx));
    let mut ys = positive(real_roots(&gy));
    let width = Rational::from((1, 1)) >> bits;
    for r in xs.iter_mut().chain(ys.iter_mut()) {
        r.refine_to_width(&width);
    }
    let mut out = Vec::new();
    for a in &xs {
        for b in &ys {
            let bx = [a.enclosure(), b.enclosure()];
            // Positive boxes only (the enclosure of a positive root may start at 0).
            if bx[0].0 < 0 || bx[1].0 < 0 {
                continue;
            }
            let rejected = [s, &sx, &sy].iter().any(|p| excludes_zero(&eval_box(p, &bx)).is_some());
            if rejected {
                continue;
            }
            let (kind, why) = match excludes_zero(&eval_box(&h, &bx)) {
                Some(Ordering::Less) => (SingularKind::Node, "Hessian determinant < 0 on the box (interval)".to_string()),
                Some(_) => (SingularKind::Isolated, "Hessian determinant > 0 on the box (interval)".to_string()),
                None => {
                    let mut a2 = a.clone();
                    let mut b2 = b.clone();
                    let on_cx = cx.degree().unwrap_or(0) > 0 && a2.sign_of(&cx) == Ordering::Equal;
                    let on_cy = cy.degree().unwrap_or(0) > 0 && b2.sign_of(&cy) == Ordering::Equal;
                    if on_cx && on_cy {
                        (SingularKind::Cusp, "x root of gcd(gx, Res_y(S_y, H)), y root of gcd(gy, Res_x(S_x, H)) (exact), 0 in H(box)".to_string())
                    } else {
                        (SingularKind::Undecided, "0 in H(box) but the exact cusp test failed".to_string())
                    }
                }
            };
            out.push(SingularPoint { x: bx[0].clone(), y: bx[1].clone(), x_exact: a.clone(), y_exact: b.clone(), kind, why });
        }
    }
    out
}

/// Rational bounds lo <= sqrt(u_lo), sqrt(u_hi) <= hi, with 2^-bits resolution (u >= 0).
pub fn sqrt_box(u: &(Rational, Rational), bits: u32) -> (Rational, Rational) {
    let scale = Integer::from(1) << (2 * bits);
    let lo_scaled = Rational::from(&u.0 * &scale).floor().numer().clone();
    let hi_scaled = Rational::from(&u.1 * &scale).ceil().numer().clone();
    let lo = if lo_scaled <= 0 { Integer::new() } else { lo_scaled.sqrt() };
    let hi = if hi_scaled <= 0 { Integer::new() } else { hi_scaled.sqrt() + 1u32 };
    let den = Integer::from(1) << bits;
    (Rational::from((lo, den.clone())), Rational::from((hi, den)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::parse_poly;

    #[test]
    fn cusp_node_and_isolated_point_of_classic_curves() {
        let n = ["x", "y"];
        // cusp at (1, 1): (y-1)^2 = (x-1)^3
        let c = parse_poly("(y-1)^2 - (x-1)^3", &n).unwrap();
        let p = singular_points(&c, 30);
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].kind, SingularKind::Cusp);
        // node at (2, 2): (y-2)^2 = (x-2)^2 (x-1)
        let c = parse_poly("(y-2)^2 - (x-2)^2*(x-1)", &n).unwrap();
        let p = singular_points(&c, 30);
        assert_eq!(p.len(), 1, "{p:?}");
        assert_eq!(p[0].kind, SingularKind::Node);
        // isolated point at (2, 2): (y-2)^2 = (x-2)^2 (x-3)
        let c = parse_poly("(y-2)^2 - (x-2)^2*(x-3)", &n).unwrap();
        let p = singular_points(&c, 30);
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].kind, SingularKind::Isolated);
    }

    #[test]
    fn sqrt_box_encloses() {
        let (lo, hi) = sqrt_box(&(Rational::from(2), Rational::from(2)), 20);
        assert!(Rational::from(&lo * &lo) <= 2 && Rational::from(&hi * &hi) >= 2);
        assert!(Rational::from(&hi - &lo) < Rational::from((1, 1000)));
    }
}

/// A cusp of the slice rho_1 = r of an operation mode's DV, with the real pose found above it.
#[derive(Clone, Debug)]
pub struct SliceCusp {
    pub point: SingularPoint,
    /// A real point (z, q) of V with F(z, q) at the cusp (f64 search, residual reported).
    pub pose: crate::elim::slice::preimage::Preimage,
    /// The triple point certified by a Krawczyk test on the cusp system (`cusp_cert`), when it
    /// succeeds; see there for exactly what it proves.
    pub certified: Option<crate::elim::slice::cusp_cert::CertifiedCuspPose>,
}

/// Relative residual below which the f64 search counts as having found a real pose.
pub const POSE_RESIDUAL: f64 = 1e-7;

/// Cusps of the DV slice rho1 = r with u2, u3 > 0 and a real pose above (see the module doc;
/// the pose is found numerically). Also returns all singular points for reporting.
pub fn slice_cusps(dv: &crate::elim::dv::Dv, r: &Rational, bits: u32) -> (Vec<SliceCusp>, Vec<SingularPoint>) {
    slice_cusps_of(&crate::robot::Design::unit(), dv.om, &dv.poly, r, bits)
}

/// [`slice_cusps`] for any design: `dv_poly` is the DV P(u1, u2, u3) of `design` and `om`.
pub fn slice_cusps_of(design: &crate::robot::Design, om: crate::robot::Om, dv_poly: &MPoly, r: &Rational, bits: u32) -> (Vec<SliceCusp>, Vec<SingularPoint>) {
    let s = slice_poly_rho1(dv_poly, r);
    let pts = singular_points(&s, bits);
    let sys = crate::robot::dkp_system(design, om);
    let a = Rational::from(r * r).to_f64();
    let mut cusps = Vec::new();
    for p in &pts {
        if p.kind != SingularKind::Cusp {
            continue;
        }
        let (u2, u3) = (p.x_exact.to_f64(), p.y_exact.to_f64());
        let target = [a, (u2 + u3) / 2.0, (u2 - u3) / (2.0 * 3f64.sqrt())];
        if let Some(pose) = crate::elim::slice::preimage::real_preimage_any(&sys, target) {
            if std::env::var("RPS3_DEBUG_CUSPS").is_ok() {
                eprintln!("cusp candidate u = ({a}, {u2}, {u3}): best real point of V residual {:.3e}", pose.residual);
            }
            if pose.residual < POSE_RESIDUAL {
                let a_exact = Rational::from(r * r);
                let certified = crate::elim::slice::cusp_cert::certify_cusp_pose(&sys, &a_exact, pose.x, (&p.x_exact, &p.y_exact));
                cusps.push(SliceCusp { point: p.clone(), pose, certified });
            }
        }
    }
    (cusps, pts)
}

/// Samples of the cusp curves in joint space (rho1, rho2, rho3): the cusps (exact H = 0 test)
/// of the slices rho1 = r for each r given, chained into polylines (a point joins the nearest
/// point of the next slice when it is closer than `join`). The real pose above is NOT checked
/// here (cost); this is for plotting.
pub fn cusp_curve_polylines(dv: &crate::elim::dv::Dv, rho1s: &[Rational], join: f64) -> Vec<Vec<[f64; 3]>> {
    cusp_curve_polylines_of(&dv.poly, rho1s, join)
}

/// The DV restricted to rho1 = r, primitive, in (u2, u3).
fn slice_poly_rho1(dv_poly: &MPoly, r: &Rational) -> MPoly {
    let p = crate::elim::slice::restrict(dv_poly, 0, &Rational::from(r * r));
    if p.is_zero() {
        p
    } else {
        p.primitive_part()
    }
}

/// [`cusp_curve_polylines`] of any DV polynomial P(u1, u2, u3).
pub fn cusp_curve_polylines_of(dv_poly: &MPoly, rho1s: &[Rational], join: f64) -> Vec<Vec<[f64; 3]>> {
    let mut layers: Vec<Vec<[f64; 3]>> = Vec::new();
    for r in rho1s {
        let pts = singular_points(&slice_poly_rho1(dv_poly, r), 30);
        layers.push(
            pts.iter()
                .filter(|p| p.kind == SingularKind::Cusp)
                .map(|p| [r.to_f64(), p.x_exact.to_f64().sqrt(), p.y_exact.to_f64().sqrt()])
                .collect(),
        );
    }
    let mut lines: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut open: Vec<usize> = Vec::new(); // indices of lines ending in the previous layer
    for layer in layers {
        let mut next_open = Vec::new();
        let mut used = vec![false; open.len()];
        for p in layer {
            let mut best: Option<(usize, f64)> = None;
            for (k, &li) in open.iter().enumerate() {
                if used[k] {
                    continue;
                }
                let q = lines[li].last().copied().unwrap_or(p);
                let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                if d < join && best.map(|b| d < b.1).unwrap_or(true) {
                    best = Some((k, d));
                }
            }
            match best {
                Some((k, _)) => {
                    used[k] = true;
                    lines[open[k]].push(p);
                    next_open.push(open[k]);
                }
                None => {
                    lines.push(vec![p]);
                    next_open.push(lines.len() - 1);
                }
            }
        }
        open = next_open;
    }
    lines
}
