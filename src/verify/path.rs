//! Independent checker of `rps3/path/1` certificates (trajectories free of det A = 0).
//!
//! Uses only `robot` (to re-derive D and the DKP equations from the geometry), `interval`
//! (MPFR intervals, 128 bits; the producer used f64 intervals) and exact rationals. Checks:
//! 1. every waypoint (z, q2, q3) satisfies q2^2 + q3^2 < 1 exactly, so every segment lies in the
//!    open disk (convexity) and its lift w = +sqrt(1 - q2^2 - q3^2) is > 0: a chart
//!    representative, on which det A = sign D;
//! 2. segment k joins waypoint k to k + 1; its breaks go 0 = t_0 < ... < t_m = 1 (exact);
//! 3. on each piece [t_i, t_{i+1}] the coordinates are enclosed exactly (affine in t, endpoints
//!    computed in rationals), w by an outward MPFR square root, and D by the natural form
//!    intersected with the centred form; the enclosure must exclude 0 with the claimed sign;
//! 4. each solution box contains its waypoint, lies in the open disk, has D of the claimed sign on
//!    its whole lift, and passes a Krawczyk test for the reduced DKP at `rho` (exactly one
//!    solution inside); boxes of different labels are disjoint (distinct solutions);
//! 5. `closed` holds exactly when the first and last waypoints are equal.
//!
//! Proven then: a closed (if claimed) continuous path through the true DKP solutions in the boxes
//! (joined to the waypoints inside the convex boxes) along which det A never vanishes.

use super::VerifyError;
use crate::interval::{eval_best, eval_natural, eval_partial_natural, MpfrI, Prec};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;

const PREC: u32 = 128;
const CTX: Prec = Prec(PREC);

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

fn rat(v: &Value, what: &str) -> Result<Rational, VerifyError> {
    let s = v.as_str().ok_or_else(|| mal(format!("{what}: not a string")))?;
    s.parse::<Rational>().map_err(|_| mal(format!("{what}: '{s}' is not an exact rational")))
}

fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, VerifyError> {
    v.get(k).ok_or_else(|| mal(format!("missing field \"{k}\"")))
}

fn arr<'a>(v: &'a Value, what: &str) -> Result<&'a Vec<Value>, VerifyError> {
    v.as_array().ok_or_else(|| mal(format!("{what}: not an array")))
}

fn rat3(v: &Value, what: &str) -> Result<[Rational; 3], VerifyError> {
    let a = arr(v, what)?;
    if a.len() != 3 {
        return Err(mal(format!("{what}: expected 3 entries")));
    }
    Ok([rat(&a[0], what)?, rat(&a[1], what)?, rat(&a[2], what)?])
}

fn proj_indices(om: Om) -> ([usize; 3], usize) {
    match om {
        Om::One => ([0, 1, 2], 3),
        Om::Two => ([0, 2, 3], 1),
    }
}

/// The lifted box of a projection box given by exact bounds; None if the box misses the disk.
fn lift(om: Om, lo: &[Rational; 3], hi: &[Rational; 3]) -> Option<[MpfrI; 4]> {
    let p: [MpfrI; 3] = std::array::from_fn(|k| MpfrI::from_rational_bounds(&lo[k], &hi[k], PREC));
    let one = MpfrI::one(PREC);
    let w = one.sub(&p[1].sqr()).sub(&p[2].sqr()).sqrt()?;
    let (idx, wi) = proj_indices(om);
    let mut u: [MpfrI; 4] = std::array::from_fn(|_| MpfrI::zero(PREC));
    for k in 0..3 {
        u[idx[k]] = p[k].clone();
    }
    u[wi] = w;
    Some(u)
}

/// max over the box of q2^2 + q3^2 < 1, exactly (the box lies in the open disk).
fn box_in_open_disk(lo: &[Rational; 3], hi: &[Rational; 3]) -> bool {
    let m = |a: &Rational, b: &Rational| {
        let (x, y) = (Rational::from(a * a), Rational::from(b * b));
        if x > y { x } else { y }
    };
    m(&lo[1], &hi[1]) + m(&lo[2], &hi[2]) < 1
}

