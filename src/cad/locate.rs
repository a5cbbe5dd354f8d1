//! Point location in a stored slice decomposition (a `rps3/slice/1` document), without solving.
//!
//! The proof is exact: with u = rho^2 of the free legs, the x-column is found by comparing u_x
//! with the isolating intervals of the critical values (each interval holds exactly one root of
//! the projection polynomial Q; inside an interval the sign of Q at u_x against its signs at the
//! ends decides the side, bisecting as needed); the cell in the column is the number of roots of
//! f(u_x, y) in (ylo, u_y), counted by exact isolation, with f(u_x, u_y) != 0.

use super::doc::RHO_NAMES;
use super::slice::{at_x, count_inside};
use crate::poly::parse_poly;
use crate::poly::upoly::UPoly;
use crate::robot::parse_positive_rational;
use crate::interval::{Interval, F64I};
use rug::Rational;
use serde_json::Value;
use std::cmp::Ordering;

/// Where a point is.
#[derive(Clone, Debug, PartialEq)]
pub enum Location {
    /// In open cell `cell` (column, index), with its count (None if undecided).
    Cell { cell: usize, column: usize, index: usize, count: Option<usize>, region: Option<usize> },
    /// On the critical line of critical value `critical` (not an open cell).
    CriticalLine { critical: usize },
    /// On the DV slice curve (f = 0 at the point).
    OnCurve { column: usize },
    /// Outside the open box.
    OutsideBox,
}

/// The location and the exact facts that prove it (one line each).
#[derive(Clone, Debug)]
pub struct Located {
    pub location: Location,
    pub proof: Vec<String>,
}

fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, String> {
    v.get(k).ok_or_else(|| format!("decomposition has no field {k:?}"))
}
fn rat(v: &Value) -> Result<Rational, String> {
    let s = v.as_str().ok_or("expected a rational as a string")?;
    s.parse::<Rational>().map_err(|e| format!("bad rational {s:?}: {e}"))
}

/// Locates the joint position `rho` (three lengths) in document `doc`.
pub fn locate(doc: &Value, rho: &[Rational; 3]) -> Result<Located, String> {
    let fixed_name = field(doc, "fixed")?.as_str().ok_or("bad \"fixed\"")?;
    let fixed = RHO_NAMES.iter().position(|n| *n == fixed_name).ok_or("bad \"fixed\"")?;
    let r_fixed = rat(field(doc, fixed_name)?)?;
    if rho[fixed] != r_fixed {
        return Err(format!("{fixed_name} = {} but the decomposition is the slice {fixed_name} = {r_fixed}", rho[fixed]));
    }
    let free: Vec<usize> = (0..3).filter(|&i| i != fixed).collect();
    let vars_v = field(doc, "vars")?.as_array().ok_or("bad \"vars\"")?;
    let vars: Vec<&str> = vars_v.iter().filter_map(|v| v.as_str()).collect();
    if vars.len() != 2 {
        return Err("bad \"vars\"".into());
    }
    let f = parse_poly(field(doc, "slice_poly")?.as_str().ok_or("bad slice_poly")?, &vars).map_err(|e| e.to_string())?;
    let qpoly = UPoly::parse(field(doc, "projection")?.as_str().ok_or("bad projection")?, "x").map_err(|e| e.to_string())?;
    let bx: Vec<Rational> = field(doc, "box")?.as_array().ok_or("bad box")?.iter().map(rat).collect::<Result<_, _>>()?;
    if bx.len() != 4 {
        return Err("bad box".into());
    }
    let ux = Rational::from(&rho[free[0]] * &rho[free[0]]);
    let uy = Rational::from(&rho[free[1]] * &rho[free[1]]);
    let sq = |r: &Rational| Rational::from(r * r);
    let (xl, xh, yl, yh) = (sq(&bx[0]), sq(&bx[1]), sq(&bx[2]), sq(&bx[3]));
    let mut proof = Vec::new();
    if !(xl < ux && ux < xh && yl < uy && uy < yh) {
        return Ok(Located { location: Location::OutsideBox, proof: vec!["the point is not in the open box".into()] });
    }
    proof.push(format!("{} = {ux}, {} = {uy} (exact squares)", vars[0], vars[1]));
    // column
    let crit = field(doc, "critical")?.as_array().ok_or("bad critical")?;
    let column = match interval_of(crit, &qpoly, &ux, &mut proof)? {
        Ok(c) => c,
        Err(k) => {
            proof.push(format!("Q({ux}) = 0: the point is on critical line {k}"));
            return Ok(Located { location: Location::CriticalLine { critical: k }, proof });
        }
    };
    proof.push(format!(
        "{} is right of {} critical value(s) and left of the others (exact comparisons with their isolating intervals and signs of Q)",
        vars[0], column
    ));
    let g = at_x(&f, &ux);
    if g.sign_at(&uy) == Ordering::Equal {
        proof.push(format!("f({ux}, {uy}) = 0"));
        return Ok(Located { location: Location::OnCurve { column }, proof });
    }
    let index = count_inside(&g, &yl, &uy);
    proof.push(format!("f({ux}, {}) != 0 and f({ux}, y) has {index} real root(s) in ({yl}, {uy}) (exact isolation)", vars[1]));
    let cols = field(doc, "columns")?.as_array().ok_or("bad columns")?;
    let col = cols.get(column).ok_or("column missing")?;
    let ids = field(col, "cells")?.as_array().ok_or("bad cells")?;
    let total = count_inside(&g, &yl, &yh);
    if total + 1 != ids.len() {
        return Err(format!("the fibre has {total} roots but column {column} has {} cells: inconsistent decomposition", ids.len()));
    }
    let cell = ids.get(index).and_then(|v| v.as_u64()).ok_or("cell missing")? as usize;
    let cells = field(doc, "cells")?.as_array().ok_or("bad cells")?;
    let count = cells.get(cell).and_then(|c| c.get("count")).and_then(|c| c.as_u64()).map(|c| c as usize);
    let region = field(doc, "regions")?
        .as_array()
        .and_then(|rs| rs.iter().find(|r| r.get("cells").and_then(|c| c.as_array()).map_or(false, |c| c.iter().any(|x| x.as_u64() == Some(cell as u64)))))
        .and_then(|r| r.get("id")).and_then(|i| i.as_u64()).map(|i| i as usize);
    Ok(Located { location: Location::Cell { cell, column, index, count, region }, proof })
}

