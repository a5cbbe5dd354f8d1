//! The cusp curves in joint space with exact equations (issue 15, item 4).
//!
//! A cusp curve of the DV is a space curve; its projection to (u1, u2) lies in the zero set of
//! the 3D projection's level-2 polynomials (the discriminant of the DV in u3 vanishes on the
//! projection of its singular locus). Here, on each slice rho1 = r given:
//!
//! 1. the cusps of the DV slice (`elim::slice::cusps::slice_cusps_of`: singular points isolated exactly,
//!    the kind decided by exact sign tests) with a real pose above: `krawczyk` when a Krawczyk
//!    test proves a real triple point whose u2/u3 enclosure isolates the cusp
//!    (`elim::slice::cusp_cert`), `float` when only an f64 search found one;
//! 2. each cusp's u2, an exact algebraic number, is assigned to the level-2 polynomial
//!    f_k(u1, u2) that vanishes there, by an exact sign test of f_k(r^2, .) at it.
//!
//! So the result states, exactly: the cusp of slice rho1 = r at (u2, u3) lies on f_k(u1, u2) = 0,
//! and (for `krawczyk`) a real pose of the DKP lies above it. The curves are the f_k that carry
//! cusps; the points along them are the slices' cusps.

use super::dvcache::proven_dv;
use super::project3d::project3d_logged;
use super::slice::at_x;
use crate::poly::MPoly;
use crate::robot::{Design, Om};
use rayon::prelude::*;
use rug::Rational;
use serde::Serialize;

/// A cusp of one slice.
#[derive(Clone, Debug, Serialize)]
pub struct SliceCuspPoint {
    pub rho1: String,
    /// Isolating intervals of u2 = rho2^2 and u3 = rho3^2.
    pub u2: [String; 2],
    pub u3: [String; 2],
    /// (rho1, rho2, rho3), decimal, for plots.
    pub rho_approx: [f64; 3],
    /// "krawczyk" (a certified real triple point above) or "float" (f64 search only).
    pub real_pose: &'static str,
}

/// A level-2 polynomial that carries cusps, and the cusps on it.
#[derive(Clone, Debug, Serialize)]
pub struct CuspCurve {
    /// f(u1, u2), exact, primitive.
    pub projection: String,
    pub degree: u32,
    pub cusps: Vec<SliceCuspPoint>,
}

#[derive(Clone, Debug, Serialize)]
pub struct CuspCurves {
    pub om: u8,
    pub g: String,
    pub h: String,
    pub slices: Vec<String>,
    pub curves: Vec<CuspCurve>,
    /// Cusps whose u2 is on no level-2 polynomial (none expected: that would contradict the
    /// projection; listed, not hidden).
    pub unassigned: Vec<SliceCuspPoint>,
    pub claims: &'static str,
}

pub const CLAIMS: &str = "each listed cusp is a cusp of the DV slice rho1 = r (isolated exactly, kind by exact sign tests), its u2 is a root of the curve's projection polynomial f(r^2, u2) (exact sign test); real_pose krawczyk: a real DKP solution above it is proven (Krawczyk), float: found by an f64 search only. The curves are the level-2 polynomials of the 3D projection that carry cusps on these slices; between the slices nothing is claimed";

/// The cusp curves of `om` for `design` in the box (rho lo/hi per axis), sampled on `rho1s`.
pub fn cusp_curves(design: &Design, om: Om, bbox: &[Rational; 6], rho1s: &[Rational], budget: std::time::Duration) -> Result<CuspCurves, String> {
    let proven = proven_dv(design, om)?;
    let u = super::cad3d::ubox(bbox);
    let projection = project3d_logged(&proven.dv.factors, &u, budget, false).map_err(|a| format!("the 3D projection did not finish: {}", a.reason))?;
    let level2: &[MPoly] = &projection.level2;
    let per_slice: Vec<Vec<(Vec<usize>, SliceCuspPoint)>> = rho1s
        .par_iter()
        .map(|r| {
            let (cusps, _) = crate::elim::slice::cusps::slice_cusps_of(design, om, &proven.dv.poly, r, 40);
            let a = Rational::from(r * r);
            cusps
                .iter()
                .filter(|c| (u[2] < c.point.x.0 && c.point.x.1 < u[3]) && (u[4] < c.point.y.0 && c.point.y.1 < u[5]))
                .map(|c| {
                    let on: Vec<usize> = (0..level2.len())
                        .filter(|&k| {
                            let g = at_x(&level2[k], &a);
                            !g.is_zero() && c.point.x_exact.sign_of_poly(&g) == std::cmp::Ordering::Equal
                        })
                        .collect();
                    let mid = |b: &(Rational, Rational)| ((b.0.to_f64() + b.1.to_f64()) / 2.0).max(0.0).sqrt();
                    let point = SliceCuspPoint {
                        rho1: r.to_string(),
                        u2: [c.point.x.0.to_string(), c.point.x.1.to_string()],
                        u3: [c.point.y.0.to_string(), c.point.y.1.to_string()],
                        rho_approx: [r.to_f64(), mid(&c.point.x), mid(&c.point.y)],
                        real_pose: if c.certified.as_ref().is_some_and(|k| k.inside_cusp_box) { "krawczyk" } else { "float" },
                    };
                    (on, point)
                })
                .collect()
        })
        .collect();
    // a cusp where two projection curves cross lies on both: it joins the one that carries the
    // most cusps (the curve it belongs to), and the claim "it lies on f = 0" holds for either
    let mut carried = vec![0usize; level2.len()];
    for (on, _) in per_slice.iter().flatten() {
        for &k in on {
            carried[k] += 1;
        }
    }
    let mut curves: Vec<(usize, Vec<SliceCuspPoint>)> = Vec::new();
    let mut unassigned = Vec::new();
    for (on, p) in per_slice.into_iter().flatten() {
        match on.iter().copied().max_by_key(|&k| (carried[k], std::cmp::Reverse(k))) {
            Some(k) => match curves.iter_mut().find(|(j, _)| *j == k) {
                Some((_, v)) => v.push(p),
                None => curves.push((k, vec![p])),
            },
            None => unassigned.push(p),
        }
    }
    curves.sort_by_key(|(k, _)| *k);
    Ok(CuspCurves {
        om: om.number(),
        g: design.g.to_string(),
        h: design.h.to_string(),
        slices: rho1s.iter().map(|r| r.to_string()).collect(),
        curves: curves
            .into_iter()
            .map(|(k, cusps)| CuspCurve { projection: level2[k].to_string_with(&["u1", "u2"]), degree: level2[k].degree().unwrap_or(0), cusps })
            .collect(),
        unassigned,
        claims: CLAIMS,
    })
}