fn sign_of(d: &MPoly, u: &[MpfrI; 4]) -> Option<i8> {
    let v = eval_best(d, u, &CTX);
    if v.is_positive() {
        Some(1)
    } else if v.is_negative() {
        Some(-1)
    } else {
        None
    }
}

/// Krawczyk test for the reduced system G(x) = F(lift x) - (a, b, c) on the box [lo, hi].
fn krawczyk(om: Om, f: &[MPoly; 3], rho: &[Rational; 3], lo: &[Rational; 3], hi: &[Rational; 3]) -> bool {
    let sq = |r: &Rational| Rational::from(r * r);
    let a = sq(&rho[0]);
    let b = (sq(&rho[1]) + sq(&rho[2])) / 2u32;
    let d = sq(&rho[1]) - sq(&rho[2]);
    let Some(sqrt3) = MpfrI::from_rational(&Rational::from(3), PREC).sqrt() else { return false };
    let c = MpfrI::from_rational(&(d / 6u32), PREC).mul(&sqrt3);
    let rhs = [MpfrI::from_rational(&a, PREC), MpfrI::from_rational(&b, PREC), c];
    let (idx, wi) = proj_indices(om);
    let g_at = |l: &[Rational; 3], h: &[Rational; 3]| -> Option<[MpfrI; 3]> {
        let u = lift(om, l, h)?;
        Some(std::array::from_fn(|i| eval_natural(&f[i], &u, &CTX).sub(&rhs[i])))
    };
    let jac_at = |l: &[Rational; 3], h: &[Rational; 3]| -> Option<Vec<Vec<MpfrI>>> {
        let u = lift(om, l, h)?;
        if !u[wi].is_positive() {
            return None;
        }
        let x: [MpfrI; 3] = std::array::from_fn(|k| MpfrI::from_rational_bounds(&l[k], &h[k], PREC));
        let dw = [MpfrI::zero(PREC), x[1].neg().div(&u[wi])?, x[2].neg().div(&u[wi])?];
        Some(
            (0..3)
                .map(|i| {
                    let fw = eval_partial_natural(&f[i], wi, &u, &CTX);
                    (0..3).map(|j| eval_partial_natural(&f[i], idx[j], &u, &CTX).add(&fw.mul(&dw[j]))).collect()
                })
                .collect(),
        )
    };
    let m: [Rational; 3] = std::array::from_fn(|k| (Rational::from(&lo[k] + &hi[k])) / 2u32);
    let (Some(gm), Some(jm), Some(jx)) = (g_at(&m, &m), jac_at(&m, &m), jac_at(lo, hi)) else { return false };
    // Y: an approximate inverse of the midpoint Jacobian (any matrix works; exact rationals).
    let mm: Vec<Vec<f64>> = jm.iter().map(|r| r.iter().map(|e| e.mid_rational().to_f64()).collect()).collect();
    let cof = |i: usize, j: usize| {
        let (i1, i2, j1, j2) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
        mm[i1][j1] * mm[i2][j2] - mm[i1][j2] * mm[i2][j1]
    };
    let det = mm[0][0] * cof(0, 0) + mm[0][1] * cof(0, 1) + mm[0][2] * cof(0, 2);
    if !(det.is_finite() && det.abs() > 1e-300) {
        return false;
    }
    let mut y = vec![vec![MpfrI::zero(PREC); 3]; 3];
    for (i, row) in y.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            match Rational::from_f64(cof(j, i) / det) {
                Some(r) => *e = MpfrI::from_rational(&r, PREC),
                None => return false,
            }
        }
    }
    let x: [MpfrI; 3] = std::array::from_fn(|k| MpfrI::from_rational_bounds(&lo[k], &hi[k], PREC));
    let mi: [MpfrI; 3] = std::array::from_fn(|k| MpfrI::from_rational(&m[k], PREC));
    for i in 0..3 {
        let mut k = mi[i].clone();
        for l in 0..3 {
            k = k.sub(&y[i][l].mul(&gm[l]));
        }
        for j in 0..3 {
            let mut e = if i == j { MpfrI::one(PREC) } else { MpfrI::zero(PREC) };
            for l in 0..3 {
                e = e.sub(&y[i][l].mul(&jx[l][j]));
            }
            k = k.add(&e.mul(&x[j].sub(&mi[j])));
        }
        if !k.interior_of(&x[i]) {
            return false;
        }
    }
    true
}

