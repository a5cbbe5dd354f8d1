//! Verification of slice decompositions (schema `rps3/slice/1`, written by `rps3 slice --out`).
//!
//! Independent of the producer: only `crate::poly` (exact polynomials, resultants), `crate::robot`
//! (number parsing) and `super::dkp` (the DKP checker) are used. Root counts are by this file's
//! own Sturm sequences. The checks, in u = rho^2 of the two free legs (x, y):
//! 1. the DV: the embedded `dv_certificate` is verified by `verify::dv` and must be of the same
//!    mode and design (g, h) as the slice; its polynomial P(u1, u2, u3) is the DV, and the slice
//!    polynomial f is recomputed as the square-free, primitive restriction of P to
//!    u_fixed = rho^2 (nothing about the curve is read on trust; the `projection` text must be
//!    the recomputed one up to a constant, since `rps3 locate` reads it);
//! 2. the projection Q = sqfree(lc_y f * disc_y f * f(x, ylo) * f(x, yhi)) is recomputed; the
//!    listed critical values are all its roots in the open x-range, each isolated (Sturm);
//! 3. every column's sample is strictly inside its sector (Sturm count of Q) and its sections
//!    are all the roots of f(sample, y) in the open y-range, each isolated;
//! 4. every cell's sample is in its cell (root count of the fibre below it, f != 0 there) and
//!    its count is the claim of an embedded DKP certificate at exactly that joint position,
//!    re-verified by `verify::dkp`;
//! 5. adjacencies: section ones join consecutive cells of one column; path ones are checked as
//!    segments y = y0, x in [x_lo, x_hi], with x_lo and x_hi in the two sectors (Sturm counts of
//!    Q), no root of f(x, y0) on [x_lo, x_hi], and the end cells found by root counts;
//! 6. regions: one count each, all cells certified with it, connected by checked adjacencies,
//!    every certified cell in exactly one region.
//! What this proves: the cells are the connected pieces of the open box minus the critical
//! lines and the curve (cylindrical, delineable over each sector since Q has no root there), the
//! count is constant on each cell (a connected set avoiding the DV) and equal to the certified
//! one, and each region is connected. Maximality of the regions is not claimed.

use super::VerifyError;
use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use rug::{Integer, Rational};
use serde_json::Value;
use std::cmp::Ordering;

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn invalid(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

const RHO: [&str; 3] = ["rho1", "rho2", "rho3"];
const U: [&str; 3] = ["u1", "u2", "u3"];

fn get<'a>(v: &'a Value, k: &str) -> Result<&'a Value, VerifyError> {
    v.get(k).ok_or_else(|| malformed(format!("no field {k:?}")))
}
fn arr<'a>(v: &'a Value, k: &str) -> Result<&'a Vec<Value>, VerifyError> {
    get(v, k)?.as_array().ok_or_else(|| malformed(format!("{k:?} is not an array")))
}
/// Largest size (numerator plus denominator bits) of a number of a slice certificate: every
/// Sturm count at such a point costs in proportion (the committed slices use at most 209 bits,
/// an adjacency segment of OM2; samples 35).
const MAX_NUMBER_BITS: u32 = 512;

fn rat(v: &Value) -> Result<Rational, VerifyError> {
    let s = v.as_str().ok_or_else(|| malformed("expected a rational written as a string"))?;
    let r = super::input::parse_rational(s, "a number")?;
    if r.numer().significant_bits() + r.denom().significant_bits() > MAX_NUMBER_BITS {
        return Err(malformed(format!("a number of more than {MAX_NUMBER_BITS} bits: above the slice checker's limit")));
    }
    Ok(r)
}
fn idx(v: &Value) -> Result<usize, VerifyError> {
    v.as_u64().map(|x| x as usize).ok_or_else(|| malformed("expected an index"))
}

/// A Sturm sequence of a square-free polynomial (signed pseudo-remainders, divided by their
/// positive contents: same signs as the classical sequence up to positive factors).
pub(super) struct Sturm {
    seq: Vec<UPoly>,
}

fn div_content(p: &UPoly) -> UPoly {
    let g = p.content();
    if g <= 1 {
        return p.clone();
    }
    UPoly::from_coeffs(p.coeffs().iter().map(|c| Integer::from(c.div_exact_ref(&g))).collect())
}

