//! Blow-ups at the triple points (0, u0, 0), u0 in {0, +-1/sqrt3}, of the side faces (OM2)
//!
//! OM2's G vanishes to order 3 at the four equator points z = 0, q = (qa, qb, w) = (+-1, +-1/sqrt3,
//! 0) (up to scale): side faces 1, 2 at (z, u, v) = (0, +-1/sqrt3, 0), and at the two points where
//! the singular circle meets the equator, q = (0, +-1, 0): faces 3, 4 at (0, 0, 0). There the Hessian of G
//! vanishes, so no C leaf can hold them. A `B` leaf blows up at the point p = (0, sigma y, 0),
//! y = sqrt(1/3), computed exactly in Q(y) (coefficients a + b y, y^2 = 1/3): the order >= 3 is
//! checked exactly (both a and b vanish), then the blown-up V / r^2 and W / r are enclosed in
//! intervals and tested as for the apex, in 3D and, for the chart boundary, on the plane v = 0.

use super::cube::*;
use super::*;

/// Poly3 from interval coefficients (exponent, enclosure).
pub(super) fn poly3_from_intervals(n: [usize; 3], terms: &[([usize; 3], F64I)]) -> Poly3 {
    let mut val = vec![0.0; n[0] * n[1] * n[2]];
    let mut err = vec![0.0; val.len()];
    for (e, iv) in terms {
        let i = (e[0] * n[1] + e[1]) * n[2] + e[2];
        // Several terms may land on one index: add enclosures.
        let cur = F64I::new(val[i] - err[i], val[i] + err[i]).add(*iv);
        let mid = 0.5 * (cur.lo + cur.hi);
        val[i] = mid;
        err[i] = (mid - cur.lo).max(cur.hi - mid).next_up();
    }
    Poly3 { n, val, err }
}

/// p(z, u, v) re-expanded at u = u0 + s with u0 = y symbolic, reduced by y^2 = 1/3: variables
/// (z, s, v, y), degree <= 1 in y.
pub(super) fn shift_to_algebraic(p: &MPoly, sigma: i32) -> MPoly {
    let n = 4;
    if sigma == 0 {
        // The rational point u0 = 0: no shift (y unused).
        return p.compose(&[MPoly::var(n, 0), MPoly::var(n, 1), MPoly::var(n, 2)]);
    }
    let images = [MPoly::var(n, 0), &MPoly::var(n, 1) + &MPoly::var(n, 3), MPoly::var(n, 2)];
    let m = &(&MPoly::var(n, 3) * &MPoly::var(n, 3)) - &MPoly::constant(n, Rational::from((1, 3)));
    p.compose(&images).rem_monic(&m, 3)
}

/// The blow-up in chart j of the active axes of a (z, s, v, y) polynomial, divided by r^d0,
/// with y = sigma sqrt(1/3) enclosed: None if a term has degree < d0 in the active axes.
pub(super) fn algebraic_blow_up(p: &MPoly, active: &[usize], j: usize, d0: usize, sigma: i32) -> Option<Poly3> {
    let y = F64I::from_rational(&Rational::from((1, 3))).sqrt()?;
    let y = if sigma < 0 { y.neg() } else { y };
    let others: Vec<usize> = active.iter().copied().filter(|&i| i != j).collect();
    let mut terms = Vec::new();
    for (e, c) in p.terms() {
        if active.len() == 2 && e[2] > 0 {
            continue; // the plane v = 0
        }
        let deg: usize = active.iter().map(|&i| e[i] as usize).sum();
        if deg < d0 {
            return None;
        }
        let mut ex = [0usize; 3];
        ex[0] = deg - d0;
        for (slot, &o) in others.iter().enumerate() {
            ex[slot + 1] = e[o] as usize;
        }
        let mut iv = F64I::from_rational(c);
        if e[3] == 1 {
            iv = iv.mul(y);
        }
        terms.push((ex, iv));
    }
    let n: [usize; 3] = std::array::from_fn(|k| terms.iter().map(|(e, _)| e[k] + 1).max().unwrap_or(1));
    Some(poly3_from_intervals(n, &terms))
}

/// The `B` leaf polynomials at (0, sigma/sqrt3, 0) of one face: 3D charts (3) and boundary
/// charts (2), or None when F does not vanish to order 3 there (exactly).
pub struct TriplePoint {
    pub sigma: i32,
    pub charts3: Vec<CritPolys>,
    pub charts2: Vec<CritPolys>,
    /// The weighted blow-up with weights (2, 1, 1) on (z, s, v) (see [`weighted_blow_up`]): per
    /// chart (axis j, side of x_j, polynomials), when F has weighted order >= 4 there.
    pub weighted: Vec<(usize, i8, CritPolys)>,
    /// The weighted order of F at the point.
    pub weighted_order: u32,
}

/// Weights of the weighted blow-up at a triple point (z, s, v): OM1's F has no terms of weighted
/// degree < 5 there (its homogeneous cubic part is only s z^2, and F vanishes on the whole line
/// {z = 0, u = u0}), so the homogeneous blow-up degenerates along the v direction.
pub const TRIPLE_WEIGHTS: [u32; 3] = [2, 1, 1];