/// Checks a `rps3/path/1` certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    let schema = field(v, "schema")?.as_str().unwrap_or("");
    if schema != "rps3/path/1" {
        return Err(mal(format!("schema {schema:?} is not rps3/path/1")));
    }
    let g = rat(field(v, "g")?, "g")?;
    let h = rat(field(v, "h")?, "h")?;
    let design = Design::new(g, h).map_err(mal)?;
    let om = field(v, "om")?.as_u64().and_then(|n| Om::from_number(n as u8)).ok_or_else(|| mal("om must be 1 or 2"))?;
    let sys = dkp_system(&design, om);
    let d = &sys.jac_det;
    let claim = field(v, "claim")?;
    let sign = claim.get("det_a_sign").and_then(|s| s.as_i64()).filter(|s| *s == 1 || *s == -1).ok_or_else(|| mal("claim.det_a_sign must be 1 or -1"))? as i8;
    let closed = claim.get("closed").and_then(|c| c.as_bool()).ok_or_else(|| mal("claim.closed must be a boolean"))?;
    let distinct = claim.get("distinct_solutions").and_then(|c| c.as_u64()).ok_or_else(|| mal("claim.distinct_solutions must be a number"))? as usize;

    // 1. Waypoints.
    let wps = arr(field(v, "waypoints")?, "waypoints")?;
    if wps.len() < 2 {
        return Err(mal("a path needs at least two waypoints"));
    }
    let mut points = Vec::new();
    let mut boxes: Vec<(String, [Rational; 3], [Rational; 3])> = Vec::new();
    for (k, w) in wps.iter().enumerate() {
        let p = rat3(field(w, "point")?, &format!("waypoint {k}"))?;
        if !box_in_open_disk(&p, &p) {
            return Err(inv(format!("waypoint {k}: q2^2 + q3^2 >= 1 (outside the chart)")));
        }
        if let Some(b) = w.get("solution_box").filter(|b| !b.is_null()) {
            let rows = arr(b, "solution_box")?;
            if rows.len() != 3 {
                return Err(mal("solution_box: expected 3 rows"));
            }
            let mut lo: [Rational; 3] = Default::default();
            let mut hi: [Rational; 3] = Default::default();
            for i in 0..3 {
                let r = arr(&rows[i], "solution_box row")?;
                if r.len() != 2 {
                    return Err(mal("solution_box row: expected [lo, hi]"));
                }
                lo[i] = rat(&r[0], "solution_box")?;
                hi[i] = rat(&r[1], "solution_box")?;
                if !(lo[i] <= p[i] && p[i] <= hi[i]) {
                    return Err(inv(format!("waypoint {k}: the point is not in its solution box")));
                }
            }
            let label = w.get("label").and_then(|l| l.as_str()).unwrap_or("").to_string();
            boxes.push((label, lo, hi));
        }
        points.push(p);
    }

    // 2-3. Segments.
    let segs = arr(field(v, "segments")?, "segments")?;
    if segs.len() != points.len() - 1 {
        return Err(mal("there must be one segment per consecutive pair of waypoints"));
    }
    let mut pieces = 0usize;
    for (k, s) in segs.iter().enumerate() {
        let from = field(s, "from")?.as_u64().ok_or_else(|| mal("segment.from"))? as usize;
        let to = field(s, "to")?.as_u64().ok_or_else(|| mal("segment.to"))? as usize;
        if from != k || to != k + 1 {
            return Err(mal(format!("segment {k} must join waypoints {k} and {}", k + 1)));
        }
        let br: Vec<Rational> = arr(field(s, "breaks")?, "breaks")?.iter().map(|b| rat(b, "breaks")).collect::<Result<_, _>>()?;
        let sg = arr(field(s, "signs")?, "signs")?;
        if br.len() < 2 || sg.len() != br.len() - 1 {
            return Err(mal(format!("segment {k}: need m + 1 breaks and m signs")));
        }
        if br[0] != 0 || br[br.len() - 1] != 1 || br.windows(2).any(|w| w[0] >= w[1]) {
            return Err(inv(format!("segment {k}: breaks must increase strictly from 0 to 1")));
        }
        let (a, b) = (&points[from], &points[to]);
        for i in 0..sg.len() {
            let si = sg[i].as_i64().ok_or_else(|| mal("signs: not a number"))?;
            if si != sign as i64 {
                return Err(inv(format!("segment {k} piece {i}: sign {si} differs from the claimed det A sign {sign}")));
            }
            let at = |t: &Rational| -> [Rational; 3] {
                std::array::from_fn(|c| Rational::from(&a[c] + Rational::from(t * Rational::from(&b[c] - &a[c]))))
            };
            let (p0, p1) = (at(&br[i]), at(&br[i + 1]));
            let lo: [Rational; 3] = std::array::from_fn(|c| if p0[c] <= p1[c] { p0[c].clone() } else { p1[c].clone() });
            let hi: [Rational; 3] = std::array::from_fn(|c| if p0[c] <= p1[c] { p1[c].clone() } else { p0[c].clone() });
            let u = lift(om, &lo, &hi).ok_or_else(|| inv(format!("segment {k} piece {i}: outside the disk")))?;
            if sign_of(d, &u) != Some(sign) {
                return Err(inv(format!(
                    "segment {k} piece {i} [{}, {}]: det A is not proven {} there",
                    br[i],
                    br[i + 1],
                    if sign > 0 { "> 0" } else { "< 0" }
                )));
            }
        }
        pieces += sg.len();
    }

    // 4. Solution boxes.
    if !boxes.is_empty() {
        let rho = rat3(field(v, "rho")?, "rho")?;
        if rho.iter().any(|r| *r <= 0) {
            return Err(mal("rho must be positive"));
        }
        for (label, lo, hi) in &boxes {
            if !box_in_open_disk(lo, hi) {
                return Err(inv(format!("solution box {label}: not inside the open disk")));
            }
            let u = lift(om, lo, hi).ok_or_else(|| inv("solution box outside the disk"))?;
            if sign_of(d, &u) != Some(sign) {
                return Err(inv(format!("solution box {label}: det A not proven of the claimed sign on the box")));
            }
            if !krawczyk(om, &sys.f, &rho, lo, hi) {
                return Err(inv(format!("solution box {label}: Krawczyk test fails (no proven unique DKP solution)")));
            }
        }
        // Distinct labels must have disjoint boxes; equal labels equal boxes.
        let mut uniq: Vec<&(String, [Rational; 3], [Rational; 3])> = Vec::new();
        for bx in &boxes {
            match uniq.iter().find(|u| u.0 == bx.0) {
                Some(u) if u.1 == bx.1 && u.2 == bx.2 => {}
                Some(_) => return Err(inv(format!("label {} has two different solution boxes", bx.0))),
                None => uniq.push(bx),
            }
        }
        for i in 0..uniq.len() {
            for j in i + 1..uniq.len() {
                let overlap = (0..3).all(|c| uniq[i].1[c] <= uniq[j].2[c] && uniq[j].1[c] <= uniq[i].2[c]);
                if overlap {
                    return Err(inv(format!("solution boxes {} and {} overlap: not proven distinct", uniq[i].0, uniq[j].0)));
                }
            }
        }
        if distinct != uniq.len() {
            return Err(inv(format!("claim.distinct_solutions = {distinct}, but {} distinct boxes were checked", uniq.len())));
        }
    } else if distinct != 0 {
        return Err(inv("claim.distinct_solutions > 0 without solution boxes"));
    }

    // 5. Closed.
    if closed != (points[0] == points[points.len() - 1]) {
        return Err(inv("claim.closed does not match the first and last waypoints"));
    }
    Ok(format!(
        "path OM{}: {} waypoints, {} segments, {} pieces: det A {} along the whole path{}{}",
        om.number(),
        points.len(),
        segs.len(),
        pieces,
        if sign > 0 { "> 0" } else { "< 0" },
        if distinct > 0 { format!("; visits {distinct} distinct DKP solutions of one joint position (Krawczyk)") } else { String::new() },
        if closed { "; closed" } else { "" }
    ))
}