impl Sturm {
    pub(super) fn new(p: &UPoly) -> Sturm {
        let mut seq = vec![div_content(p)];
        let d = div_content(&p.derivative());
        if d.is_zero() {
            return Sturm { seq };
        }
        seq.push(d);
        loop {
            let n = seq.len();
            let (a, b) = (&seq[n - 2], &seq[n - 1]);
            if b.degree().unwrap_or(0) == 0 {
                break;
            }
            let delta = a.degree().unwrap_or(0) - b.degree().unwrap_or(0);
            let mut r = a.pseudo_rem(b);
            // prem = lc(b)^(delta+1) * rem: undo a negative factor
            if b.leading_coeff().map_or(false, |c| *c < 0) && (delta + 1) % 2 == 1 {
                r = -r;
            }
            if r.is_zero() {
                break;
            }
            seq.push(-div_content(&r));
        }
        Sturm { seq }
    }
    fn variations(&self, x: &Rational) -> usize {
        let mut last = Ordering::Equal;
        let mut v = 0;
        for p in &self.seq {
            let s = p.sign_at(x);
            if s == Ordering::Equal {
                continue;
            }
            if last != Ordering::Equal && s != last {
                v += 1;
            }
            last = s;
        }
        v
    }
    /// Roots in (a, b] (a < b).
    fn count_half_open(&self, a: &Rational, b: &Rational) -> usize {
        self.variations(a).saturating_sub(self.variations(b))
    }
    /// Roots in the open interval (a, b).
    pub(super) fn count_open(&self, a: &Rational, b: &Rational) -> usize {
        let z = usize::from(self.seq[0].sign_at(b) == Ordering::Equal);
        self.count_half_open(a, b) - z
    }
}

pub(super) fn sqfree_upoly(p: &UPoly) -> UPoly {
    if p.is_zero() || p.is_constant() {
        return p.clone();
    }
    p.square_free_part()
}

/// One root, exact or in an open interval holding exactly one root of p.
enum Root {
    Exact(Rational),
    Interval(Rational, Rational),
}

impl Root {
    fn lower(&self) -> &Rational {
        match self {
            Root::Exact(r) => r,
            Root::Interval(a, _) => a,
        }
    }
    fn upper(&self) -> &Rational {
        match self {
            Root::Exact(r) => r,
            Root::Interval(_, b) => b,
        }
    }
}

/// Checks that `roots` are exactly the roots of square-free `p` in the open (lo, hi), sorted
/// and separated.
fn check_roots(p: &UPoly, st: &Sturm, list: &[Value], lo: &Rational, hi: &Rational, what: &str) -> Result<Vec<Root>, VerifyError> {
    let mut out = Vec::new();
    for (k, v) in list.iter().enumerate() {
        let r = if let Some(e) = v.get("exact") {
            let e = rat(e)?;
            if p.sign_at(&e) != Ordering::Equal {
                return Err(invalid(format!("{what} {k}: {e} is not a root")));
            }
            Root::Exact(e)
        } else {
            let (a, b) = (rat(get(v, "lo")?)?, rat(get(v, "hi")?)?);
            if a >= b || p.sign_at(&a) == Ordering::Equal || p.sign_at(&b) == Ordering::Equal || st.count_half_open(&a, &b) != 1 {
                return Err(invalid(format!("{what} {k}: ({a}, {b}) does not isolate one root")));
            }
            Root::Interval(a, b)
        };
        if r.lower() <= lo || r.upper() >= hi {
            return Err(invalid(format!("{what} {k} is not inside the open range")));
        }
        if let Some(prev) = out.last() {
            let prev: &Root = prev;
            let ok = match (prev, &r) {
                (Root::Exact(a), Root::Exact(b)) => a < b,
                _ => prev.upper() <= r.lower(),
            };
            if !ok {
                return Err(invalid(format!("{what} {k} is not separated from the previous one")));
            }
        }
        out.push(r);
    }
    let n = st.count_open(lo, hi);
    if n != out.len() {
        return Err(invalid(format!("{what}s: {} listed, but there are {n} in the open range", out.len())));
    }
    Ok(out)
}

fn restrict(p: &MPoly, fixed: usize, value: &Rational) -> MPoly {
    let q = p.eval_var(fixed, value);
    let keep: Vec<usize> = (0..3).filter(|&i| i != fixed).collect();
    MPoly::from_terms(2, q.terms().map(|(e, c)| (vec![e[keep[0]], e[keep[1]]], c.clone())))
}

fn at_x(f: &MPoly, x: &Rational) -> UPoly {
    UPoly::from_mpoly(&f.eval_var(0, x), 1).unwrap_or_else(|_| UPoly::zero())
}
fn at_y(f: &MPoly, y: &Rational) -> UPoly {
    UPoly::from_mpoly(&f.eval_var(1, y), 0).unwrap_or_else(|_| UPoly::zero())
}