/// The weighted blow-up in chart (j, side) of a (z, s, v, y) polynomial: x_j = side rho^w_j,
/// x_i = t_i rho^w_i, divided by rho^d0, with y = sigma sqrt(1/3) enclosed; variables
/// (rho, t_a, t_b) (a < b the other axes). None if a term has weighted degree < d0.
pub(super) fn weighted_blow_up(p: &MPoly, j: usize, side: i8, d0: u32, sigma: i32) -> Option<Poly3> {
    let y = F64I::from_rational(&Rational::from((1, 3))).sqrt()?;
    let y = if sigma < 0 { y.neg() } else { y };
    let others: Vec<usize> = (0..3).filter(|&i| i != j).collect();
    let mut terms = Vec::new();
    for (e, c) in p.terms() {
        let deg: u32 = (0..3).map(|i| TRIPLE_WEIGHTS[i] * e[i]).sum();
        if deg < d0 {
            return None;
        }
        let ex = [(deg - d0) as usize, e[others[0]] as usize, e[others[1]] as usize];
        let mut iv = F64I::from_rational(c);
        if side < 0 && e[j] % 2 == 1 {
            iv = iv.neg();
        }
        if e[3] == 1 {
            iv = iv.mul(y);
        }
        terms.push((ex, iv));
    }
    let n: [usize; 3] = std::array::from_fn(|k| terms.iter().map(|(e, _)| e[k] + 1).max().unwrap_or(1));
    Some(poly3_from_intervals(n, &terms))
}

pub fn triple_point(f: &MPoly, dq: u32, sigma: i32) -> Option<TriplePoint> {
    let fs = shift_to_algebraic(f, sigma);
    // Exactly: no term of degree < 3 in (z, s, v) (a + b y = 0 iff a = b = 0, y irrational).
    if fs.terms().any(|(e, _)| e[0] + e[1] + e[2] < 3) {
        return None;
    }
    // The sign of y only enters the enclosures; the exact vanishing holds for both roots.
    let (v, w) = crit_mpolys(f, dq);
    let vs: Vec<MPoly> = v.iter().map(|p| shift_to_algebraic(p, sigma)).collect();
    let ws: Vec<Vec<MPoly>> = w.iter().map(|r| r.iter().map(|p| shift_to_algebraic(p, sigma)).collect()).collect();
    let mut charts3 = Vec::new();
    for j in 0..3 {
        let g: Option<Vec<Poly3>> = vs.iter().map(|p| algebraic_blow_up(p, &[0, 1, 2], j, 2, sigma)).collect();
        let h: Option<Vec<Vec<Poly3>>> = ws.iter().map(|r| r.iter().map(|p| algebraic_blow_up(p, &[0, 1, 2], j, 1, sigma)).collect()).collect();
        charts3.push(CritPolys { v: g?, w: h?, off_zero: Vec::new() });
    }
    let mut charts2 = Vec::new();
    for j in 0..2 {
        let g: Option<Vec<Poly3>> = vs[..2].iter().map(|p| algebraic_blow_up(p, &[0, 1], j, 2, sigma)).collect();
        let h: Option<Vec<Vec<Poly3>>> = ws[..2].iter().map(|r| r[..2].iter().map(|p| algebraic_blow_up(p, &[0, 1], j, 1, sigma)).collect()).collect();
        charts2.push(CritPolys { v: g?, w: h?, off_zero: Vec::new() });
    }
    // Weighted: G_i = V_i / rho^(d - w_i), H_ik = W_ik / rho^(d - w_i - w_k) = (D W D)_ik with
    // D = diag(rho^(w_i - d/2)): congruent to W for rho > 0, so the same inertia.
    let d = fs.terms().map(|(e, _)| (0..3).map(|i| TRIPLE_WEIGHTS[i] * e[i]).sum::<u32>()).min().unwrap_or(0);
    let mut weighted = Vec::new();
    if d >= 4 {
        for j in 0..3 {
            for side in [1i8, -1] {
                let g: Option<Vec<Poly3>> = (0..3).map(|i| weighted_blow_up(&vs[i], j, side, d - TRIPLE_WEIGHTS[i], sigma)).collect();
                let h: Option<Vec<Vec<Poly3>>> = (0..3).map(|i| (0..3).map(|k| weighted_blow_up(&ws[i][k], j, side, d - TRIPLE_WEIGHTS[i] - TRIPLE_WEIGHTS[k], sigma)).collect()).collect();
                if let (Some(g), Some(h)) = (g, h) {
                    weighted.push((j, side, CritPolys { v: g, w: h, off_zero: Vec::new() }));
                }
            }
        }
        if weighted.len() != 6 {
            weighted.clear();
        }
    }
    Some(TriplePoint { sigma, charts3, charts2, weighted, weighted_order: d })
}

/// Dyadic outward rounding to multiples of 2^-40 (exact centres in the local checks).
pub(super) fn dy_down(x: f64) -> f64 {
    ((x * 1099511627776.0).floor() / 1099511627776.0).min(x.next_down())
}
pub(super) fn dy_up(x: f64) -> f64 {
    ((x * 1099511627776.0).ceil() / 1099511627776.0).max(x.next_up())
}