/// The side of a point u of an isolating interval (lo, hi) of one simple root of q, from the
/// signs of q at lo and at u: Equal when u is the root, Less when u is below it.
fn side_by_sign(at_lo: Ordering, at_u: Ordering) -> Ordering {
    if at_u == Ordering::Equal {
        Ordering::Equal
    } else if at_u == at_lo {
        Ordering::Less
    } else {
        Ordering::Greater
    }
}

/// The open interval between the listed critical values (isolating intervals `lo, hi` with one
/// root of `q` each, or `exact` values) that holds `u`: `Ok(Ok(k))` for right of k of them,
/// `Ok(Err(k))` when u is critical value k. Inside an isolating interval the sign of q at u
/// against its sign at the ends decides the side (q must change sign there, checked).
fn interval_of(crit: &[Value], q: &UPoly, u: &Rational, proof: &mut Vec<String>) -> Result<Result<usize, usize>, String> {
    let mut column = 0usize;
    for (k, c) in crit.iter().enumerate() {
        let side = if let Some(e) = c.get("exact") {
            let e = rat(e)?;
            proof.push(format!("critical value {k} = {e} (exact)"));
            u.cmp(&e)
        } else {
            let lo = rat(field(c, "lo")?)?;
            let hi = rat(field(c, "hi")?)?;
            if *u <= lo {
                Ordering::Less
            } else if *u >= hi {
                Ordering::Greater
            } else {
                let slo = q.sign_at(&lo);
                let shi = q.sign_at(&hi);
                if slo == Ordering::Equal || shi == Ordering::Equal || slo == shi {
                    return Err(format!("critical value {k}: the interval does not show a sign change of Q"));
                }
                let s = q.sign_at(u);
                proof.push(format!("critical value {k} in ({lo}, {hi}): sign Q(lo) = {slo:?}, sign Q(u) = {s:?}"));
                side_by_sign(slo, s)
            }
        };
        match side {
            Ordering::Greater => column = k + 1,
            Ordering::Equal => return Ok(Err(k)),
            Ordering::Less => break,
        }
    }
    Ok(Ok(column))
}

/// Where a joint position is in a 3D decomposition (`rps3/cad/3`).
#[derive(Clone, Debug, PartialEq)]
pub enum Location3 {
    /// In open 3D cell `cell`: the sweep of cell `slice_cell` of sector `sector`'s sample slice.
    Cell { cell: usize, sector: usize, slice_cell: usize, count: Option<usize>, region: Option<usize> },
    /// rho1^2 is critical value `critical`: on a section plane (described, not a counted cell).
    SectionPlane { critical: usize },
    /// On a critical line of the slice at the point's rho1.
    CriticalLine,
    /// On the DV (f = 0 in the slice at the point's rho1).
    OnDv,
    OutsideBox,
}

/// The 3D location and the exact facts that prove it.
#[derive(Clone, Debug)]
pub struct Located3 {
    pub location: Location3,
    pub proof: Vec<String>,
}

/// Locates the joint position `rho` in a `rps3/cad/3` certificate, without a DKP solve: the
/// rho1-interval by exact comparison of rho1^2 with the critical values (inside an isolating
/// interval, the sign of its basis polynomial at rho1^2 against its sign at the ends); then the
/// column by the roots of level 2 at u1 below u2, the index by the roots of the DV fibre
/// P(u1, u2, y) below u3 (exact root counts; their totals must be the sample slice's, the
/// delineability claim of the projection), which name the 3D cell. The DV must be the
/// committed DV of the OM. The facts used from the file are its claims: verify
/// it first (`rps3 locate --decomposition` does).
pub fn locate3(doc: &Value, rho: &[Rational; 3]) -> Result<Located3, String> {
    let cert: crate::cert::cad3::Cad3Certificate = serde_json::from_value(doc.clone()).map_err(|e| format!("not a rps3/cad/3 certificate: {e}"))?;
    locate3_in(&cert, rho)
}

/// [`locate3`] on the typed certificate (parse it once, or build a [`Locator3`], to locate many
/// points).
pub fn locate3_in(cert: &crate::cert::cad3::Cad3Certificate, rho: &[Rational; 3]) -> Result<Located3, String> {
    Locator3::new(cert)?.locate(rho)
}

/// A `rps3/cad/3` certificate prepared for many locations: its polynomials parsed once, the
/// region of every cell indexed. [`Locator3::locate`] then costs two exact root counts.
pub struct Locator3<'a> {
    cert: &'a crate::cert::cad3::Cad3Certificate,
    /// The box in squared lengths.
    ubox: [Rational; 6],
    /// The DV as its coefficients in u3, each as its coefficients in u2, each an integer
    /// polynomial in u1 (common denominator cleared), with the largest degrees in u1 and u2.
    dv: (Vec<Vec<UPoly>>, usize, usize),
    basis: Vec<UPoly>,
    critical: Vec<(Rational, Rational, usize)>,
    /// Each level-2 polynomial as its coefficients in u2, each an integer polynomial in u1 (a
    /// common denominator cleared): evaluated at u1 = n/d by integer Horner.
    level2: Vec<Vec<UPoly>>,
    /// Per sector, made on first use: a centre c near the sector's sample u1 and the level-2
    /// and DV polynomials with their coefficients in u1 expanded around c, as outward f64
    /// intervals (the fast path; around c the powers of u1 - c are small, so the cancellation
    /// that makes enclosures at u1 itself useless is gone).
    shifted: Vec<std::sync::OnceLock<Shifted>>,
    /// Root tubes of one level-2 polynomial over a short u1-piece of a sector, made on first
    /// use (see [`Piece`]), keyed by (sector, polynomial, level, floor(u1 * TUBE_GRID 2^level));
    /// None where they were not proven.
    pieces: std::sync::RwLock<std::collections::HashMap<(usize, usize, u32, i64), std::sync::Arc<Option<Piece>>>>,
    region_of: Vec<Option<usize>>,
}

/// Pieces per unit of u1 for the root tubes at level 0; each further level halves them, up to
/// TUBE_LEVELS levels, where a polynomial's tubes fail (close complex roots: OM1's degree-8
/// level-2 factor needs pieces of 1/256).
const TUBE_GRID: i64 = 32;
const TUBE_LEVELS: u32 = 4;
/// Level-2 polynomials of at most this degree in u2 are counted without tubes.
const TUBE_MIN_DEGREE: usize = 6;