/// The sector (number of critical values below x) of x in the open (xl, xh), None on a
/// critical value or outside. `crit` are the verified isolations of the roots of q: outside
/// every isolating interval, comparisons decide; inside one, the Sturm count of q.
fn sector_among(crit: &[Root], q: &UPoly, qst: &Sturm, xl: &Rational, xh: &Rational, x: &Rational) -> Option<usize> {
    if x <= xl || x >= xh || q.sign_at(x) == Ordering::Equal {
        return None;
    }
    let mut below = 0;
    for r in crit {
        match r {
            Root::Exact(e) if e < x => below += 1,
            Root::Interval(_, b) if b <= x => below += 1,
            Root::Interval(a, _) if a < x => return Some(qst.count_half_open(xl, x)),
            _ => break,
        }
    }
    Some(below)
}

/// Number of roots of `g` in (lo, y) with g(y) != 0 required; None when g(y) = 0.
pub(super) fn cell_index(g: &UPoly, lo: &Rational, y: &Rational) -> Option<usize> {
    let g = sqfree_upoly(g);
    if g.sign_at(y) == Ordering::Equal || g.is_zero() {
        return None;
    }
    if g.is_constant() {
        return Some(0);
    }
    Some(Sturm::new(&g).count_open(lo, y))
}

/// Largest size of the fixed length (numerator plus denominator bits): the slice polynomial's
/// coefficients grow with it, and every Sturm sequence after them (the committed slices fix
/// rho1 = 3).
const MAX_FIXED_BITS: u32 = 128;
/// Adjacencies per cell at most (each is a Sturm count; the committed slices have 1.6 per
/// cell: a cell of a plane decomposition meets its column neighbours and at most a few cells
/// across each critical line).
const MAX_ADJACENCIES_PER_CELL: usize = 4;

/// The DV polynomial of `om` and `design`: the embedded `dv_certificate`, verified here, of the
/// same mode and design. A slice certificate without one is refused: the polynomial is what
/// the whole decomposition rests on.
pub(super) fn verified_dv(v: &Value, om: crate::robot::Om, design: &crate::robot::Design) -> Result<MPoly, VerifyError> {
    let cert = v.get("dv_certificate").ok_or_else(|| {
        malformed("no dv_certificate: the slice's DV must come with its certificate (a bare polynomial is not checked)")
    })?;
    super::dv::verify(cert).map_err(|e| match e {
        VerifyError::Malformed(m) => malformed(format!("dv_certificate: {m}")),
        VerifyError::Invalid(m) => invalid(format!("dv_certificate: {m}")),
    })?;
    if super::input::read_om(cert, "om")? != om {
        return Err(invalid("dv_certificate is the DV of another operation mode"));
    }
    // The DV of this design, or of a multiple lambda (g, h) (a design with fractions is proven
    // through an integer one): then the poses at rho are those of the multiple at lambda rho
    // (the scaling law, docs/math.md), so this design's DV is P(lambda^2 u).
    let lambda = dv_scale(cert, design)?;
    let text = cert.get("poly").and_then(|p| p.as_str()).ok_or_else(|| malformed("dv_certificate: no poly"))?;
    let p = super::input::parse_poly_bounded(text, &U, "dv_certificate.poly")?;
    Ok(if lambda == 1 { p } else { crate::robot::geometry::dv_of_submultiple(&p, &lambda) })
}

/// lambda with the DV certificate's design = lambda `design` (1 for the same design).
pub(super) fn dv_scale(cert: &Value, design: &crate::robot::Design) -> Result<rug::Rational, VerifyError> {
    design.scale_to(&super::input::read_design(cert)?).ok_or_else(|| invalid("dv_certificate is the DV of another design"))
}

/// p = c q for a nonzero rational c (both square-free projections, normalised differently).
pub(super) fn same_up_to_constant(p: &UPoly, q: &UPoly) -> bool {
    if p.degree() != q.degree() {
        return false;
    }
    let (Some(lp), Some(lq)) = (p.leading_coeff(), q.leading_coeff()) else {
        return p.is_zero() && q.is_zero();
    };
    // lq p == lp q, coefficientwise
    p.coeffs().iter().zip(q.coeffs()).all(|(a, b)| Integer::from(a * lq) == Integer::from(b * lp))
}