/// The check of a `B` leaf: a side-face slab box holding p = (0, sigma/sqrt3, 0) (in the open u
/// range, on the boundary v = 0) with G of order >= 3 at p, and no extremum of G (3D charts) nor
/// of G on v = 0 (2D charts) in the blow-up around p.
pub fn check_triple(tp: &[Option<TriplePoint>], lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    check_triple_bounded(tp, None, lo, hi)
}

/// [`check_triple`], where the boundary part (no extremum of D restricted to v = 0) may also be
/// proven directly on the box's face v = 0 by the boundary test of the C leaves (`v0`: the
/// face's [`CubePolys::crit_v0`], with the z^m K split): OM1's F is z^2 K(u) on v = 0 with K
/// vanishing simply at the triple point, so the blown-up boundary Hessian is only semidefinite
/// along the equator line z = 0 while 2 P K_u - dq K P_u excludes 0 near it.
pub fn check_triple_bounded(tp: &[Option<TriplePoint>], v0: Option<&CritPolys>, lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    let Some(y) = F64I::from_rational(&Rational::from((1, 3))).sqrt() else { return false };
    if !(lo[0] <= 0.0 && hi[0] >= 0.0 && lo[2] == 0.0) {
        return false;
    }
    for t in tp.iter().flatten() {
        let u0 = match t.sigma {
            0 => F64I::ZERO,
            s if s < 0 => y.neg(),
            _ => y,
        };
        if !(lo[1] <= u0.lo && u0.hi <= hi[1]) {
            continue;
        }
        // r-range of chart j: [lo_j - p_j, hi_j - p_j], outward.
        let p = [F64I::ZERO, u0, F64I::ZERO];
        let rr = |j: usize| (dy_down(F64I::point(lo[j]).sub(p[j]).lo), dy_up(F64I::point(hi[j]).sub(p[j]).hi));
        let ok3 = || {
            (0..3).all(|j| {
                let (a, b) = rr(j);
                cube_no_extremum(&t.charts3[j], [a, -1.0, -1.0], [b, 1.0, 1.0], LOCAL_DEPTH + 2, false)
            })
        };
        let direct = || {
            v0.is_some_and(|cv| {
                let mut h0 = *hi;
                h0[2] = lo[2];
                cube_no_extremum(cv, *lo, h0, LOCAL_DEPTH, true)
            })
        };
        let ok2 = direct()
            || (0..2).all(|j| {
                let (a, b) = rr(j);
                cube_no_extremum(&t.charts2[j], [a, -1.0, 0.0], [b, 1.0, 0.0], LOCAL_DEPTH + 2, true)
            });
        // Either 3D test will do; the weighted one first: where it exists (OM1) the homogeneous
        // one runs out of cells, and where it does not (OM2) it costs nothing.
        if ok2 && (check_weighted(t, u0, lo, hi) || ok3()) {
            return true;
        }
    }
    false
}

/// The weighted 3D test of a `B` leaf: every point x != p of the box has, for j the axis
/// maximising |x_i - p_i|^(1/w_i) and side the sign of x_j - p_j, rho = |x_j - p_j|^(1/w_j) in
/// [0, rho_j] (rho_j from the box, rounded up) and |t_i| <= 1 (restricted to [0, 1] or [-1, 0]
/// when the box lies on one side of p along i); on that chart no cell may hold a zero of G with
/// a semidefinite H.
pub(super) fn check_weighted(t: &TriplePoint, u0: F64I, lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    if t.weighted.is_empty() {
        return false;
    }
    let p = [F64I::ZERO, u0, F64I::ZERO];
    // Box offsets x_i - p_i enclosed: [dlo_i, dhi_i] outward.
    let dlo: [f64; 3] = std::array::from_fn(|i| F64I::point(lo[i]).sub(p[i]).lo);
    let dhi: [f64; 3] = std::array::from_fn(|i| F64I::point(hi[i]).sub(p[i]).hi);
    t.weighted.iter().all(|(j, side, cps)| {
        let (j, side) = (*j, *side);
        let reach = if side > 0 { dhi[j] } else { -dlo[j] };
        if !(reach > 0.0) {
            return true; // no box point on this side of p along j
        }
        let rho = match TRIPLE_WEIGHTS[j] {
            1 => dy_up(reach),
            2 => dy_up(reach.sqrt().next_up()),
            _ => return false,
        };
        let others: Vec<usize> = (0..3).filter(|&i| i != j).collect();
        let tl: Vec<f64> = others.iter().map(|&i| if dlo[i] >= 0.0 { 0.0 } else { -1.0 }).collect();
        let th: Vec<f64> = others.iter().map(|&i| if dhi[i] <= 0.0 { 0.0 } else { 1.0 }).collect();
        cube_no_extremum(cps, [0.0, tl[0], tl[1]], [rho, th[0], th[1]], LOCAL_DEPTH + 2, false)
    })
}