/// The real roots in the open u2-range of one level-2 polynomial g, for every u1 of a piece U,
/// each enclosed in its own tube [lo_j, hi_j]: g(U, lo_j) and g(U, hi_j) have certified
/// opposite signs and dg/du2 excludes 0 on U x [lo_j, hi_j] (outward f64 intervals), so for each
/// u1 in U each tube holds exactly one root; the tubes are disjoint, inside the open u2-range,
/// and as many as g(u1, .) has roots there (the count is constant over the sector, which the
/// certificate's checker proves, and is taken exactly at one u1 of the piece). So at u1 in U the
/// roots below u2 are the tubes below u2, plus the tube holding u2 when g(u1, u2) has the sign
/// opposite to g(u1, lo_j): one interval evaluation instead of a root count (OM1's level-2
/// factor of degree 20 in u2 fell back to the exact count at 72 % of the points).
struct Tubes {
    /// g's coefficients in u2 as outward coefficients in (u1 - the piece's middle).
    rows: Vec<Vec<F64I>>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The certified sign of g(U, lo_j).
    sign_lo: Vec<i8>,
}

/// One u1-piece of a sector: [lo, hi] (rational, inside the open interval between the
/// sector's critical enclosures), its middle, and one level-2 polynomial's tubes over it.
struct Piece {
    lo: Rational,
    hi: Rational,
    mid: Rational,
    tubes: Tubes,
}

impl Tubes {
    /// The roots of g(u1, .) below u2 (u1 in the piece, `v` an enclosure of u1 minus the
    /// piece's middle), or None when u2's enclosure meets a tube's end or the sign is uncertain.
    fn count_below(&self, v: F64I, u2: F64I) -> Option<usize> {
        let j = self.hi.partition_point(|&h| h < u2.lo);
        if j == self.lo.len() || u2.hi < self.lo[j] {
            // every tube before j is entirely below u2, tube j (if any) entirely above
            return (j == self.lo.len() || u2.hi < self.lo[j]).then_some(j);
        }
        if !(self.lo[j] <= u2.lo && u2.hi <= self.hi[j]) {
            return None;
        }
        // g is monotone on the tube: the root is below u2 exactly when g(u1, u2) has the sign
        // opposite to g(u1, lo_j)
        let s = horner_iv(&fibre_iv_rows(&self.rows, v), u2).certified_sign()?;
        if s == 0 {
            return None;
        }
        Some(j + usize::from(s != self.sign_lo[j]))
    }
}

/// The coefficients of p(x + r) over outward intervals (Ruffini-Horner, O(deg^2)).
fn taylor_shift_iv(p: &[F64I], r: F64I) -> Vec<F64I> {
    let mut a = p.to_vec();
    let n = a.len();
    for i in 0..n.saturating_sub(1) {
        for j in (i..n - 1).rev() {
            a[j] = a[j].add(r.mul(a[j + 1]));
        }
    }
    a
}