/// The DKP certificate `cert` is one at the joint position `joint` for `om` and `design`, the DKP
/// checker accepts it, and it claims `poses` poses; Err says which of these fails.
pub(super) fn check_dkp_at(cert: &Value, joint: &[Rational; 3], om: crate::robot::Om, design: &crate::robot::Design, poses: usize) -> Result<(), String> {
    let cr: Option<Vec<Rational>> = cert.get("rho").and_then(|r| r.as_array()).and_then(|r| r.iter().map(|x| rat(x).ok()).collect());
    let Some(cr) = cr else {
        return Err("a DKP certificate without a readable rho".into());
    };
    if cr[..] != joint[..] {
        return Err("the DKP certificate is not at the cell's sample".into());
    }
    if super::input::read_om(cert, "om").ok() != Some(om) {
        return Err("the DKP certificate is for another OM".into());
    }
    if super::input::read_design(cert).ok().as_ref() != Some(design) {
        return Err("the DKP certificate is for another design".into());
    }
    super::verify_dkp(cert).map_err(|e| e.to_string())?;
    if cert.get("claim").and_then(|c| c.get("poses")).and_then(|p| p.as_u64()) != Some(poses as u64) {
        return Err(format!("the count {poses} is not the DKP certificate's"));
    }
    Ok(())
}

/// Checks a slice certificate; Ok carries a one-line summary.
pub fn verify(v: &serde_json::Value) -> Result<String, VerifyError> {
    let schema = get(v, "schema")?.as_str().unwrap_or("");
    if schema != crate::cert::slice::SLICE_SCHEMA {
        return Err(malformed(format!("schema {schema:?} is not rps3/slice/1")));
    }
    let om_mode = super::input::read_om(v, "om")?;
    let design = super::input::read_design(v)?;
    // 1. the DV, from its own verified certificate of this mode and design
    let dv = verified_dv(v, om_mode, &design)?;
    Ok(check_slice(v, &dv)?.summary)
}

/// A slice certificate whose checks all passed: what a 3D decomposition's checker needs of it.
pub(super) struct CheckedSlice {
    /// The slice polynomial f(x, y) (re-derived from the DV) and the projection Q(x).
    pub f: MPoly,
    pub q: UPoly,
    qst: Sturm,
    crit: Vec<Root>,
    /// The open box in the free squared lengths: xl, xh, yl, yh.
    pub ubox: [Rational; 4],
    /// Cell ids of each column, from below.
    pub col_cells: Vec<Vec<usize>>,
    pub counts: Vec<Option<usize>>,
    /// The checked adjacencies (a, b), in the file's order.
    pub edges: Vec<(usize, usize)>,
    /// Per adjacency: true for a DV-free path (across a critical line), false across a section
    /// (on the DV: the two counts may differ).
    pub dv_free: Vec<bool>,
    /// The samples (rho_x, rho_y) of the cells, by id.
    pub samples: Vec<[Rational; 2]>,
    pub summary: String,
}

impl CheckedSlice {
    /// The cell holding (ux, uy) (squared lengths): its sector by a Sturm count of Q, its index
    /// by the roots of the fibre f(ux, y) below uy. None on a critical line, on the curve, or
    /// outside the open box.
    pub fn locate(&self, ux: &Rational, uy: &Rational) -> Option<usize> {
        let [xl, xh, yl, yh] = &self.ubox;
        if !(yl < uy && uy < yh) {
            return None;
        }
        let column = sector_among(&self.crit, &self.q, &self.qst, xl, xh, ux)?;
        let k = cell_index(&at_x(&self.f, ux), yl, uy)?;
        // the fibre must have the column's number of roots below yh (delineability)
        let ids = self.col_cells.get(column)?;
        let total = cell_index(&at_x(&self.f, ux), yl, yh)?;
        if total + 1 != ids.len() {
            return None;
        }
        ids.get(k).copied()
    }
}

/// What the header of a slice certificate fixes: the mode, design, fixed leg and its length,
/// and the open box in the squared free lengths.
struct SliceFrame {
    om: crate::robot::Om,
    design: crate::robot::Design,
    fixed: usize,
    fixed_name: &'static str,
    rho: Rational,
    free: [usize; 2],
    /// xl, xh, yl, yh: the box in u = rho^2 of the two free legs.
    ubox: [Rational; 4],
}

/// The recomputed projection Q with its Sturm sequence and its isolated critical values.
struct Projection {
    q: UPoly,
    qst: Sturm,
    crit: Vec<Root>,
}

impl Projection {
    /// The sector of a rational x (None on a critical value or outside the open x-range).
    fn sector_of(&self, fr: &SliceFrame, x: &Rational) -> Option<usize> {
        sector_among(&self.crit, &self.q, &self.qst, &fr.ubox[0], &fr.ubox[1], x)
    }
}

fn sq(r: &Rational) -> Rational {
    Rational::from(r * r)
}

/// Step 0: the header (schema, mode, design, fixed leg, box) and the typed shape of the rest.
fn read_frame(v: &Value) -> Result<SliceFrame, VerifyError> {
    let schema = get(v, "schema")?.as_str().unwrap_or("");
    if schema != crate::cert::slice::SLICE_SCHEMA {
        return Err(malformed(format!("schema {schema:?} is not rps3/slice/1")));
    }
    let om = super::input::read_om(v, "om")?;
    let fixed_name = get(v, "fixed")?.as_str().ok_or_else(|| malformed("bad fixed"))?;
    let fixed = RHO.iter().position(|n| *n == fixed_name).ok_or_else(|| malformed("bad fixed"))?;
    let rho = rat(get(v, fixed_name)?)?;
    if rho <= 0 {
        return Err(invalid("the fixed length is not positive"));
    }
    if rho.numer().significant_bits() + rho.denom().significant_bits() > MAX_FIXED_BITS {
        return Err(malformed(format!("{fixed_name}: above the limit of {MAX_FIXED_BITS} bits for the fixed length")));
    }
    let design = super::input::read_design(v)?;
    let free: Vec<usize> = (0..3).filter(|&i| i != fixed).collect();
    let vars = [U[free[0]], U[free[1]]];
    let bx: Vec<Rational> = arr(v, "box")?.iter().map(rat).collect::<Result<_, _>>()?;
    if bx.len() != 4 || bx.iter().any(|b| *b <= 0) || bx[0] >= bx[1] || bx[2] >= bx[3] {
        return Err(invalid("the box must be four positive bounds lo < hi, lo < hi"));
    }

    // The shape of the rest (every field, no unknown one) is the typed certificate's (`cert::slice`):
    // the proof steps below read the values.
    let typed: crate::cert::slice::SliceCertificate = super::input::typed(v, "slice certificate")?;
    // `rps3 locate` reads the free variables from `vars`: they must be the slice's.
    if typed.vars != [vars[0].to_string(), vars[1].to_string()] {
        return Err(invalid(format!("vars must be [{:?}, {:?}] for the fixed {fixed_name}", vars[0], vars[1])));
    }
    Ok(SliceFrame { om, design, fixed, fixed_name: RHO[fixed], rho, free: [free[0], free[1]], ubox: [sq(&bx[0]), sq(&bx[1]), sq(&bx[2]), sq(&bx[3])] })
}

/// Step 1: the slice polynomial is the square-free primitive part of the verified DV restricted
/// to the fixed length.
fn check_slice_polynomial(v: &Value, dv: &MPoly, fr: &SliceFrame) -> Result<MPoly, VerifyError> {
    let vars = [U[fr.free[0]], U[fr.free[1]]];
    let f = super::input::parse_poly_bounded(get(v, "slice_poly")?.as_str().ok_or_else(|| malformed("bad slice_poly"))?, &vars, "slice_poly")?;
    let r = restrict(dv, fr.fixed, &sq(&fr.rho));
    if r.is_zero() {
        return Err(invalid("the DV vanishes identically on the slice"));
    }
    let expect = r.primitive_part().squarefree_part();
    if expect != f {
        return Err(invalid("slice_poly is not the square-free part of the DV restricted to the slice"));
    }

    Ok(f)
}

/// Step 2: the projection Q = sqfree(lc_y f disc_y f f(x, ylo) f(x, yhi)) is recomputed (the
/// file's text must be it up to a constant) and the critical values are all its roots in the
/// open x-range, each isolated.
fn check_projection(v: &Value, f: &MPoly, fr: &SliceFrame) -> Result<Projection, VerifyError> {
    let [xl, xh, yl, yh] = &fr.ubox;
    let coeffs = f.coeffs_in(1);
    let lc = UPoly::from_mpoly(coeffs.last().ok_or_else(|| invalid("zero slice"))?, 0).map_err(|e| invalid(e.to_string()))?;
    // modular (exact by its a-priori bound; the same polynomial as MPoly::discriminant, tested in
    // tests/cad/modgcd.rs): the subresultant version was most of a 3D sample slice's check
    let disc = UPoly::from_mpoly(&crate::poly::modres::discriminant_modular(f, 1), 0).map_err(|e| invalid(e.to_string()))?;
    if disc.is_zero() {
        return Err(invalid("the slice polynomial is not square-free in y"));
    }
    let mut q = UPoly::one();
    for p in [lc, disc, at_y(f, yl), at_y(f, yh)] {
        if !p.is_zero() && !p.is_constant() {
            q = &q * &p.square_free_part();
        }
    }
    let q = sqfree_upoly(&q);
    // read through the bounded parser: a dense reader would allocate `x^(10^12)` before refusing
    let q_doc = super::input::parse_poly_bounded(get(v, "projection")?.as_str().ok_or_else(|| malformed("bad projection"))?, &["x"], "projection")?;
    let q_doc = UPoly::from_mpoly(&q_doc, 0).map_err(|e| malformed(format!("projection: {e}")))?;
    if q_doc.is_zero() || !same_up_to_constant(&q_doc, &q) {
        return Err(invalid("projection is not the recomputed projection polynomial (up to a constant)"));
    }
    let qst = Sturm::new(&q);
    let crit = check_roots(&q, &qst, arr(v, "critical")?, xl, xh, "critical value")?;
    Ok(Projection { q, qst, crit })
}