/// p(x) in plain f64 (guidance only: where to try a tube).
fn horner_f64(p: &[f64], x: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// The tubes of one level-2 polynomial over the piece u1 in [a, b] (see [`Tubes`]), with
/// middle `mid`. `exact`: g's coefficients in u2 as integer polynomials in u1; (xl, xh) the
/// open u2-range. g is expanded (exactly, then rounded outward) about the piece's middle: about
/// a far centre, the interval forms over the piece lost a factor 10-20 to cancellation.
fn build_tubes(exact: &[UPoly], a: &Rational, b: &Rational, mid: &Rational, xl: &Rational, xh: &Rational) -> Option<Tubes> {
    let at_mid = at_u1(exact, mid);
    let rows: Vec<Vec<F64I>> = exact.iter().map(|c| shifted_interval_coeffs(c, mid)).collect();
    let rows = &rows[..];
    if at_mid.is_constant() {
        return (!at_mid.is_zero()).then(|| Tubes { rows: Vec::new(), lo: Vec::new(), hi: Vec::new(), sign_lo: Vec::new() });
    }
    let roots = crate::roots::descartes::isolate_descartes_in(&at_mid, xl, xh);
    let m = F64I::ZERO;
    let piece = F64I::from_rational(&Rational::from(a - mid)).hull(F64I::from_rational(&Rational::from(b - mid)));
    let g_mid: Vec<f64> = fibre_iv_rows(rows, m).iter().map(|c| c.mid()).collect();
    let dg_mid: Vec<f64> = g_mid.iter().enumerate().skip(1).map(|(k, c)| c * k as f64).collect();
    // dg/du1 at the mid u1, as a polynomial in u2
    let du1: Vec<f64> = rows.iter().map(|row| {
        let d: Vec<f64> = row.iter().enumerate().skip(1).map(|(k, c)| c.mid() * k as f64).collect();
        horner_f64(&d, m.mid())
    }).collect();
    // about a root r (u2 = r + z): g as rows in z of polynomials in w = u1 - mid, so that the
    // natural forms over the small (w, z) box are tight (about u2 = 0, a root near u2 = 35 of the
    // degree-20 factor lost a factor 150 to cancellation)
    let about = |r: F64I| -> Vec<Vec<F64I>> {
        let width = rows.iter().map(|row| row.len()).max().unwrap_or(0);
        let mut out = vec![vec![F64I::ZERO; width]; rows.len()];
        for k in 0..width {
            let p_k: Vec<F64I> = rows.iter().map(|row| row.get(k).copied().unwrap_or(F64I::ZERO)).collect();
            for (i, c) in taylor_shift_iv(&p_k, r).into_iter().enumerate() {
                out[i][k] = c;
            }
        }
        out
    };
    let (xl, xh) = (F64I::from_rational(xl).hi, F64I::from_rational(xh).lo);
    let half = 0.5 * piece.width();
    let mut t = Tubes { rows: rows.to_vec(), lo: Vec::new(), hi: Vec::new(), sign_lo: Vec::new() };
    for r in &roots {
        // the root at the mid u1, by plain f64 bisection in its isolating interval (guidance)
        let (mut lo, mut hi) = (r.lo().to_f64(), r.hi().to_f64());
        let s_lo = horner_f64(&g_mid, lo).signum();
        for _ in 0..60 {
            let c = 0.5 * (lo + hi);
            if !(lo < c && c < hi) {
                break;
            }
            if horner_f64(&g_mid, c).signum() == s_lo { lo = c } else { hi = c }
        }
        let root = 0.5 * (lo + hi);
        // how far the root moves over the piece: |dg/du1 / dg/du2| * half the piece's width
        let slope = (horner_f64(&du1, root) / horner_f64(&dg_mid, root)).abs();
        let mut delta = 2.0 * slope * half + 1e-9 * (1.0 + root.abs());
        let rp = F64I::point(root);
        let z_rows = about(rp);
        let dz_rows: Vec<Vec<F64I>> = z_rows.iter().enumerate().skip(1).map(|(i, r)| r.iter().map(|c| (*c).mul(F64I::point(i as f64))).collect()).collect();
        let g_over = fibre_iv_rows(&z_rows, piece);
        let dg_over = fibre_iv_rows(&dz_rows, piece);
        let mut ok = None;
        for _ in 0..4 {
            let (tl, th) = (root - delta, root + delta);
            let prev = t.hi.last().copied().unwrap_or(xl);
            if !(tl.is_finite() && th.is_finite()) || tl <= prev || th >= xh {
                break;
            }
            let (zl, zh) = (F64I::point(tl).sub(rp), F64I::point(th).sub(rp));
            let sl = horner_iv(&g_over, zl).certified_sign();
            let sh = horner_iv(&g_over, zh).certified_sign();
            let monotone = !horner_iv(&dg_over, zl.hull(zh)).contains_zero();
            if let (Some(sl), Some(sh)) = (sl, sh) {
                if sl != 0 && sh == -sl && monotone {
                    ok = Some((tl, th, sl));
                    break;
                }
            }
            delta *= 3.0;
        }
        let (tl, th, sl) = ok?;
        t.lo.push(tl);
        t.hi.push(th);
        t.sign_lo.push(sl);
    }
    Some(t)
}

/// The fast path's polynomials of one sector (see `Locator3::shifted`).
struct Shifted {
    centre: Rational,
    level2: Vec<Vec<Vec<F64I>>>,
    dv: Vec<Vec<Vec<F64I>>>,
}

/// The coefficients of p(c + x) (p an integer polynomial, c rational), as outward intervals:
/// Horner with exact rational arithmetic, then one outward rounding per coefficient.
fn shifted_interval_coeffs(p: &UPoly, c: &Rational) -> Vec<F64I> {
    let mut acc: Vec<Rational> = Vec::new();
    for a in p.coeffs().iter().rev() {
        // acc = acc * (x + c) + a
        let mut next = vec![Rational::new(); acc.len() + 1];
        for (k, v) in acc.iter().enumerate() {
            next[k + 1] += v;
            next[k] += Rational::from(v * c);
        }
        next[0] += Rational::from(a);
        acc = next;
    }
    acc.iter().map(F64I::from_rational).collect()
}

/// The interval coefficients in u2 of one level-2 polynomial at u1 (its coefficients in u2 are
/// polynomials in u1).
fn fibre_iv_rows(g: &[Vec<F64I>], u1: F64I) -> Vec<F64I> {
    g.iter().map(|c| horner_iv(c, u1)).collect()
}

/// p(x) by Horner over outward intervals (p low to high).
fn horner_iv(p: &[F64I], x: F64I) -> F64I {
    p.iter().rev().fold(F64I::ZERO, |acc, c| acc.mul(x).add(*c))
}

/// The interval coefficients (in the last variable) of sum_j (sum_i a_ji(X1) X2^i) Y^j: rows of
/// coefficient polynomials, each in the middle variable with coefficients in the first.
fn fibre_iv(rows: &[Vec<Vec<F64I>>], x1: F64I, x2: F64I) -> Vec<F64I> {
    rows.iter().map(|row| horner_iv(&fibre_iv_rows(row, x1), x2)).collect()
}

/// The number of real roots in the open (lo, hi) of the exact polynomial whose coefficients
/// lie in the intervals `p`, with lo, hi given by enclosures; None when undecided (then the
/// exact count decides). Sound for every polynomial of the family: p has no root in either
/// end's enclosure (its value there excludes 0); the inside, from lo.hi to hi.lo, is bisected
/// into pieces on which p excludes 0 (no root) or p' excludes 0 (monotone: one root exactly when
/// the signs at the two ends, each certified, differ).
fn count_roots_iv(p: &[F64I], lo: F64I, hi: F64I) -> Option<usize> {
    // Pieces looked at, at most, before the exact count takes over (the work stays bounded
    // where the enclosures are too wide to decide, e.g. after an overflow). Low degrees get
    // more: their exact count costs more than 512 pieces, while the high-degree factors the
    // fast path cannot decide fall back sooner (measured with `cargo bench --bench locate3`).
    let max_pieces: usize = if p.len() <= 13 { 512 } else { 64 };
    let sign = |v: F64I| v.certified_sign();
    let dp: Vec<F64I> = p.iter().enumerate().skip(1).map(|(k, c)| (*c).mul(F64I::point(k as f64))).collect();
    let (a, b) = (lo.hi, hi.lo);
    let (sa, sb) = (sign(horner_iv(p, lo))?, sign(horner_iv(p, hi))?);
    if a >= b {
        // the two ends' enclosures cover (lo, hi), and p has no root in either
        return Some(0);
    }
    let mut count = 0;
    let mut stack = vec![(a, sa, b, sb, 0u32)];
    let mut pieces = 0usize;
    while let Some((x, sx, y, sy, depth)) = stack.pop() {
        pieces += 1;
        if pieces > max_pieces {
            return None;
        }
        let piece = F64I::new(x, y);
        // p on the piece: the natural form intersected with the centred form p(m) + p'(X)(X - m)
        let m = 0.5 * (x + y);
        let dpx = horner_iv(&dp, piece);
        let centred = horner_iv(p, F64I::point(m)).add(dpx.mul(piece.sub(F64I::point(m))));
        let value = horner_iv(p, piece).intersect(centred);
        if value.is_none_or(|v| !v.contains_zero()) {
            continue;
        }
        if !dpx.contains_zero() {
            count += usize::from(sx != sy);
            continue;
        }
        if depth >= 52 || !(x < m && m < y) {
            return None;
        }
        let sm = sign(horner_iv(p, F64I::point(m)))?;
        stack.push((x, sx, m, sm, depth + 1));
        stack.push((m, sm, y, sy, depth + 1));
    }
    Some(count)
}

/// Sample points per search for sign changes in [`count_by_brackets`].
const BRACKET_GRID: usize = 96;

/// The number of real roots below x in the open (lo, hi) of every polynomial whose
/// coefficients lie in the intervals `p`, when it is known to have exactly `n` real roots in
/// (lo, hi) (a fibre of the DV over a 2D cell with n sections: the certificate's delineability):
/// n disjoint brackets [a_j, b_j] inside (lo, hi) with certified opposite signs at their ends
/// hold one root each, hence all of them, and x is placed among them by the sign of p(x). The
/// brackets are searched in plain f64 (sign changes on a grid, then bisection): guidance only,
/// every decision is a certified sign. None when fewer than n are found (close roots) or a sign
/// is uncertain: the caller counts otherwise. Needs no monotonicity, unlike
/// [`count_roots_iv`], whose bisection ran out of pieces on OM1's DV fibres (degree 8, roots up
/// to u3 = 36, where p(x) is small against its terms).
fn count_by_brackets(p: &[F64I], n: usize, lo: F64I, hi: F64I, x: F64I) -> Option<usize> {
    if n == 0 {
        // no root in (lo, hi) at all
        return Some(0);
    }
    let (a, b) = (lo.hi, hi.lo);
    if !(a < b) {
        return None;
    }
    // a finer grid where the first misses close roots
    let brackets = [BRACKET_GRID, 8 * BRACKET_GRID].into_iter().find_map(|grid| {
        let found = sign_change_brackets(p, a, b, grid, n)?;
        (found.len() == n).then_some(found)
    })?;
    // brackets entirely below x, then the one x may meet, decided by the sign of p(x)
    let j = brackets.iter().take_while(|q| q.1 < x.lo).count();
    let Some(&(l, _, s_l)) = brackets.get(j) else { return Some(j) };
    if x.hi < l {
        return Some(j);
    }
    if brackets.get(j + 1).is_some_and(|q| q.0 <= x.hi) {
        return None;
    }
    let s = horner_iv(p, x).certified_sign()?;
    Some(j + usize::from(s != s_l))
}

/// Disjoint brackets [l, h] inside (a, b), at most `n`, each with certified opposite signs of p
/// at its ends (and the sign at l): the sign changes of p's midpoints on a grid of `grid` cells,
/// each narrowed by plain f64 bisection, then widened until both signs are certified. None when
/// more than n are found or a bracket cannot be certified.
fn sign_change_brackets(p: &[F64I], a: f64, b: f64, grid: usize, n: usize) -> Option<Vec<(f64, f64, i8)>> {
    let mid: Vec<f64> = p.iter().map(|c| c.mid()).collect();
    let at = |t: f64| horner_f64(&mid, t);
    let sign = |t: f64| horner_iv(p, F64I::point(t)).certified_sign();
    let step = (b - a) / grid as f64;
    let mut brackets: Vec<(f64, f64, i8)> = Vec::with_capacity(n);
    let mut prev = (a, at(a));
    for i in 1..=grid {
        let t = if i == grid { b } else { a + step * i as f64 };
        let v = at(t);
        if prev.1 != 0.0 && v != 0.0 && (prev.1 < 0.0) != (v < 0.0) {
            let (cell_lo, cell_hi) = (prev.0, t);
            let (mut l, mut h, neg) = (cell_lo, cell_hi, prev.1 < 0.0);
            for _ in 0..60 {
                let m = 0.5 * (l + h);
                if !(l < m && m < h) {
                    break;
                }
                let vm = at(m);
                if vm == 0.0 {
                    break;
                }
                if (vm < 0.0) == neg { l = m } else { h = m }
            }
            // widen (inside the grid cell and (a, b)) until both signs are certified
            let mut w = 1e-14 * (1.0 + l.abs());
            let mut certified = None;
            for _ in 0..24 {
                let (bl, bh) = ((l - w).max(cell_lo), (h + w).min(cell_hi));
                if let (Some(sl), Some(sh)) = (sign(bl), sign(bh)) {
                    if sl != sh {
                        certified = Some((bl, bh, sl));
                    }
                    break;
                }
                w *= 4.0;
            }
            let (bl, bh, sl) = certified?;
            if bl <= a || bh >= b || brackets.last().is_some_and(|q| q.1 >= bl) {
                return None;
            }
            brackets.push((bl, bh, sl));
            if brackets.len() > n {
                return None;
            }
        }
        prev = (t, v);
    }
    Some(brackets)
}

/// g(u1, u2) (rational coefficients) as the integer polynomials c_j(u1) of g = c * sum c_j u2^j.
fn coefficients_in_u2(g: &crate::poly::MPoly) -> Result<Vec<UPoly>, String> {
    let den = g.terms().fold(rug::Integer::from(1), |l, (_, q)| l.lcm(q.denom()));
    let g = g.scale(&Rational::from(den));
    g.coeffs_in(1)
        .iter()
        .map(|c| {
            integer_upoly(&c.truncate_vars(1), "level 2")
        })
        .collect()
}

/// An integer polynomial in u1 from a one-variable MPoly with integer coefficients.
fn integer_upoly(a: &crate::poly::MPoly, what: &str) -> Result<UPoly, String> {
    let mut v = vec![rug::Integer::new(); a.degree().unwrap_or(0) as usize + 1];
    for (e, q) in a.terms() {
        if *q.denom() != 1 {
            return Err(format!("{what}: coefficient not integral after scaling"));
        }
        v[e[0] as usize] = q.numer().clone();
    }
    Ok(UPoly::from_coeffs(v))
}

/// P(u1, u2, u3) (denominators cleared) as rows: the coefficient of u3^j as its coefficients in
/// u2, each an integer polynomial in u1; with the largest degrees in u1 and in u2.
fn coefficients_in_u3(p: &crate::poly::MPoly) -> Result<(Vec<Vec<UPoly>>, usize, usize), String> {
    let den = p.terms().fold(rug::Integer::from(1), |l, (_, q)| l.lcm(q.denom()));
    let p = p.scale(&Rational::from(den));
    let mut rows = Vec::new();
    for c in p.coeffs_in(2) {
        let c = c.truncate_vars(2);
        let row = if c.is_zero() { Vec::new() } else { c.coeffs_in(1).iter().map(|a| integer_upoly(&a.truncate_vars(1), "DV")).collect::<Result<_, _>>()? };
        rows.push(row);
    }
    Ok((rows, p.degree_in(0).unwrap_or(0) as usize, p.degree_in(1).unwrap_or(0) as usize))
}

/// P(u1, u2, .) at rational (u1, u2), up to the positive factor d1^D1 d2^D2 (integer Horner).
fn fibre_at(dv: &(Vec<Vec<UPoly>>, usize, usize), u1: &Rational, u2: &Rational) -> UPoly {
    use rug::ops::Pow;
    let (rows, top1, top2) = dv;
    let (n1, d1, n2, d2) = (u1.numer(), u1.denom(), u2.numer(), u2.denom());
    let a_at = |a: &UPoly| match a.degree() {
        None => rug::Integer::new(),
        Some(k) => a.eval_homogeneous(n1, d1) * rug::Integer::from(d1.pow((top1 - k) as u32)),
    };
    let coeffs = rows
        .iter()
        .map(|row| {
            // sum_i a_i n2^i d2^(m - i) by Horner, then times d2^(top2 - m)
            let Some(m) = row.len().checked_sub(1) else { return rug::Integer::new() };
            let mut acc = a_at(&row[m]);
            let mut dpow = rug::Integer::from(1);
            for i in (0..m).rev() {
                acc *= n2;
                dpow *= d2;
                acc += a_at(&row[i]) * &dpow;
            }
            acc * rug::Integer::from(d2.pow((top2 - m) as u32))
        })
        .collect();
    UPoly::from_coeffs(coeffs)
}

/// The number of distinct real roots of p strictly inside (lo, hi) (exact Descartes isolation,
/// without building algebraic numbers).
fn count_open(p: &UPoly, lo: &Rational, hi: &Rational) -> usize {
    crate::roots::descartes::isolate_descartes_in(p, lo, hi).iter().filter(|r| !matches!(r, crate::roots::descartes::IsolatedRoot::Exact(x) if x == lo || x == hi)).count()
}

/// g(u1, .) at u1 = n/d, up to the positive factor d^D: sum_j d^(D - deg c_j) c_j~(n, d) u2^j.
fn at_u1(coeffs: &[UPoly], u1: &Rational) -> UPoly {
    let (n, d) = (u1.numer(), u1.denom());
    let top = coeffs.iter().filter_map(|c| c.degree()).max().unwrap_or(0);
    UPoly::from_coeffs(
        coeffs
            .iter()
            .map(|c| match c.degree() {
                None => rug::Integer::new(),
                Some(k) => c.eval_homogeneous(n, d) * rug::Integer::from(rug::ops::Pow::pow(d, (top - k) as u32)),
            })
            .collect(),
    )
}

impl<'a> Locator3<'a> {
    /// Parses the certificate's polynomials; its DV must be the committed DV of its mode.
    pub fn new(cert: &'a crate::cert::cad3::Cad3Certificate) -> Result<Self, String> {
        let om = match cert.om {
            1 => crate::robot::Om::One,
            2 => crate::robot::Om::Two,
            _ => return Err("bad \"om\"".into()),
        };
        let parse = |s: &str| s.parse::<Rational>().map_err(|_| format!("bad number {s:?}"));
        let mut ubox: [Rational; 6] = Default::default();
        for (k, b) in cert.bbox.iter().enumerate() {
            let r = parse(b)?;
            ubox[k] = Rational::from(&r * &r);
        }
        let design = |g: &str, h: &str| crate::robot::Design::new(parse(g)?, parse(h)?);
        let robot = design(&cert.g, &cert.h)?;
        let lambda = robot
            .scale_to(&design(&cert.dv_certificate.g, &cert.dv_certificate.h)?)
            .ok_or("the DV certificate is of another design")?;
        let dv = parse_poly(&cert.dv_certificate.poly, &["u1", "u2", "u3"]).map_err(|e| e.to_string())?;
        let dv = if lambda == 1 { dv } else { crate::robot::geometry::dv_of_submultiple(&dv, &lambda) };
        if robot.is_unit() && dv.primitive_part() != super::dvcache::dv_poly(om)?.poly.primitive_part() {
            return Err(format!("the certificate's DV is not the committed DV of OM{}", om.number()));
        }
        let basis: Vec<UPoly> = cert
            .critical_basis
            .iter()
            .map(|c| c.iter().map(|x| x.parse::<rug::Integer>().map_err(|_| "bad basis coefficient".to_string())).collect::<Result<Vec<_>, _>>().map(UPoly::from_coeffs))
            .collect::<Result<_, _>>()?;
        let critical = cert
            .critical
            .iter()
            .map(|c| {
                if c.basis >= basis.len() {
                    return Err("bad basis index".to_string());
                }
                Ok((parse(&c.lo)?, parse(&c.hi)?, c.basis))
            })
            .collect::<Result<_, _>>()?;
        let level2: Vec<Vec<UPoly>> = cert
            .projection
            .level2
            .iter()
            .enumerate()
            .map(|(k, g)| {
                let g = parse_poly(g, &["u1", "u2"]).map_err(|e| format!("projection.level2[{k}]: {e}"))?;
                if g.nvars() != 2 || g.is_zero() {
                    return Err(format!("projection.level2[{k}]: not a nonzero polynomial in (u1, u2)"));
                }
                coefficients_in_u2(&g)
            })
            .collect::<Result<_, _>>()?;
        let mut region_of = vec![None; cert.cells.len()];
        for r in &cert.regions {
            for &c in &r.cells {
                if let Some(slot) = region_of.get_mut(c) {
                    *slot = Some(r.id);
                }
            }
        }
        let dv = coefficients_in_u3(&dv)?;
        let shifted = (0..cert.sectors.len()).map(|_| std::sync::OnceLock::new()).collect();
        Ok(Locator3 { cert, ubox, dv, basis, critical, level2, shifted, pieces: Default::default(), region_of })
    }

    /// The fast path's polynomials of `sector`, expanded around a dyadic centre (1/64) near its
    /// sample's u1.
    fn shift_sector(&self, sector: usize) -> Shifted {
        let sample: Rational = self.cert.sectors[sector].sample_rho1.parse().unwrap_or_default();
        let u1 = Rational::from(&sample * &sample);
        let centre = Rational::from((Rational::from(&u1 * 64u32).round().numer().clone(), 64u32));
        let shift = |p: &UPoly| shifted_interval_coeffs(p, &centre);
        let level2 = self.level2.iter().map(|g| g.iter().map(shift).collect()).collect();
        let dv = self.dv.0.iter().map(|row| row.iter().map(shift).collect()).collect();
        Shifted { centre, level2, dv }
    }

    /// The roots of level-2 polynomial `k` below u2 at u1 by its root tubes (see [`Tubes`]),
    /// trying finer pieces where coarser ones failed; None when no piece decides (u1 in a
    /// critical value's enclosure, tubes not proven, u2 at a tube's end).
    fn tube_count(&self, sector: usize, k: usize, u1: &Rational, u2: F64I) -> Option<usize> {
        for level in 0..TUBE_LEVELS {
            let grid = TUBE_GRID << level;
            let cell = Rational::from(u1 * grid).floor().numer().to_i64()?;
            let key = (sector, k, level, cell);
            let found = self.pieces.read().ok()?.get(&key).cloned();
            let piece = match found {
                Some(p) => p,
                None => {
                    let p = std::sync::Arc::new(self.build_piece(sector, k, grid, cell));
                    self.pieces.write().ok()?.insert(key, p.clone());
                    p
                }
            };
            if let Some(p) = piece.as_ref() {
                if !(p.lo <= *u1 && *u1 <= p.hi) {
                    return None;
                }
                return p.tubes.count_below(F64I::from_rational(&Rational::from(u1 - &p.mid)), u2);
            }
        }
        None
    }

    /// The piece [cell/grid, (cell+1)/grid] of `sector` (clipped to the open interval between
    /// its critical enclosures) with level-2 polynomial k's tubes, or None.
    fn build_piece(&self, sector: usize, k: usize, grid: i64, cell: i64) -> Option<Piece> {
        let sep_lo = if sector == 0 { self.ubox[0].clone() } else { self.critical[sector - 1].1.clone() };
        let sep_hi = self.critical.get(sector).map_or_else(|| self.ubox[1].clone(), |c| c.0.clone());
        let lo = Rational::from((cell, grid)).max(sep_lo);
        let hi = Rational::from((cell + 1, grid)).min(sep_hi);
        if lo >= hi {
            return None;
        }
        let mid = Rational::from(&lo + &hi) / 2u32;
        let tubes = build_tubes(&self.level2[k], &lo, &hi, &mid, &self.ubox[2], &self.ubox[3])?;
        Some(Piece { lo, hi, mid, tubes })
    }

    /// Where `rho` is, with the exact facts that prove it (see [`locate3`]).
    pub fn locate(&self, rho: &[Rational; 3]) -> Result<Located3, String> {
        self.locate_with(rho, true, true)
    }

    /// The exact path alone (no interval fast path): the reference the fast path is tested
    /// against.
    pub fn locate_exact(&self, rho: &[Rational; 3]) -> Result<Located3, String> {
        self.locate_with(rho, true, false)
    }

    /// [`Locator3::locate`] without writing the proof's text (`proof` is empty): the same exact
    /// decisions, for batches, where formatting the exact squares costs more than the location.
    pub fn locate_quiet(&self, rho: &[Rational; 3]) -> Result<Located3, String> {
        self.locate_with(rho, false, true)
    }

    fn locate_with(&self, rho: &[Rational; 3], keep: bool, fast: bool) -> Result<Located3, String> {
        let cert = self.cert;
        let b = &self.ubox;
        let u: Vec<Rational> = rho.iter().map(|r| Rational::from(r * r)).collect();
        if (0..3).any(|k| !(b[2 * k] < u[k] && u[k] < b[2 * k + 1])) {
            return Ok(Located3 { location: Location3::OutsideBox, proof: vec!["the point is not in the open box".into()] });
        }
        let mut proof = Notes { keep, lines: Vec::new() };
        proof.add(|| format!("u = ({}, {}, {}) (exact squares of rho)", u[0], u[1], u[2]));
        let mut sector = 0usize;
        for (k, (lo, hi, j)) in self.critical.iter().enumerate() {
            let side = if u[0] < *lo {
                Ordering::Less
            } else if u[0] > *hi {
                Ordering::Greater
            } else if lo == hi {
                Ordering::Equal
            } else {
                let basis = &self.basis[*j];
                let (slo, s) = (basis.sign_at(lo), basis.sign_at(&u[0]));
                proof.add(|| format!("critical value {k} in [{lo}, {hi}]: sign of basis {j} at lo {slo:?}, at u1 {s:?}"));
                side_by_sign(slo, s)
            };
            match side {
                Ordering::Greater => sector = k + 1,
                Ordering::Equal => {
                    proof.add(|| format!("rho1^2 = {} is critical value {k}", u[0]));
                    return Ok(Located3 { location: Location3::SectionPlane { critical: k }, proof: proof.lines });
                }
                Ordering::Less => break,
            }
        }
        proof.add(|| format!("u1 is in open rho1-interval {sector} (exact comparisons with the {} critical values)", cert.critical.len()));
        let sec = cert.sectors.get(sector).ok_or("sector missing")?;
        let cols = &sec.slice.columns;
        // Column: the number of roots below u2 in the open u2-range of the level-2 polynomials
        // at u1. Over the sector they have the sample slice's critical values in number and
        // order (the delineability the checker proves), and off the critical values each is
        // square-free and they are pairwise coprime (level 1 holds their discriminants and
        // resultants): the count, factor by factor, is the column.
        let (xl, yl) = (&b[2], &b[4]);
        let iv = |r: &Rational| F64I::from_rational(r);
        let sh = self.shifted[sector].get_or_init(|| self.shift_sector(sector));
        let (u1i, u2i, u3i) = (iv(&Rational::from(&u[0] - &sh.centre)), iv(&u[1]), iv(&u[2]));
        // fast path: every level-2 polynomial's roots below u2 counted over outward f64
        // intervals (`count_roots_iv`); the exact count where that is undecided
        // every level-2 polynomial's roots below u2: counted over outward f64 intervals
        // (`count_roots_iv`) or, where that is undecided, exactly
        let mut col = 0usize;
        for (k, coeffs) in self.level2.iter().enumerate() {
            // tubes for the high degrees only: below, the bisection decides as fast as a lookup
            if let Some(c) = (fast && coeffs.len() > TUBE_MIN_DEGREE).then(|| self.tube_count(sector, k, &u[0], u2i)).flatten() {
                col += c;
                continue;
            }
            if let Some(c) = fast.then(|| count_roots_iv(&fibre_iv_rows(&sh.level2[k], u1i), iv(xl), u2i)).flatten() {
                col += c;
                continue;
            }
            let gt = at_u1(coeffs, &u[0]);
            if gt.is_zero() {
                return Err("a level-2 polynomial vanishes at the point's u1 (contradicts the certificate)".into());
            }
            if gt.is_constant() {
                continue;
            }
            if gt.sign_at(&u[1]) == Ordering::Equal {
                proof.add(|| format!("u2 = {} is a root of level 2 at u1: on a critical line of the point's slice", u[1]));
                return Ok(Located3 { location: Location3::CriticalLine, proof: proof.lines });
            }
            col += count_open(&gt, xl, &u[1]);
        }
        if col >= cols.len() {
            return Err("level 2 at the point's u1 has more roots below u2 than the sample slice has critical values (contradicts the certificate)".into());
        }
        // Index: the roots of the DV fibre P(u1, u2, y) in the open u3-range below u3 (off the
        // critical lines, where level 2 holds the DV factors' discriminants and resultants in u3,
        // the fibre of the square-free DV is square-free): fast path, then exact.
        let quick = if fast {
            let fibre = fibre_iv(&sh.dv, u1i, u2i);
            count_by_brackets(&fibre, cols[col].sections.len(), iv(yl), iv(&b[5]), u3i).or_else(|| count_roots_iv(&fibre, iv(yl), u3i))
        } else {
            None
        };
        let idx = match quick {
            Some(i) => i,
            None => {
                let fibre = fibre_at(&self.dv, &u[0], &u[1]);
                if fibre.is_zero() || fibre.sign_at(&u[2]) == Ordering::Equal {
                    proof.add(|| format!("P({}, {}, {}) = 0", u[0], u[1], u[2]));
                    return Ok(Located3 { location: Location3::OnDv, proof: proof.lines });
                }
                count_open(&fibre, yl, &u[2])
            }
        };
        if idx > cols[col].sections.len() {
            return Err("the DV fibre at the point has more roots below u3 than its column has sections (contradicts the certificate)".into());
        }
        proof.add(|| format!("level 2 at u1 = {}: {col} roots in the u2-range below u2 (certified: outward intervals or exact, factor by factor): column {col}", u[0]));
        proof.add(|| format!("DV fibre over (u1, u2): {idx} roots in the u3-range below u3 (of the column's {}), P != 0 at the point (certified)", cols[col].sections.len()));
        let slice_cell = *cols[col].cells.get(idx).ok_or("cell missing in the sample slice")?;
        let cell = sec.first_cell + slice_cell;
        let rec = cert.cells.get(cell).ok_or("3D cell missing")?;
        if rec.id != cell || rec.sector != sector {
            return Err(format!("3D cell {cell} is not listed as cell {cell} of sector {sector}"));
        }
        let region = self.region_of.get(cell).copied().flatten();
        proof.add(|| format!("column {col}, index {idx} of the sample slice rho1 = {} is slice cell {slice_cell}: 3D cell {cell}", sec.sample_rho1));
        Ok(Located3 { location: Location3::Cell { cell, sector, slice_cell, count: rec.count, region }, proof: proof.lines })
    }
}

/// The proof's lines of a location, written only when kept (closures: nothing is formatted
/// otherwise).
struct Notes {
    keep: bool,
    lines: Vec<String>,
}

impl Notes {
    fn add(&mut self, line: impl FnOnce() -> String) {
        if self.keep {
            self.lines.push(line());
        }
    }
}

/// Parses "R1,R2,R3" (positive rationals).
pub fn parse_rho3(s: &str) -> Result<[Rational; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected three lengths R1,R2,R3, got {s:?}"));
    }
    let v: Vec<Rational> = parts.iter().map(|p| parse_positive_rational(p)).collect::<Result<_, _>>()?;
    Ok([v[0].clone(), v[1].clone(), v[2].clone()])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The outward Taylor shift encloses the exact coefficients of p(x + r):
    /// (x + 3/2)^3 - 2 (x + 3/2) + 1 = x^3 + 9/2 x^2 + 19/4 x + 11/8.
    #[test]
    fn taylor_shift_iv_encloses_the_exact_shift() {
        let p: Vec<F64I> = [1.0, -2.0, 0.0, 1.0].iter().map(|&c| F64I::point(c)).collect();
        let q = taylor_shift_iv(&p, F64I::point(1.5));
        for (c, want) in q.iter().zip([1.375, 4.75, 4.5, 1.0]) {
            assert!(c.lo <= want && want <= c.hi, "{c:?} does not hold {want}");
        }
        // a root tube of (u2 - u1)(u2 - 3) over u1 in [1, 1 + 1/32]: one root per tube
        let exact = vec![UPoly::from_coeffs(vec![0.into(), 3.into()]), UPoly::from_coeffs(vec![(-3).into(), (-1).into()]), UPoly::from_coeffs(vec![1.into()])];
        let (a, b) = (Rational::from(1), Rational::from((33, 32)));
        let mid = Rational::from(&a + &b) / 2u32;
        let t = build_tubes(&exact, &a, &b, &mid, &Rational::from((1, 2)), &Rational::from(5)).expect("tubes");
        assert_eq!(t.lo.len(), 2);
        assert!(t.lo[0] <= 1.0 && 33.0 / 32.0 <= t.hi[0] && t.lo[1] < 3.0 && 3.0 < t.hi[1]);
        // at u1 = 1 + 1/64: one root below u2 = 2, two below 4, none below 1/2 + tiny
        let v = F64I::from_rational(&Rational::from(Rational::from((65, 64)) - &mid));
        assert_eq!(t.count_below(v, F64I::point(2.0)), Some(1));
        assert_eq!(t.count_below(v, F64I::point(4.0)), Some(2));
        assert_eq!(t.count_below(v, F64I::point(0.6)), Some(0));
    }
}