/// Step 3: one column per sector, its sample strictly inside the sector, its sections all the
/// roots of the fibre in the open y-range (isolated), and sections + 1 cells, each cell in
/// exactly one column. Returns the cell ids of each column, from below.
fn check_columns(v: &Value, f: &MPoly, fr: &SliceFrame, pr: &Projection) -> Result<Vec<Vec<usize>>, VerifyError> {
    let [_, _, yl, yh] = &fr.ubox;
    let cols = arr(v, "columns")?;
    if cols.len() != pr.crit.len() + 1 {
        return Err(invalid("there must be one column per sector"));
    }
    let cells = arr(v, "cells")?;
    let mut cell_seen = vec![false; cells.len()];
    let mut col_cells: Vec<Vec<usize>> = Vec::new();
    for (c, col) in cols.iter().enumerate() {
        let rx = rat(get(col, "sample_rho")?)?;
        let ux = sq(&rx);
        if pr.sector_of(fr, &ux) != Some(c) {
            return Err(invalid(format!("column {c}: the sample is not in sector {c}")));
        }
        let g = sqfree_upoly(&at_x(f, &ux));
        if g.is_zero() {
            return Err(invalid(format!("column {c}: the fibre polynomial is zero")));
        }
        let secs = arr(col, "sections")?;
        if !g.is_constant() {
            check_roots(&g, &Sturm::new(&g), secs, yl, yh, &format!("column {c} section"))?;
        } else if !secs.is_empty() {
            return Err(invalid(format!("column {c}: sections listed for a root-free fibre")));
        }
        let ids: Vec<usize> = arr(col, "cells")?.iter().map(idx).collect::<Result<_, _>>()?;
        if ids.len() != secs.len() + 1 {
            return Err(invalid(format!("column {c}: needs sections + 1 cells")));
        }
        for &id in &ids {
            if id >= cells.len() || cell_seen[id] {
                return Err(invalid(format!("column {c}: cell {id} missing or listed twice")));
            }
            cell_seen[id] = true;
        }
        col_cells.push(ids);
    }
    if cell_seen.iter().any(|s| !s) {
        return Err(invalid("a cell belongs to no column"));
    }

    Ok(col_cells)
}

/// Step 4: every cell's sample lies in its cell, and its count is the claim of an embedded DKP
/// certificate at exactly that joint position (re-verified). Returns the counts by cell id and
/// how many are certified.
fn check_cell_counts(v: &Value, f: &MPoly, fr: &SliceFrame, col_cells: &[Vec<usize>]) -> Result<(Vec<Option<usize>>, usize), VerifyError> {
    let [_, _, yl, yh] = &fr.ubox;
    let (cols, cells) = (arr(v, "columns")?, arr(v, "cells")?);
    let mut counts: Vec<Option<usize>> = vec![None; cells.len()];
    let mut certified = 0usize;
    for (c, ids) in col_cells.iter().enumerate() {
        let rx = rat(get(&cols[c], "sample_rho")?)?;
        let g = at_x(f, &sq(&rx));
        for (k, &id) in ids.iter().enumerate() {
            let cell = &cells[id];
            if idx(get(cell, "id")?)? != id {
                return Err(malformed(format!("cell {id}: wrong id")));
            }
            let s = arr(cell, "sample")?;
            if s.len() != 2 || rat(&s[0])? != rx {
                return Err(invalid(format!("cell {id}: sample x is not the column's")));
            }
            let ry = rat(&s[1])?;
            let uy = sq(&ry);
            if !(*yl < uy && uy < *yh) || cell_index(&g, yl, &uy) != Some(k) {
                return Err(invalid(format!("cell {id}: the sample is not in the cell")));
            }
            let count = get(cell, "count")?;
            if count.is_null() {
                continue;
            }
            let n = idx(count)?;
            let cert = get(cell, "certificate").map_err(|_| invalid(format!("cell {id}: a count without a DKP certificate")))?;
            let mut joint: [Rational; 3] = std::array::from_fn(|_| fr.rho.clone());
            joint[fr.free[0]] = rx.clone();
            joint[fr.free[1]] = ry.clone();
            check_dkp_at(cert, &joint, fr.om, &fr.design, n).map_err(|e| invalid(format!("cell {id}: {e}")))?;
            counts[id] = Some(n);
            certified += 1;
        }
    }

    Ok((counts, certified))
}

/// Step 5: section adjacencies join consecutive cells of one column; path adjacencies are
/// segments y = y0 across one critical value, free of the curve (Descartes or Sturm), with
/// their end cells found by root counts. Returns the edges and, per edge, whether it is DV-free.
fn check_adjacencies(v: &Value, f: &MPoly, fr: &SliceFrame, pr: &Projection, col_cells: &[Vec<usize>]) -> Result<(Vec<(usize, usize)>, Vec<bool>), VerifyError> {
    let [_, _, yl, yh] = &fr.ubox;
    let cells = arr(v, "cells")?;
    let adjs = arr(v, "adjacencies")?;
    if adjs.len() > MAX_ADJACENCIES_PER_CELL * cells.len().max(1) {
        return Err(malformed(format!("{} adjacencies: above the limit of {MAX_ADJACENCIES_PER_CELL} per cell", adjs.len())));
    }
    let mut edges: Vec<(usize, usize)> = Vec::new();
    let mut dv_free: Vec<bool> = Vec::new();
    for (k, a) in adjs.iter().enumerate() {
        let cs = arr(a, "cells")?;
        if cs.len() != 2 {
            return Err(malformed(format!("adjacency {k}: two cells")));
        }
        let (ca, cb) = (idx(&cs[0])?, idx(&cs[1])?);
        match get(a, "kind")?.as_str() {
            Some("section") => {
                let c = idx(get(a, "column")?)?;
                let s = idx(get(a, "section")?)?;
                let ids = col_cells.get(c).ok_or_else(|| invalid(format!("adjacency {k}: no column {c}")))?;
                if ids.get(s) != Some(&ca) || ids.get(s + 1) != Some(&cb) {
                    return Err(invalid(format!("adjacency {k}: not consecutive cells of column {c}")));
                }
            }
            Some("path") => {
                let i = idx(get(a, "critical")?)?;
                let xs = arr(a, "x")?;
                if xs.len() != 2 {
                    return Err(malformed(format!("adjacency {k}: x range")));
                }
                let (x0, x1) = (rat(&xs[0])?, rat(&xs[1])?);
                let y0 = rat(get(a, "y")?)?;
                if pr.sector_of(fr, &x0) != Some(i) || pr.sector_of(fr, &x1) != Some(i + 1) || !(*yl < y0 && y0 < *yh) {
                    return Err(invalid(format!("adjacency {k}: the segment ends are not in sectors {i} and {}", i + 1)));
                }
                let h = sqfree_upoly(&at_y(f, &y0));
                // Descartes' bound 0 on (x0, x1) proves it at once; Sturm decides otherwise
                let free_of_roots = !h.is_zero()
                    && (h.is_constant()
                        || (h.sign_at(&x0) != Ordering::Equal
                            && h.sign_at(&x1) != Ordering::Equal
                            && (super::cad3::descartes_bound(&h, &x0, &x1) == 0 || Sturm::new(&h).count_half_open(&x0, &x1) == 0)));
                if !free_of_roots {
                    return Err(invalid(format!("adjacency {k}: the segment meets the curve")));
                }
                let ka = cell_index(&at_x(f, &x0), yl, &y0);
                let kb = cell_index(&at_x(f, &x1), yl, &y0);
                let (Some(ka), Some(kb)) = (ka, kb) else {
                    return Err(invalid(format!("adjacency {k}: segment end on the curve")));
                };
                if col_cells[i].get(ka) != Some(&ca) || col_cells[i + 1].get(kb) != Some(&cb) {
                    return Err(invalid(format!("adjacency {k}: the segment does not join cells {ca} and {cb}")));
                }
            }
            _ => return Err(malformed(format!("adjacency {k}: unknown kind"))),
        }
        edges.push((ca, cb));
        dv_free.push(a.get("kind").and_then(|k| k.as_str()) == Some("path"));
    }

    Ok((edges, dv_free))
}

/// Step 6: regions have one count each, all their cells certified with it, are connected by
/// checked adjacencies, and every certified cell is in exactly one region; the convenience list
/// of cells with poses is the proven one. Returns the number of regions per count.
fn check_regions(v: &Value, counts: &[Option<usize>], edges: &[(usize, usize)]) -> Result<std::collections::BTreeMap<usize, usize>, VerifyError> {
    let cells = arr(v, "cells")?;
    let regions = arr(v, "regions")?;
    let mut region_of = vec![usize::MAX; cells.len()];
    let mut summary = std::collections::BTreeMap::new();
    for (r, reg) in regions.iter().enumerate() {
        let n = idx(get(reg, "count")?)?;
        let ids: Vec<usize> = arr(reg, "cells")?.iter().map(idx).collect::<Result<_, _>>()?;
        if ids.is_empty() {
            return Err(invalid(format!("region {r} is empty")));
        }
        for &id in &ids {
            if id >= cells.len() || region_of[id] != usize::MAX {
                return Err(invalid(format!("region {r}: cell {id} missing or in two regions")));
            }
            if counts[id] != Some(n) {
                return Err(invalid(format!("region {r}: cell {id} has no certified count {n}")));
            }
            region_of[id] = r;
        }
        // connected through checked adjacencies inside the region
        let mut reached = vec![ids[0]];
        let mut changed = true;
        while changed {
            changed = false;
            for &(a, b) in edges {
                if region_of[a] == r && region_of[b] == r {
                    let (ha, hb) = (reached.contains(&a), reached.contains(&b));
                    if ha != hb {
                        reached.push(if ha { b } else { a });
                        changed = true;
                    }
                }
            }
        }
        if reached.len() != ids.len() {
            return Err(invalid(format!("region {r} is not connected by the listed adjacencies")));
        }
        *summary.entry(n).or_insert(0usize) += 1;
    }
    if counts.iter().zip(&region_of).any(|(c, r)| c.is_some() && *r == usize::MAX) {
        return Err(invalid("a certified cell is in no region"));
    }
    // the convenience list of cells with poses, which a reader may take as a claim
    if let Some(list) = v.get("cells_with_solutions") {
        let listed: Vec<usize> = list.as_array().ok_or_else(|| malformed("cells_with_solutions is not an array"))?.iter().map(idx).collect::<Result<_, _>>()?;
        let proven: Vec<usize> = (0..cells.len()).filter(|&i| counts[i].is_some_and(|n| n > 0)).collect();
        if listed != proven {
            return Err(invalid("cells_with_solutions is not the list of cells with a certified positive count"));
        }
    }
    Ok(summary)
}

/// Every check of a slice certificate (steps 1 to 6 of the module doc; the DV itself is step 0
/// of the caller) with `dv` the verified DV polynomial of its mode and design.
pub(super) fn check_slice(v: &serde_json::Value, dv: &MPoly) -> Result<CheckedSlice, VerifyError> {
    let fr = read_frame(v)?;
    let f = check_slice_polynomial(v, dv, &fr)?;
    let timed = std::env::var_os("RPS3_VERIFY_STEPS").is_some();
    let clock = std::time::Instant::now();
    let step = |name: &str| {
        if timed {
            eprintln!("    [{:8.3} s] slice: {name}", clock.elapsed().as_secs_f64());
        }
    };
    let pr = check_projection(v, &f, &fr)?;
    step("projection and critical values");
    let col_cells = check_columns(v, &f, &fr, &pr)?;
    step("columns");
    let (counts, certified) = check_cell_counts(v, &f, &fr, &col_cells)?;
    step("cells and DKP certificates");
    let (edges, dv_free) = check_adjacencies(v, &f, &fr, &pr, &col_cells)?;
    step("adjacencies");
    let summary = check_regions(v, &counts, &edges)?;
    let (cells, adjs, regions) = (arr(v, "cells")?, arr(v, "adjacencies")?, arr(v, "regions")?);
    let (fixed_name, rho, om, design) = (fr.fixed_name, &fr.rho, fr.om.number(), &fr.design);
    let crit = &pr.crit;
    let by: Vec<String> = summary.iter().map(|(n, k)| format!("{k} with {n} poses")).collect();
    let summary = format!(
        "slice {fixed_name} = {rho} of OM{om} ({}; DV from its verified certificate): {} critical values, {} cells ({certified} certified), {} adjacencies, {} regions ({})",
        super::input::design_text(design),
        crit.len(),
        cells.len(),
        adjs.len(),
        regions.len(),
        by.join(", ")
    );
    let samples = cells
        .iter()
        .map(|c| -> Result<[Rational; 2], VerifyError> {
            let s = arr(c, "sample")?;
            Ok([rat(&s[0])?, rat(&s[1])?])
        })
        .collect::<Result<Vec<_>, _>>()?;
    let Projection { q, qst, crit } = pr;
    Ok(CheckedSlice { f, q, qst, crit, ubox: fr.ubox, col_cells, counts, edges, dv_free, samples, summary })
}
