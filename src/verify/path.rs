//! Independent checker of `rps3/path/1` certificates (trajectories free of det A = 0) and of
//! `rps3/path/separation/1` certificates (walls: *no* such trajectory joins two poses).
//!
//! Uses only `robot` (to re-derive D and the DKP equations from the design and the geometry),
//! `interval` (outward-rounded f64 first, then MPFR intervals of 128 bits where f64 does not
//! decide; the producer used f64 intervals) and exact rationals. Checks of a path:
//! 1. every waypoint (z, q2, q3) satisfies q2^2 + q3^2 < 1 exactly, so every segment lies in the
//!    open disk (convexity) and its lift w = +sqrt(1 - q2^2 - q3^2) is > 0: a chart
//!    representative, on which det A = sign D;
//! 2. segment k joins waypoint k to k + 1; its breaks go 0 = t_0 < ... < t_m = 1 (exact);
//! 3. on each piece [t_i, t_{i+1}] the coordinates are enclosed exactly (affine in t, endpoints
//!    computed in rationals), w by an outward square root, and D by the natural form
//!    intersected with the centred form; the enclosure must exclude 0 with the claimed sign;
//! 4. each solution box contains its waypoint, lies in the open disk, has D of the claimed sign on
//!    its whole lift, and passes a Krawczyk test for the reduced DKP at `rho` (exactly one
//!    solution inside); distinct boxes are disjoint (distinct solutions), equal labels have
//!    equal boxes;
//! 5. `closed` holds exactly when the first and last waypoints are equal;
//! 6. a label P1..P8 is proven to name its box's solution (`super::named_poses`: design g = h = 1,
//!    Table 1's om and rho, the box matched with the checker's own Table 1 solutions); other
//!    labels are descriptive and never printed;
//! 7. the texts a certificate states (`coordinates`, `lift`; a separation's `claim` and wall
//!    `coordinates`) are absent or exactly what is checked for its mode.
//!
//! Proven then: a closed (if claimed) continuous path through the true DKP solutions in the boxes
//! (joined to the waypoints inside the convex boxes) along which det A never vanishes. The
//! summary states the design, the mode, rho and the proven names.
//!
//! # Limits
//! Every file is decided within bounded work: at most [`MAX_WAYPOINTS`] waypoints,
//! [`MAX_PIECES_PER_SEGMENT`] pieces per segment, [`MAX_KNOTS`] wall knots of at most
//! [`MAX_WALL_BITS`] bits per number, bisection depth [`MAX_DEPTH`], and a work budget of
//! [`MAX_WORK`] units over the whole certificate (one unit per f64 evaluation of a polynomial on
//! a cell or piece, [`PRECISE_COST`] more when the 128-bit pass runs). Beyond a limit the
//! certificate is refused as malformed (exit 2) with the limit named. The committed certificates
//! use at most 10 waypoints, 174 pieces per segment, 14 knots of 20 bits, depth 16 and 8,166
//! units; the worst files constructed (docs/trust.md) take a few seconds. Cell and piece
//! evaluations are the only work that grows with the file; the rest (Krawczyk tests, the
//! polynomial algebra of the walls) is bounded by the limits above and the 400-digit limit on
//! numbers (`super::input`).

use super::named_poses::{check_named_box, classify_label, Label};
use super::VerifyError;
use crate::interval::{eval_best, eval_natural, eval_partial_natural, CompiledWithGradient, Interval, MpfrI, Prec, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;
use std::cell::Cell;

pub(super) const PREC: u32 = 128;
pub(super) const CTX: Prec = Prec(PREC);

/// Most waypoints of a path (the committed paths have 10 and 9).
pub const MAX_WAYPOINTS: usize = 100;
/// Most pieces of one segment (the committed paths use at most 174).
pub const MAX_PIECES_PER_SEGMENT: usize = 1000;
/// Most knots of a wall (the committed walls have 14 and 2).
pub const MAX_KNOTS: usize = 64;
/// Deepest bisection of a wall cell (the committed walls use 16 and 14).
pub const MAX_DEPTH: u32 = 20;
/// Largest exact number of a wall (knots, apex, singular point, sector, delta), in bits of
/// numerator plus denominator: every wall cell computes with them exactly, so their size
/// multiplies the cost of a cell (the committed walls use at most 20 bits).
pub const MAX_WALL_BITS: u32 = 256;
/// Work units of one evaluation in 128-bit MPFR, relative to the f64 pass (measured: 0.53 ms
/// against 0.056 ms for the natural and centred forms of the OM1 wall polynomial, 167 terms).
pub const PRECISE_COST: u64 = 10;
/// The work budget of one certificate, in units (see the module docs, "Limits").
pub const MAX_WORK: u64 = 60_000;

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// The work budget of one certificate (module docs, "Limits"). Exhaustion is sticky: every
/// later test fails and the caller reports the limit.
pub struct Budget {
    left: Cell<u64>,
    exhausted: Cell<bool>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget { left: Cell::new(MAX_WORK), exhausted: Cell::new(false) }
    }
}

impl Budget {
    /// Takes `units`; false (and exhausted from now on) when they are not left.
    fn take(&self, units: u64) -> bool {
        match self.left.get().checked_sub(units) {
            Some(r) if !self.exhausted.get() => {
                self.left.set(r);
                true
            }
            _ => {
                self.exhausted.set(true);
                false
            }
        }
    }
    /// Err naming the limit once the budget is exhausted.
    pub(super) fn check(&self) -> Result<(), VerifyError> {
        if self.exhausted.get() {
            Err(mal(format!("work budget exceeded: more than MAX_WORK = {MAX_WORK} units of cell and piece evaluations")))
        } else {
            Ok(())
        }
    }
    /// Units spent so far.
    pub fn spent(&self) -> u64 {
        MAX_WORK - self.left.get()
    }
    /// "; 1234 work units (limit 100000)" for the summaries.
    pub(super) fn used_text(&self) -> String {
        format!("; {} work units (limit {MAX_WORK})", self.spent())
    }
}

/// A polynomial compiled for both passes: outward-rounded f64 first (fast), MPFR only where f64
/// does not decide. Each evaluation spends budget.
pub(super) struct TwoPass {
    fast: CompiledWithGradient<F64I>,
    precise: CompiledWithGradient<MpfrI>,
}

impl TwoPass {
    pub(super) fn new(p: &MPoly) -> TwoPass {
        TwoPass { fast: CompiledWithGradient::new(p, &()), precise: CompiledWithGradient::new(p, &CTX) }
    }
    /// The proven sign (natural form intersected with the centred form) of p on a box given for
    /// both passes; None when undecided (or the budget is gone).
    fn sign<P: FnOnce() -> Option<Vec<MpfrI>>>(&self, fast: Option<&[F64I]>, precise: P, budget: &Budget) -> Option<i8> {
        if !budget.take(1) {
            return None;
        }
        if let Some(b) = fast {
            let v = match best_form(&self.fast, b) {
                Ok(s) => return Some(s),
                Err(v) => v,
            };
            // 0 deep inside the f64 enclosure: 128 bits only remove rounding errors, far smaller
            // than this margin (a guess that never decides anything: a cell left undecided is
            // split).
            if v.lo.is_finite() && v.hi.is_finite() && (-v.lo).min(v.hi) > 1e-6 * (v.hi - v.lo) {
                return None;
            }
        }
        if !budget.take(PRECISE_COST) {
            return None;
        }
        best_form(&self.precise, &precise()?).ok()
    }
    /// p < 0 proven on the box of exact bounds.
    pub(super) fn negative_on(&self, bx: &[(Rational, Rational)], budget: &Budget) -> bool {
        let fast: Vec<F64I> = bx.iter().map(|(l, h)| F64I::from_rational_bounds(l, h, &())).collect();
        self.sign(Some(&fast), || Some(bx.iter().map(|(l, h)| mi(l, h)).collect()), budget) == Some(-1)
    }
}

/// The sign of p on the box from the natural form, or where it does not decide, from the natural
/// form intersected with the centred form (the centred form costs about three natural forms);
/// Err(the enclosure) when neither excludes 0.
fn best_form<I: Interval>(p: &CompiledWithGradient<I>, bx: &[I]) -> Result<i8, I> {
    let decided = |v: &I| if v.is_positive() { Some(1) } else if v.is_negative() { Some(-1) } else { None };
    let n = p.eval(bx);
    if let Some(s) = decided(&n) {
        return Ok(s);
    }
    let v = n.intersect(&p.eval_centered(bx)).unwrap_or(n);
    decided(&v).ok_or(v)
}

/// Exact range of the product of two intervals.
fn mul_range(a: &(Rational, Rational), b: &(Rational, Rational)) -> (Rational, Rational) {
    let p = [Rational::from(&a.0 * &b.0), Rational::from(&a.0 * &b.1), Rational::from(&a.1 * &b.0), Rational::from(&a.1 * &b.1)];
    let lo = p.iter().min().cloned().unwrap_or_default();
    let hi = p.iter().max().cloned().unwrap_or_default();
    (lo, hi)
}

fn rat(v: &Value, what: &str) -> Result<Rational, VerifyError> {
    let s = v.as_str().ok_or_else(|| mal(format!("{what}: not a string")))?;
    super::input::parse_rational(s, what)
}

fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, VerifyError> {
    v.get(k).ok_or_else(|| mal(format!("missing field \"{k}\"")))
}

fn arr<'a>(v: &'a Value, what: &str) -> Result<&'a Vec<Value>, VerifyError> {
    v.as_array().ok_or_else(|| mal(format!("{what}: not an array")))
}

/// An array of at most `max` entries; `limit` names the limit in the error.
fn arr_at_most<'a>(v: &'a Value, what: &str, max: usize, limit: &str) -> Result<&'a Vec<Value>, VerifyError> {
    let a = arr(v, what)?;
    if a.len() > max {
        return Err(mal(format!("{what}: {} entries, above the limit {limit} = {max}", a.len())));
    }
    Ok(a)
}

fn rat3(v: &Value, what: &str) -> Result<[Rational; 3], VerifyError> {
    let a = arr(v, what)?;
    if a.len() != 3 {
        return Err(mal(format!("{what}: expected 3 entries")));
    }
    Ok([rat(&a[0], what)?, rat(&a[1], what)?, rat(&a[2], what)?])
}

/// Indices in the mode's unknowns of the projection coordinates (z, q2, q3) and of the lifted
/// chart coordinate (q4 in OM1, q1 in OM2).
pub(super) fn proj_indices(om: Om) -> ([usize; 3], usize) {
    match om {
        Om::One => ([0, 1, 2], 3),
        Om::Two => ([0, 2, 3], 1),
    }
}

/// The lifted box of a projection box given by exact bounds; None if the box misses the disk.
fn lift<I: Interval>(om: Om, lo: &[Rational; 3], hi: &[Rational; 3], ctx: &I::Ctx) -> Option<[I; 4]> {
    let p: [I; 3] = std::array::from_fn(|k| I::from_rational_bounds(&lo[k], &hi[k], ctx));
    let w = I::one(ctx).sub(&p[1].sqr()).sub(&p[2].sqr()).sqrt()?;
    let (idx, wi) = proj_indices(om);
    let mut u: [I; 4] = std::array::from_fn(|_| I::zero(ctx));
    for k in 0..3 {
        u[idx[k]] = p[k].clone();
    }
    u[wi] = w;
    Some(u)
}

fn lift_mpfr(om: Om, lo: &[Rational; 3], hi: &[Rational; 3]) -> Option<[MpfrI; 4]> {
    lift::<MpfrI>(om, lo, hi, &CTX)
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
    eval_best(d, u, &CTX).certified_sign()
}

/// The DKP right-hand sides at rho: a = rho1^2, b = (rho2^2 + rho3^2) / 2,
/// c = (rho2^2 - rho3^2) sqrt3 / 6 (sqrt3 enclosed outward).
pub(super) fn dkp_rhs(rho: &[Rational; 3]) -> Option<[MpfrI; 3]> {
    let sq = |r: &Rational| Rational::from(r * r);
    let a = sq(&rho[0]);
    let b = (sq(&rho[1]) + sq(&rho[2])) / 2u32;
    let d = sq(&rho[1]) - sq(&rho[2]);
    let sqrt3 = MpfrI::from_rational(&Rational::from(3), PREC).sqrt()?;
    let c = MpfrI::from_rational(&(d / 6u32), PREC).mul(&sqrt3);
    Some([MpfrI::from_rational(&a, PREC), MpfrI::from_rational(&b, PREC), c])
}

/// An approximate inverse of `m` (f64 Gauss-Jordan with partial pivoting), as exact intervals:
/// any matrix is a valid Krawczyk preconditioner, a good one makes the test pass.
pub(super) fn approx_inverse(m: &[Vec<f64>]) -> Option<Vec<Vec<MpfrI>>> {
    let n = m.len();
    let mut a: Vec<Vec<f64>> = m.iter().enumerate().map(|(i, r)| r.iter().copied().chain((0..n).map(|j| if i == j { 1.0 } else { 0.0 })).collect()).collect();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if !(a[p][c].abs() > 1e-300) {
            return None;
        }
        a.swap(c, p);
        let piv = a[c][c];
        a[c].iter_mut().for_each(|e| *e /= piv);
        for r in 0..n {
            if r != c {
                let f = a[r][c];
                let row_c = a[c].clone();
                a[r].iter_mut().zip(&row_c).for_each(|(e, x)| *e -= f * x);
            }
        }
    }
    a.iter().map(|r| r[n..].iter().map(|&e| Rational::from_f64(e).map(|q| MpfrI::from_rational(&q, PREC))).collect()).collect()
}

/// The Krawczyk image K = m - Y g(m) + (I - Y J(X)) (X - m) of the box x (`m` in x, `gm` an
/// enclosure of g at m, `jx` of the Jacobian on x): it holds every zero of g in x whatever Y;
/// K inside the interior of x proves exactly one zero there.
pub(super) fn krawczyk_image(x: &[MpfrI], m: &[MpfrI], gm: &[MpfrI], jx: &[Vec<MpfrI>], y: &[Vec<MpfrI>]) -> Vec<MpfrI> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let mut k = m[i].clone();
            for l in 0..n {
                k = k.sub(&y[i][l].mul(&gm[l]));
            }
            for j in 0..n {
                let mut e = if i == j { MpfrI::one(PREC) } else { MpfrI::zero(PREC) };
                for l in 0..n {
                    e = e.sub(&y[i][l].mul(&jx[l][j]));
                }
                k = k.add(&e.mul(&x[j].sub(&m[j])));
            }
            k
        })
        .collect()
}

/// Krawczyk test for the reduced system G(x) = F(lift x) - (a, b, c) on the box [lo, hi].
fn krawczyk(om: Om, f: &[MPoly; 3], rho: &[Rational; 3], lo: &[Rational; 3], hi: &[Rational; 3]) -> bool {
    let Some(rhs) = dkp_rhs(rho) else { return false };
    let (idx, wi) = proj_indices(om);
    let g_at = |l: &[Rational; 3], h: &[Rational; 3]| -> Option<Vec<MpfrI>> {
        let u = lift_mpfr(om, l, h)?;
        Some((0..3).map(|i| eval_natural(&f[i], &u, &CTX).sub(&rhs[i])).collect())
    };
    let jac_at = |l: &[Rational; 3], h: &[Rational; 3]| -> Option<Vec<Vec<MpfrI>>> {
        let u = lift_mpfr(om, l, h)?;
        if !u[wi].is_positive() {
            return None;
        }
        let x: [MpfrI; 3] = std::array::from_fn(|k| mi(&l[k], &h[k]));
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
    let mm: Vec<Vec<f64>> = jm.iter().map(|r| r.iter().map(|e| e.mid_rational().to_f64()).collect()).collect();
    let Some(y) = approx_inverse(&mm) else { return false };
    let x: Vec<MpfrI> = (0..3).map(|k| mi(&lo[k], &hi[k])).collect();
    let mi3: Vec<MpfrI> = m.iter().map(|r| MpfrI::from_rational(r, PREC)).collect();
    let k = krawczyk_image(&x, &mi3, &gm, &jx, &y);
    (0..3).all(|i| k[i].interior_of(&x[i]))
}

/// How a path certificate says it lifts (z, q2, q3): "q4 = +sqrt(1 - q2^2 - q3^2)" in OM1.
pub fn lift_text(om: Om) -> String {
    format!("{} = +sqrt(1 - q2^2 - q3^2)", if om == Om::One { "q4" } else { "q1" })
}

/// The claim a separation certificate states in words, for its mode.
pub fn separation_claim_text(om: Om) -> String {
    format!("every continuous path of OM{} poses from the DKP solution in the inside box to the one in the outside box meets det A = 0", om.number())
}

/// The coordinates of the OM1 wall, as its certificate states them.
pub const OM1_WALL_COORDINATES: &str = "z = sqrt5 Z; (q2, q3, q4) = (2 sqrt5 A, 2 sqrt5 B, 5 - m) / (5 + m), m = A^2 + B^2; wall m = sigma(Z)^2";
/// The coordinates of the OM2 wall, as its certificate states them.
pub const OM2_WALL_COORDINATES: &str = "chart q1 = +sqrt(1 - r^2), zeta = q2 + i q3 = r e^(i phi), w = sin 3 phi, t = r / (1 + q1); wall z = r (delta - q1 + (w + 1) sigma(t)), sigma piecewise linear through knots [t, sigma]";

/// A descriptive field (`key` of `v`) may be absent; present, it must say exactly `want`, what
/// the checker proves for this mode: a reader of the file is not shown another claim.
fn check_text(v: &Value, key: &str, want: &Value) -> Result<(), VerifyError> {
    match v.get(key) {
        None => Ok(()),
        Some(x) if x == want => Ok(()),
        Some(x) => Err(inv(format!("{key} is {x}, but what is checked is {want}"))),
    }
}

/// rho of a certificate: three positive exact rationals.
fn read_rho(v: &Value) -> Result<[Rational; 3], VerifyError> {
    let rho = rat3(field(v, "rho")?, "rho")?;
    if rho.iter().any(|r| *r <= 0) {
        return Err(mal("rho must be positive"));
    }
    Ok(rho)
}

fn rho_text(rho: &[Rational; 3]) -> String {
    format!("({}, {}, {})", rho[0], rho[1], rho[2])
}

/// A solution box of a path: its label, its bounds, and the Table 1 name once proven.
struct LabelledBox {
    label: String,
    name: Option<&'static str>,
    lo: [Rational; 3],
    hi: [Rational; 3],
}

/// Checks a `rps3/path/1` certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    let schema = field(v, "schema")?.as_str().unwrap_or("");
    if schema == SEPARATION_SCHEMA {
        return verify_separation(v);
    }
    if schema != "rps3/path/1" {
        return Err(mal(format!("schema {schema:?} is not rps3/path/1")));
    }
    let design = super::input::read_design(v)?;
    let om = super::input::read_om(v, "om")?;
    // The shape (every field, no unknown one) is the typed certificate's; the proof steps below
    // read the values.
    let cert: crate::cert::path::PathCertificate = super::input::typed(v, "path certificate")?;
    let sys = dkp_system(&design, om);
    let d = &sys.jac_det;
    let sign = cert.claim.det_a_sign;
    if sign != 1 && sign != -1 {
        return Err(mal("claim.det_a_sign must be 1 or -1"));
    }
    let closed = cert.claim.closed;
    let distinct = cert.claim.distinct_solutions;
    if distinct > MAX_WAYPOINTS {
        return Err(mal(format!("claim.distinct_solutions must be an integer from 0 to {MAX_WAYPOINTS}, not {distinct}")));
    }
    let budget = Budget::default();
    check_text(v, "coordinates", &serde_json::json!(["z", "q2", "q3"]))?;
    check_text(v, "lift", &Value::from(lift_text(om)))?;

    // 1. Waypoints.
    let wps = arr_at_most(field(v, "waypoints")?, "waypoints", MAX_WAYPOINTS, "MAX_WAYPOINTS")?;
    if wps.len() < 2 {
        return Err(mal("a path needs at least two waypoints"));
    }
    let mut points = Vec::new();
    let mut boxes: Vec<LabelledBox> = Vec::new();
    for (k, w) in wps.iter().enumerate() {
        let p = rat3(field(w, "point")?, &format!("waypoint {k}"))?;
        if !box_in_open_disk(&p, &p) {
            return Err(inv(format!("waypoint {k}: q2^2 + q3^2 >= 1 (outside the chart)")));
        }
        let label = classify_label(w.get("label"), &format!("waypoint {k}"))?;
        match w.get("solution_box").filter(|b| !b.is_null()) {
            Some(b) => {
                let (lo, hi) = solution_box(b, &format!("waypoint {k}: solution_box"))?;
                if !(0..3).all(|i| lo[i] <= p[i] && p[i] <= hi[i]) {
                    return Err(inv(format!("waypoint {k}: the point is not in its solution box")));
                }
                let text = w.get("label").and_then(|l| l.as_str()).unwrap_or("").to_string();
                let name = if let Label::Pose(n) = label { Some(n) } else { None };
                boxes.push(LabelledBox { label: text, name, lo, hi });
            }
            None => {
                if let Label::Pose(n) = label {
                    return Err(inv(format!("waypoint {k}: label {n} names a Table 1 pose, but there is no solution box to prove it")));
                }
            }
        }
        points.push(p);
    }

    // 2-3. Segments.
    let segs = arr(field(v, "segments")?, "segments")?;
    if segs.len() != points.len() - 1 {
        return Err(mal("there must be one segment per consecutive pair of waypoints"));
    }
    let dc = TwoPass::new(d);
    let mut pieces = 0usize;
    for (k, s) in segs.iter().enumerate() {
        let from = field(s, "from")?.as_u64().ok_or_else(|| mal("segment.from"))?;
        let to = field(s, "to")?.as_u64().ok_or_else(|| mal("segment.to"))?;
        if from != k as u64 || to != k as u64 + 1 {
            return Err(mal(format!("segment {k} must join waypoints {k} and {}", k + 1)));
        }
        let what = format!("segment {k}: breaks");
        let br: Vec<Rational> = arr_at_most(field(s, "breaks")?, &what, MAX_PIECES_PER_SEGMENT + 1, "MAX_PIECES_PER_SEGMENT + 1")?
            .iter()
            .map(|b| rat(b, "breaks"))
            .collect::<Result<_, _>>()?;
        let sg = arr(field(s, "signs")?, "signs")?;
        if br.len() < 2 || sg.len() != br.len() - 1 {
            return Err(mal(format!("segment {k}: need m + 1 breaks and m signs")));
        }
        if br[0] != 0 || br[br.len() - 1] != 1 || br.windows(2).any(|w| w[0] >= w[1]) {
            return Err(inv(format!("segment {k}: breaks must increase strictly from 0 to 1")));
        }
        let (a, b) = (&points[k], &points[k + 1]);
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
            let fast = lift::<F64I>(om, &lo, &hi, &());
            let mut outside = false;
            let got = dc.sign(fast.as_ref().map(|u| &u[..]), || lift_mpfr(om, &lo, &hi).map(Vec::from).or_else(|| { outside = true; None }), &budget);
            budget.check()?;
            if outside {
                return Err(inv(format!("segment {k} piece {i}: outside the disk")));
            }
            if got != Some(sign) {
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

    // 4. Solution boxes (and 6., their names).
    let rho = if boxes.is_empty() { None } else { Some(read_rho(v)?) };
    if let Some(rho) = &rho {
        for bx in &boxes {
            let label = &bx.label;
            if !box_in_open_disk(&bx.lo, &bx.hi) {
                return Err(inv(format!("solution box {label}: not inside the open disk")));
            }
            let u = lift_mpfr(om, &bx.lo, &bx.hi).ok_or_else(|| inv("solution box outside the disk"))?;
            if sign_of(d, &u) != Some(sign) {
                return Err(inv(format!("solution box {label}: det A not proven of the claimed sign on the box")));
            }
            if !krawczyk(om, &sys.f, rho, &bx.lo, &bx.hi) {
                return Err(inv(format!("solution box {label}: Krawczyk test fails (no proven unique DKP solution)")));
            }
            if let Some(n) = bx.name {
                check_named_box(n, &design, om, rho, &u)?;
            }
        }
    }
    // Equal labels must have equal boxes; distinct boxes must be disjoint (distinct solutions).
    let same = |a: &LabelledBox, b: &LabelledBox| a.lo == b.lo && a.hi == b.hi;
    let mut uniq: Vec<&LabelledBox> = Vec::new();
    for bx in &boxes {
        if let Some(o) = boxes.iter().find(|o| !o.label.is_empty() && o.label == bx.label && !same(o, bx)) {
            return Err(inv(format!("label {} has two different solution boxes", o.label)));
        }
        if !uniq.iter().any(|u| same(u, bx)) {
            uniq.push(bx);
        }
    }
    for i in 0..uniq.len() {
        for j in i + 1..uniq.len() {
            let overlap = (0..3).all(|c| uniq[i].lo[c] <= uniq[j].hi[c] && uniq[j].lo[c] <= uniq[i].hi[c]);
            if overlap {
                return Err(inv(format!("solution boxes {:?} and {:?} overlap: not proven distinct", uniq[i].label, uniq[j].label)));
            }
        }
    }
    if distinct != uniq.len() {
        return Err(inv(format!("claim.distinct_solutions = {distinct}, but {} distinct boxes were checked", uniq.len())));
    }

    // 5. Closed.
    if closed != (points[0] == points[points.len() - 1]) {
        return Err(inv("claim.closed does not match the first and last waypoints"));
    }
    let visits = match &rho {
        Some(rho) if distinct > 0 => {
            let names: Vec<&str> = uniq.iter().filter_map(|b| b.name).collect();
            format!(
                "; visits {distinct} distinct DKP solutions of one joint position (Krawczyk), rho = {}{}",
                rho_text(rho),
                if names.is_empty() { String::new() } else { format!(", among them Table 1's {} (checked)", names.join(", ")) }
            )
        }
        _ => String::new(),
    };
    Ok(format!(
        "path OM{} ({}): {} waypoints, {} segments, {} pieces: det A {} along the whole path{visits}{}",
        om.number(),
        super::input::design_text(&design),
        points.len(),
        segs.len(),
        pieces,
        if sign > 0 { "> 0" } else { "< 0" },
        if closed { "; closed" } else { "" }
    ) + &budget.used_text())
}

// ---------------------------------------------------------------------------------------------
// Separation certificates (`rps3/path/separation/1`): *no* non-singular path joins two poses.
//
// The claim: every continuous path of poses of the mode (any z, any orientation, across the
// chart boundary too) from the DKP solution in the `inside` box to the one in the `outside` box
// meets det A = 0. The proof is a wall: a closed region K of the chart with D > 0 at the inside
// pose and D <= 0 on the whole boundary of K, the outside pose not in K. A path starting in K
// has its chart representative continuous until it leaves K (K stays away from the chart
// boundary), so D, positive at the start, is <= 0 where the path leaves: it vanishes on the way.
//
// Coordinates (OM1 only): z = sqrt5 Z, and the stereographic chart of the hemisphere q4 > 0,
// (q2, q3, q4) = (2 sqrt5 A, 2 sqrt5 B, 5 - m) / (5 + m), m = A^2 + B^2 < 5. Because every term
// of D has deg_z + deg_q2 odd and deg_q3 even (checked), D (5 + m)^9 = sqrt5 E(Z, A, B) with E
// rational: sign E = sign D on the chart. K = {Z <= 0, m <= sigma(Z)^2}, sigma piecewise linear
// through exact knots (sigma(0) = 0, constant below the last knot), sigma^2 < 5.
// The boundary of K is the wall {m = sigma(Z)^2} plus the apex (0, 0, 0). D is invariant under
// the rotation by 120 degrees about the z axis (checked exactly modulo N, with sqrt3 as a ring
// variable), and so is the wall: the wall is checked on the sector |phi| <= 2 atan(t_max) >= 60
// degrees, parametrised by t = tan(phi / 2): (A, B) = sigma ((1 - t^2), 2t) / (1 + t^2).
// - apex: E has no terms of degree < 3 (checked), so on the cone Z = -mu rho, (A, B) = rho (c, s)
//   E / rho^3 is a polynomial P(rho, c, s); P < 0 on [0, rho0] x sector (interval bisection);
// - singular point p = (Z*, A*, 0) of {E = 0}, on the wall: along the wall near p,
//   G(u, t) = E(Z* + u, sigma (1 - t^2), sigma 2t) (1 + t^2)^d with sigma = A* + kappa u has
//   G = 0 and grad G = 0 at 0 exactly, and its Hessian enclosed on [-du, du] x [-dt, dt] is
//   negative definite (upper bound of G_uu < 0, lower bound of det > 0): G < 0 there except at 0
//   (Taylor with integral remainder);
// - elsewhere on Z in [Z_min, -mu rho0]: E < 0 on every cell (MPFR interval bisection);
// - tail Z <= Z_min: with tau = -1/Z, tau^deg E is a polynomial in tau; < 0 on [0, -1/Z_min].

pub use crate::cert::path::SEPARATION_SCHEMA;

fn qr(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn q_pow(r: &Rational, k: u32) -> Rational {
    let mut out = Rational::from(1);
    for _ in 0..k {
        out *= r;
    }
    out
}

/// D(-z, -q2, q3, q4) = -D and D even in q3 (term parities), OM1 unknowns (z, q2, q3, q4).
pub fn om1_parities_hold(d: &MPoly) -> bool {
    d.terms().all(|(e, _)| (e[0] + e[1]) % 2 == 1 && e[2] % 2 == 0)
}

/// D(z, R(q2, q3), q4) = D modulo N for the rotation R by 120 degrees, decided exactly (sqrt3 as
/// a fifth variable reduced by s^2 - 3).
pub fn om1_rotation_invariant(d: &MPoly) -> bool {
    let n = 5;
    let v = |i: usize| MPoly::var(n, i);
    let half = qr(1, 2);
    let s = v(4);
    // (q2, q3) -> (-q2/2 - s q3/2, s q2/2 - q3/2)
    let q2r = (&(-&v(1)) - &(&s * &v(2))).scale(&half);
    let q3r = (&(&s * &v(1)) - &v(2)).scale(&half);
    let d5 = d.remap(n, &[0, 1, 2, 3]);
    let rot = d5.compose(&[v(0), q2r, q3r, v(3), v(4)]);
    let three = MPoly::constant(n, Rational::from(3));
    let sq = &(&s * &s) - &three;
    let diff = (&rot - &d5).rem_monic(&sq, 4);
    let nn = &(&(&(&v(1) * &v(1)) + &(&v(2) * &v(2))) + &(&v(3) * &v(3))) - &MPoly::one(n);
    diff.rem_monic(&nn, 3).is_zero()
}

/// E(Z, A, B) = D (5 + m)^dq / sqrt5 in the scaled stereographic chart (requires the parities).
pub fn om1_scaled_stereographic(d: &MPoly) -> MPoly {
    let n = 3;
    let (zv, av, bv) = (MPoly::var(n, 0), MPoly::var(n, 1), MPoly::var(n, 2));
    let m = &(&av * &av) + &(&bv * &bv);
    let five = MPoly::constant(n, Rational::from(5));
    let (minus, plus) = (&five - &m, &five + &m);
    let dq = d.terms().map(|(e, _)| e[1] + e[2] + e[3]).max().unwrap_or(0);
    let mut out = MPoly::zero(n);
    for (e, c) in d.terms() {
        let (i, j, k, l) = (e[0], e[1], e[2], e[3]);
        // 5^{(i+j+k-1)/2} 2^{j+k} Z^i A^j B^k (5 - m)^l (5 + m)^{dq - j - k - l}
        let coef = Rational::from(c * q_pow(&Rational::from(5), (i + j + k - 1) / 2)) * q_pow(&Rational::from(2), j + k);
        let mono = MPoly::monomial(vec![i, j, k], coef);
        let t = &(&mono * &minus.pow(l)) * &plus.pow(dq - j - k - l);
        out += &t;
    }
    let _ = zv;
    out
}

/// Exact range of c(t) = (1 - t^2)/(1 + t^2) and s(t) = 2t/(1 + t^2) for t in [t0, t1] within
/// [-1, 1] (s is increasing there; c depends on t^2 only).
fn circle_ranges(t0: &Rational, t1: &Rational) -> ((Rational, Rational), (Rational, Rational)) {
    let c = |t: &Rational| {
        let t2 = Rational::from(t * t);
        Rational::from(1 - t2.clone()) / Rational::from(1 + t2)
    };
    let s = |t: &Rational| {
        let t2 = Rational::from(t * t);
        Rational::from(t * 2u32) / Rational::from(1 + t2)
    };
    let (a0, a1) = (Rational::from(t0.abs_ref()), Rational::from(t1.abs_ref()));
    let cmax = if *t0 <= 0 && *t1 >= 0 { Rational::from(1) } else if a0 < a1 { c(t0) } else { c(t1) };
    let cmin = if a0 > a1 { c(t0) } else { c(t1) };
    ((cmin, cmax), (s(t0), s(t1)))
}

/// The wall sigma(Z): exact knots (Z_k, sigma_k), Z_0 = 0 > Z_1 > ..., constant below the last.
#[derive(Clone, Debug)]
pub struct Wall {
    pub knots: Vec<(Rational, Rational)>,
}

impl Wall {
    /// sigma at an exact Z <= 0.
    pub fn sigma(&self, z: &Rational) -> Rational {
        let k = &self.knots;
        if *z <= k[k.len() - 1].0 {
            return k[k.len() - 1].1.clone();
        }
        for w in k.windows(2) {
            if *z <= w[0].0 && *z >= w[1].0 {
                let f = Rational::from(z - &w[1].0) / Rational::from(&w[0].0 - &w[1].0);
                return Rational::from(&w[1].1 + Rational::from(&f * Rational::from(&w[0].1 - &w[1].1)));
            }
        }
        k[0].1.clone()
    }
    /// min and max of sigma over [z0, z1] (z0 <= z1 <= 0), exactly (piecewise linear).
    pub fn range(&self, z0: &Rational, z1: &Rational) -> (Rational, Rational) {
        let mut vals = vec![self.sigma(z0), self.sigma(z1)];
        for (zk, sk) in &self.knots {
            if zk > z0 && zk < z1 {
                vals.push(sk.clone());
            }
        }
        let mn = vals.iter().min().cloned().unwrap_or_default();
        let mx = vals.iter().max().cloned().unwrap_or_default();
        (mn, mx)
    }
}

/// Parameters of a wall proof (all exact).
#[derive(Clone, Debug)]
pub struct WallProof {
    pub wall: Wall,
    pub mu: Rational,
    pub rho0: Rational,
    pub point: [Rational; 3],
    pub kappa: Rational,
    pub du: Rational,
    pub dt: Rational,
    pub t_max: Rational,
    pub max_depth: u32,
}

/// What a checked wall proof measured.
#[derive(Clone, Debug, Default)]
pub struct WallReport {
    pub cells: usize,
    pub apex_cells: usize,
    pub tail_cells: usize,
}

fn mi(lo: &Rational, hi: &Rational) -> MpfrI {
    MpfrI::from_rational_bounds(lo, hi, PREC)
}

/// Bisection of the rectangle [x0, x1] x [t0, t1] until `neg` proves each cell; `skip` cells are
/// covered elsewhere. Invalid(cell) on failure, Malformed when the work budget runs out (`neg`
/// spends it). The stack holds at most 3 max_depth + 1 cells (depth first).
#[allow(clippy::too_many_arguments)]
fn bisect2(
    x0: Rational,
    x1: Rational,
    t0: Rational,
    t1: Rational,
    max_depth: u32,
    skip: &dyn Fn(&Rational, &Rational, &Rational, &Rational) -> bool,
    neg: &dyn Fn(&Rational, &Rational, &Rational, &Rational) -> bool,
    count: &mut usize,
    budget: &Budget,
) -> Result<(), VerifyError> {
    let mut stack = vec![(x0, x1, t0, t1, 0u32)];
    while let Some((a, b, c, d, dep)) = stack.pop() {
        if skip(&a, &b, &c, &d) {
            continue;
        }
        *count += 1;
        let proven = neg(&a, &b, &c, &d);
        budget.check()?;
        if proven {
            continue;
        }
        if dep >= max_depth {
            return Err(inv(format!("cell [{}, {}] x [{}, {}] not proven (depth {dep})", a.to_f64(), b.to_f64(), c.to_f64(), d.to_f64())));
        }
        let mx = Rational::from(&a + &b) / 2u32;
        let mt = Rational::from(&c + &d) / 2u32;
        stack.push((a.clone(), mx.clone(), c.clone(), mt.clone(), dep + 1));
        stack.push((a, mx.clone(), mt.clone(), d.clone(), dep + 1));
        stack.push((mx.clone(), b.clone(), c, mt.clone(), dep + 1));
        stack.push((mx, b, mt, d, dep + 1));
    }
    Ok(())
}

/// Prefixes the message of an Invalid error (a failed check) with where it failed.
fn within(what: &str) -> impl Fn(VerifyError) -> VerifyError + '_ {
    move |e| match e {
        VerifyError::Invalid(m) => inv(format!("{what}: {m}")),
        other => other,
    }
}

/// An exact number of a wall, at most [`MAX_WALL_BITS`] bits.
fn wall_rat(v: &Value, what: &str) -> Result<Rational, VerifyError> {
    let r = rat(v, what)?;
    let bits = r.numer().significant_bits() + r.denom().significant_bits();
    if bits > MAX_WALL_BITS {
        return Err(mal(format!("{what}: a number of {bits} bits, above the limit MAX_WALL_BITS = {MAX_WALL_BITS}")));
    }
    Ok(r)
}

/// The max_depth of a wall, at most [`MAX_DEPTH`].
fn read_max_depth(w: &Value) -> Result<u32, VerifyError> {
    Ok(super::input::read_count(w, "max_depth", MAX_DEPTH as u64).map_err(|e| mal(format!("wall: {e} (limit MAX_DEPTH)")))? as u32)
}

/// The knots of a wall, [a, b] pairs, at most [`MAX_KNOTS`].
fn read_knots(w: &Value, what: &str) -> Result<Vec<(Rational, Rational)>, VerifyError> {
    arr_at_most(field(w, "knots")?, "wall.knots", MAX_KNOTS, "MAX_KNOTS")?
        .iter()
        .map(|kn| match arr(kn, "knot")?.as_slice() {
            [a, b] => Ok((wall_rat(a, "knot")?, wall_rat(b, "knot")?)),
            _ => Err(mal(format!("a knot is {what}"))),
        })
        .collect()
}

/// Checks the wall proof for E (see the section comment): E <= 0 on the whole wall, = 0 only at
/// the apex and the singular point (and its rotations).
pub fn check_wall(e: &MPoly, p: &WallProof, budget: &Budget) -> Result<WallReport, VerifyError> {
    let k = &p.wall.knots;
    let zero = Rational::new();
    if k.len() < 3 || k[0].0 != 0 || k[0].1 != 0 {
        return Err(inv("the wall must start at the apex knot (0, 0)"));
    }
    if k.windows(2).any(|w| w[1].0 >= w[0].0) {
        return Err(inv("wall knots must have strictly decreasing Z"));
    }
    if k[1..].iter().any(|(_, s)| *s <= 0 || Rational::from(s * s) >= 5) {
        return Err(inv("sigma must be in (0, sqrt5) below the apex (K inside the chart)"));
    }
    // Sector: 2 atan(t_max) >= 60 degrees <=> 3 t_max^2 >= 1, and t_max <= 1.
    if !(Rational::from(&p.t_max * &p.t_max) * 3u32 >= 1 && p.t_max <= 1) {
        return Err(inv("t_max must satisfy 1/sqrt3 <= t_max <= 1"));
    }
    // Apex: knot 1 is (-mu rho0, rho0).
    let z_apex = -Rational::from(&p.mu * &p.rho0);
    if k[1].0 != z_apex || k[1].1 != p.rho0 || p.mu <= 0 || p.rho0 <= 0 {
        return Err(inv("the first wall piece must be the cone Z = -mu sigma up to sigma = rho0"));
    }
    let mut rep = WallReport::default();
    // Homogeneous parts below degree 3 vanish.
    if e.terms().any(|(ex, _)| ex.iter().sum::<u32>() < 3) {
        return Err(inv("E has terms of degree < 3 at the apex"));
    }
    // P(rho, c, s) = sum over terms of coef (-mu)^i rho^{deg-3} c^j s^k.
    let mut papex = MPoly::zero(3);
    for (ex, c) in e.terms() {
        let deg = ex[0] + ex[1] + ex[2];
        let coef = Rational::from(c * q_pow(&Rational::from(-&p.mu), ex[0]));
        papex.add_term(vec![deg - 3, ex[1], ex[2]], coef);
    }
    let papex_c = TwoPass::new(&papex);
    let tneg = Rational::from(-&p.t_max);
    bisect2(
        zero.clone(),
        p.rho0.clone(),
        tneg.clone(),
        p.t_max.clone(),
        p.max_depth,
        &|_, _, _, _| false,
        &|r0, r1, t0, t1| {
            let (c, s) = circle_ranges(t0, t1);
            papex_c.negative_on(&[(r0.clone(), r1.clone()), c, s], budget)
        },
        &mut rep.apex_cells,
        budget,
    )
    .map_err(within("apex"))?;
    // Singular point.
    let [zs, a_s, bs] = &p.point;
    if *bs != 0 || *a_s <= 0 || *zs >= z_apex {
        return Err(inv("the singular point must be (Z*, A* > 0, 0) below the apex piece"));
    }
    let (zlo, zhi) = (Rational::from(zs - &p.du), Rational::from(zs + &p.du));
    for (zz, want) in [(zlo.clone(), Rational::from(a_s - Rational::from(&p.kappa * &p.du))), (zhi.clone(), Rational::from(a_s + Rational::from(&p.kappa * &p.du)))] {
        if !k.iter().any(|(zk, sk)| *zk == zz && *sk == want) {
            return Err(inv(format!("no wall knot (Z* -+ du, A* -+ kappa du) at Z = {zz}")));
        }
    }
    if k.iter().any(|(zk, sk)| *zk > zlo && *zk < zhi && (*zk != *zs || sk != a_s)) {
        return Err(inv("the wall is not the line sigma = A* + kappa (Z - Z*) on [Z* - du, Z* + du]"));
    }
    if p.du <= 0 || p.dt <= 0 || p.dt >= p.t_max || zlo <= *k.last().map(|x| &x.0).unwrap_or(&zero) {
        return Err(inv("bad du or dt"));
    }
    let g = wall_local_polynomial(e, p);
    let origin = [Rational::new(), Rational::new()];
    if g.eval(&origin) != 0 || g.derivative(0).eval(&origin) != 0 || g.derivative(1).eval(&origin) != 0 {
        return Err(inv("the singular point is not a critical zero of E along the wall"));
    }
    let v = [mi(&Rational::from(-&p.du), &p.du), mi(&Rational::from(-&p.dt), &p.dt)];
    let guu = eval_best(&g.derivative(0).derivative(0), &v, &CTX);
    let gut = eval_best(&g.derivative(0).derivative(1), &v, &CTX);
    let gtt = eval_best(&g.derivative(1).derivative(1), &v, &CTX);
    if !(guu.is_negative() && guu.mul(&gtt).sub(&gut.sqr()).is_positive()) {
        return Err(inv("the Hessian along the wall is not proven negative definite near the singular point"));
    }
    // Regular part.
    let ec = TwoPass::new(e);
    let wall = &p.wall;
    let dt = p.dt.clone();
    let (zlo2, zhi2) = (zlo.clone(), zhi.clone());
    let skip = move |z0: &Rational, z1: &Rational, t0: &Rational, t1: &Rational| -> bool {
        *z0 >= zlo2 && *z1 <= zhi2 && *t0 >= Rational::from(-&dt) && *t1 <= dt
    };
    let negf = |z0: &Rational, z1: &Rational, t0: &Rational, t1: &Rational| -> bool {
        let sg = wall.range(z0, z1);
        let (c, s) = circle_ranges(t0, t1);
        ec.negative_on(&[(z0.clone(), z1.clone()), mul_range(&sg, &c), mul_range(&sg, &s)], budget)
    };
    for w in k[1..].windows(2) {
        bisect2(w[1].0.clone(), w[0].0.clone(), tneg.clone(), p.t_max.clone(), p.max_depth, &skip, &negf, &mut rep.cells, budget)?;
    }
    // Tail.
    let zmin = &k[k.len() - 1].0;
    let smin = &k[k.len() - 1].1;
    let coeffs = e.coeffs_in(0);
    let dz = coeffs.len().saturating_sub(1) as u32;
    let mut tail = MPoly::zero(3);
    for (i, ci) in coeffs.iter().enumerate() {
        let sgn = if i % 2 == 0 { Rational::from(1) } else { Rational::from(-1) };
        for (ex, c) in ci.terms() {
            tail.add_term(vec![dz - i as u32, ex[1], ex[2]], Rational::from(c * &sgn));
        }
    }
    let tail_c = TwoPass::new(&tail);
    let tau_max = Rational::from(-Rational::from(1) / zmin.clone());
    let sg = (smin.clone(), smin.clone());
    bisect2(
        zero,
        tau_max,
        tneg,
        p.t_max.clone(),
        p.max_depth,
        &|_, _, _, _| false,
        &|u0, u1, t0, t1| {
            let (c, s) = circle_ranges(t0, t1);
            tail_c.negative_on(&[(u0.clone(), u1.clone()), mul_range(&sg, &c), mul_range(&sg, &s)], budget)
        },
        &mut rep.tail_cells,
        budget,
    )
    .map_err(within("tail"))?;
    Ok(rep)
}

/// G(u, t) = E(Z* + u, sigma (1 - t^2), sigma 2t) (1 + t^2)^d, sigma = A* + kappa u, d the degree
/// of E in (A, B): E along the wall near the singular point, times a positive factor.
pub fn wall_local_polynomial(e: &MPoly, p: &WallProof) -> MPoly {
    let dab = e.terms().map(|(ex, _)| ex[1] + ex[2]).max().unwrap_or(0);
    let mut eh = MPoly::zero(4);
    for (ex, c) in e.terms() {
        eh.add_term(vec![ex[0], ex[1], ex[2], dab - ex[1] - ex[2]], c.clone());
    }
    let (u, t) = (MPoly::var(2, 0), MPoly::var(2, 1));
    let one = MPoly::one(2);
    let sigma = &MPoly::constant(2, p.point[1].clone()) + &u.scale(&p.kappa);
    let t2 = &t * &t;
    let images = [
        &MPoly::constant(2, p.point[0].clone()) + &u,
        &sigma * &(&one - &t2),
        &sigma * &t.scale(&Rational::from(2)),
        &one + &t2,
    ];
    eh.compose(&images)
}

fn rat_list(v: &Value, what: &str) -> Result<Vec<Rational>, VerifyError> {
    arr(v, what)?.iter().map(|x| rat(x, what)).collect()
}

fn solution_box(v: &Value, what: &str) -> Result<([Rational; 3], [Rational; 3]), VerifyError> {
    let rows = arr(v, what)?;
    if rows.len() != 3 {
        return Err(mal(format!("{what}: expected 3 rows")));
    }
    let mut lo: [Rational; 3] = Default::default();
    let mut hi: [Rational; 3] = Default::default();
    for i in 0..3 {
        let r = rat_list(&rows[i], what)?;
        if r.len() != 2 || r[0] > r[1] {
            return Err(mal(format!("{what}: rows must be [lo, hi]")));
        }
        lo[i] = r[0].clone();
        hi[i] = r[1].clone();
    }
    Ok((lo, hi))
}

/// Upper bound of m = A^2 + B^2 = 5 r^2 / (1 + q4)^2 (r^2 = q2^2 + q3^2) and the Z range of a
/// projection box (z, q2, q3), as MPFR intervals.
fn stereo_of_box(lo: &[Rational; 3], hi: &[Rational; 3]) -> Option<(MpfrI, MpfrI)> {
    let u = lift_mpfr(Om::One, lo, hi)?;
    let r2 = u[1].sqr().add(&u[2].sqr());
    let five = MpfrI::from_rational(&Rational::from(5), PREC);
    let m = five.mul(&r2).div(&MpfrI::one(PREC).add(&u[3]).sqr())?;
    let z = u[0].div(&five.sqrt()?)?;
    Some((m, z))
}

/// One of the two poses of a separation certificate.
struct SeparatedPose {
    lo: [Rational; 3],
    hi: [Rational; 3],
    /// Its Table 1 name, proven (None: unlabelled or a descriptive label, never printed).
    name: Option<&'static str>,
}

/// The `inside` and `outside` poses of a separation certificate at rho: each box lies in the open
/// disk, holds a Krawczyk-proven DKP solution, has det A > 0 (D > 0) on its whole lift and, when
/// labelled P1..P8, is proven to hold that Table 1 pose (both walls need the same).
fn separated_poses(v: &Value, design: &Design, om: Om, sys: &crate::robot::DkpSystem, rho: &[Rational; 3]) -> Result<[SeparatedPose; 2], VerifyError> {
    let one = |key: &str| -> Result<SeparatedPose, VerifyError> {
        let obj = field(v, key)?;
        let label = classify_label(obj.get("label"), key)?;
        let (lo, hi) = solution_box(field(obj, "solution_box")?, &format!("{key}.solution_box"))?;
        if let Some(p) = obj.get("point").filter(|p| !p.is_null()) {
            let p = rat3(p, &format!("{key}.point"))?;
            if !(0..3).all(|i| lo[i] <= p[i] && p[i] <= hi[i]) {
                return Err(inv(format!("{key}: the point is not in its solution box")));
            }
        }
        if !box_in_open_disk(&lo, &hi) {
            return Err(inv(format!("{key} box: not inside the open disk")));
        }
        if !krawczyk(om, &sys.f, rho, &lo, &hi) {
            return Err(inv(format!("{key} box: Krawczyk test fails (no proven unique DKP solution)")));
        }
        let u = lift_mpfr(om, &lo, &hi).ok_or_else(|| inv(format!("{key} box outside the disk")))?;
        if sign_of(&sys.jac_det, &u) != Some(1) {
            return Err(inv(format!("{key} box: det A not proven > 0")));
        }
        let name = match label {
            Label::Pose(n) => {
                check_named_box(n, design, om, rho, &u).map_err(within(key))?;
                Some(n)
            }
            _ => None,
        };
        Ok(SeparatedPose { lo, hi, name })
    };
    Ok([one("inside")?, one("outside")?])
}

/// "separation OM1 (g = 1, h = 1), rho = (...): every path of poses from P4 to P1 meets det A = 0":
/// the names only where proven.
fn separation_claim(om: Om, design: &Design, rho: &[Rational; 3], poses: &[SeparatedPose; 2]) -> String {
    format!(
        "separation OM{} ({}), rho = {}: every path of poses from {} to {} meets det A = 0",
        om.number(),
        super::input::design_text(design),
        rho_text(rho),
        poses[0].name.unwrap_or("the DKP solution in the inside box"),
        poses[1].name.unwrap_or("the one in the outside box")
    )
}

/// Checks a `rps3/path/separation/1` certificate.
/// The exact parameters of an OM1 surface-of-revolution wall (`cert::path::RevolutionWall`).
pub fn read_wall_proof(w: &Value) -> Result<WallProof, VerifyError> {
    let knots = read_knots(w, "[Z, sigma]")?;
    let sp = field(w, "singular_point")?;
    let pt = arr(field(sp, "point")?, "singular_point.point")?;
    if pt.len() != 3 {
        return Err(mal("singular_point.point: 3 entries"));
    }
    Ok(WallProof {
        wall: Wall { knots },
        mu: wall_rat(field(field(w, "apex")?, "mu")?, "mu")?,
        rho0: wall_rat(field(field(w, "apex")?, "rho0")?, "rho0")?,
        point: [wall_rat(&pt[0], "singular_point.point")?, wall_rat(&pt[1], "singular_point.point")?, wall_rat(&pt[2], "singular_point.point")?],
        kappa: wall_rat(field(sp, "kappa")?, "kappa")?,
        du: wall_rat(field(sp, "du")?, "du")?,
        dt: wall_rat(field(sp, "dt")?, "dt")?,
        t_max: wall_rat(field(w, "t_max")?, "t_max")?,
        max_depth: read_max_depth(w)?,
    })
}

pub fn verify_separation(v: &Value) -> Result<String, VerifyError> {
    // the kind's own reader checks its schema (found by the verify_wall fuzz target: called
    // directly, a wall with a mangled schema string was accepted)
    if v.get("schema").and_then(|s| s.as_str()) != Some(crate::cert::path::SEPARATION_SCHEMA) {
        return Err(VerifyError::Malformed(format!("schema is not {:?}", crate::cert::path::SEPARATION_SCHEMA)));
    }
    let design = super::input::read_design(v)?;
    let om = super::input::read_om(v, "om")?;
    let rho = read_rho(v)?;
    let budget = Budget::default();
    check_text(v, "claim", &Value::from(separation_claim_text(om)))?;
    let wall_coordinates = if om == Om::One { OM1_WALL_COORDINATES } else { OM2_WALL_COORDINATES };
    check_text(field(v, "wall")?, "coordinates", &Value::from(wall_coordinates)).map_err(within("wall"))?;
    // The shape (every field, no unknown one) is the typed certificate's; the proof steps below
    // read the values.
    {
        use crate::cert::path::{GraphWall, RevolutionWall, SeparationCertificate};
        let wall = field(v, "wall")?;
        match om {
            Om::One => drop(super::input::typed::<RevolutionWall>(wall, "wall (OM1: a surface of revolution)")?),
            Om::Two => drop(super::input::typed::<GraphWall>(wall, "wall (OM2: a graph)")?),
        }
        super::input::typed::<SeparationCertificate>(v, "separation certificate")?;
    }
    if om == Om::Two {
        return verify_separation_om2(v, &design, &rho, &budget);
    }
    let sys = dkp_system(&design, om);
    let d = &sys.jac_det;
    if !om1_parities_hold(d) {
        return Err(inv("D does not have the parities the scaled chart needs"));
    }
    if !om1_rotation_invariant(d) {
        return Err(inv("D is not invariant under the rotation by 120 degrees"));
    }
    let e = om1_scaled_stereographic(d);
    let proof = read_wall_proof(field(v, "wall")?)?;
    let rep = check_wall(&e, &proof, &budget).map_err(within("wall"))?;
    let poses = separated_poses(v, &design, om, &sys, &rho)?;
    let [inside, outside] = &poses;
    // Inside K: Z < 0 and m < sigma(Z)^2 on the whole box.
    let (m, z) = stereo_of_box(&inside.lo, &inside.hi).ok_or_else(|| inv("inside box: no lift"))?;
    let (Some(z0), Some(z1)) = (z.lo_rational(), z.hi_rational()) else { return Err(inv("inside box: unbounded")) };
    if z1 >= 0 {
        return Err(inv("inside box: not below z = 0"));
    }
    let (smin, _) = proof.wall.range(&z0, &z1);
    if !MpfrI::from_rational(&Rational::from(&smin * &smin), PREC).sub(&m).is_positive() {
        return Err(inv("inside box: not proven inside the wall"));
    }
    // Outside K: z > 0 on the whole box.
    if outside.lo[0] <= 0 {
        return Err(inv("outside box: not proven above z = 0 (outside the wall)"));
    }
    Ok(format!(
        "{} (wall of {} knots: {} wall cells, {} apex cells, {} tail cells, D <= 0 on the wall, = 0 only at the apex and a conical point)",
        separation_claim(om, &design, &rho, &poses),
        proof.wall.knots.len(),
        rep.cells,
        rep.apex_cells,
        rep.tail_cells
    ) + &budget.used_text())
}

// ---------------------------------------------------------------------------------------------
// OM2 separation (P8 | P5): a wall that is a *graph* z = F(zeta) over the whole disk, through
// OM2's three singular half-circles. See docs/workspace-separation-om2.md for the mathematics.
//
// Reduction (all exact, re-derived from the geometry): with q4 = 0 and D in (z, q1, q2, q3),
//   D = q1 Ghat(z, q1, u, s) modulo N,  u = q2^2 + q3^2,  s = 3 q2^2 q3 - q3^3 = Im (q2 + i q3)^3.
// The checker reduces D modulo N to c0 + q1 c1 (c0, c1 in Q[z, q2, q3]), writes c0 and c1 as
// polynomials in (z, u, s) by subduction (exact; it fails unless they are invariant under the
// symmetries of the triangle), divides the first by 1 - u (= q1^2 on N) and re-expands the
// identity q1 Ghat - D = 0 modulo N. Consequences: D = 0 on the whole equator q1 = 0 (so a path
// with det A != 0 never leaves the open hemisphere q1 > 0, the chart), and on the chart
// sign D = sign Ghat, a function of (z, r = |zeta|, w = sin 3 phi) only (u = r^2, s = r^3 w).
//
// The wall: z = F(zeta) = r (delta - q1 + (w + 1) sigma(t)), t = r / (1 + q1) in [0, 1) (so
// r = 2t / (1 + t^2), q1 = (1 - t^2) / (1 + t^2)), sigma piecewise linear through exact knots
// (t_k, sigma_k), t_0 = 0 < ... < t_n = 1. F is continuous on the open disk (F -> 0 as r -> 0),
// so {z < F} and {z > F} are the two sides of its graph in the chart. With delta = 0 the graph
// contains the three half-circles {w = -1, z = -r q1} (the circle {q2 = 0, z = -q1 q3} of
// `aspect_cover` and its rotations by 120 degrees), where D vanishes to second order.
// On the graph, Ghat (1 + t^2)^dmax = Q(t, w, sigma), a polynomial; the checker divides Q exactly
// by t^3 (every term of Ghat has weight >= 3 with z, r ~ t) and, when the remainder is zero, by
// (w + 1) (exact: the graph contains the half-circles), giving H; on each knot piece sigma(t) is
// substituted (linear), giving H_k(t, w). Then H_k <= 0 on [t_k, t_{k+1}] x [-1, 1]: by interval
// bisection (MPFR, natural form intersected with the centred form) where H_k < 0, and in the
// corner cell at (t, w) = (1, -1) (the half-circles' ends on the equator, where H = 0) by
// monotonicity: dH_k/dt >= 0 on the cell, dH_k/dw (1, w) <= 0 on its edge t = 1, and
// H_k(1, -1) <= 0 exactly, so H_k(t, w) <= H_k(1, w) <= H_k(1, -1) <= 0.
// So D = q1 t^3 (w + 1) H / (1 + t^2)^dmax <= 0 on the whole graph. |F| < B = |delta| + 1 +
// 2 max |sigma_k|; the inside (below) box has z < -B, the outside (above) box z > B, both are
// Krawczyk boxes of DKP solutions with det A > 0 proven on the whole box. A path of poses from
// one to the other with det A != 0 stays in the chart and crosses the graph (intermediate value
// theorem for z - F along it) at a pose with D <= 0, while D > 0 at its start: D vanishes on it.
// The mirror (z, q2, q3) -> (-z, q2, -q3) maps D to -D (checked exactly): the mirror images of
// the two components are two components of det A < 0, so OM2 has at least 4 aspects.

/// The OM2 parts of D (unknowns (z, q1, q2, q3)) modulo N: D = c0 + q1 c1, c0, c1 in (z, q2, q3).
pub fn om2_split_q1(d: &MPoly) -> (MPoly, MPoly) {
    let n = 3;
    let (q2, q3) = (MPoly::var(n, 1), MPoly::var(n, 2));
    let one_minus_r2 = &(&MPoly::one(n) - &(&q2 * &q2)) - &(&q3 * &q3);
    let (mut c0, mut c1) = (MPoly::zero(n), MPoly::zero(n));
    for (e, c) in d.terms() {
        let base = MPoly::monomial(vec![e[0], e[2], e[3]], c.clone());
        let t = &base * &one_minus_r2.pow(e[1] / 2);
        if e[1] % 2 == 0 {
            c0 += &t;
        } else {
            c1 += &t;
        }
    }
    (c0, c1)
}

/// p(z, q2, q3) as P(z, u, s), u = q2^2 + q3^2, s = 3 q2^2 q3 - q3^3, by subduction in the lex
/// order q2 > q3 (the leading monomial of u^a s^b is 3^b q2^(2a + 2b) q3^b, distinct for distinct
/// (a, b)); None when p is not of that form (not invariant under the triangle's symmetries).
pub fn om2_invariant_form(p: &MPoly) -> Option<MPoly> {
    let n = 3;
    let (q2, q3) = (MPoly::var(n, 1), MPoly::var(n, 2));
    let u = &(&q2 * &q2) + &(&q3 * &q3);
    let s = &(&(&q2 * &q2) * &q3).scale(&Rational::from(3)) - &q3.pow(3);
    let mut rest = p.clone();
    let mut out = MPoly::zero(n);
    let mut steps = 0usize;
    while !rest.is_zero() {
        steps += 1;
        if steps > 100_000 {
            return None;
        }
        let (e, c) = rest.terms().max_by(|a, b| (a.0[1], a.0[2], a.0[0]).cmp(&(b.0[1], b.0[2], b.0[0])))?;
        let (e, c) = (e.clone(), c.clone());
        if e[1] % 2 != 0 || e[1] / 2 < e[2] {
            return None;
        }
        let (a, b) = (e[1] / 2 - e[2], e[2]);
        let coef = c / q_pow(&Rational::from(3), b);
        out.add_term(vec![e[0], a, b], coef.clone());
        let t = &MPoly::monomial(vec![e[0], 0, 0], coef) * &(&u.pow(a) * &s.pow(b));
        rest = &rest - &t;
    }
    Some(out)
}

/// Ghat(z, q1, u, s) with D = q1 Ghat(z, q1, q2^2 + q3^2, 3 q2^2 q3 - q3^3) modulo N (OM2
/// unknowns (z, q1, q2, q3)); the identity is re-checked by expansion. None if D is not of
/// that form.
pub fn om2_reduced_det(d: &MPoly) -> Option<MPoly> {
    let (c0, c1) = om2_split_q1(d);
    let p0 = om2_invariant_form(&c0)?;
    let p1 = om2_invariant_form(&c1)?;
    // p0 = (1 - u) p0' (on N, 1 - u = q1^2).
    let one_minus_u = &MPoly::one(3) - &MPoly::var(3, 1);
    let p0d = p0.div_exact(&one_minus_u)?;
    let g = &p1.remap(4, &[0, 2, 3]) + &(&MPoly::var(4, 1) * &p0d.remap(4, &[0, 2, 3]));
    // q1 g(z, q1, u(q), s(q)) - D = 0 modulo N.
    let v = |i: usize| MPoly::var(4, i);
    let u = &(&v(2) * &v(2)) + &(&v(3) * &v(3));
    let s = &(&(&v(2) * &v(2)) * &v(3)).scale(&Rational::from(3)) - &v(3).pow(3);
    let back = &v(1) * &g.compose(&[v(0), v(1), u, s]);
    let nn = &(&(&v(1) * &v(1)) + &(&(&v(2) * &v(2)) + &(&v(3) * &v(3)))) - &MPoly::one(4);
    if !(&back - d).rem_monic(&nn, 1).is_zero() {
        return None;
    }
    Some(g)
}

/// D(-z, q1, q2, -q3) = -D exactly (OM2): the mirror swaps the signs of det A.
pub fn om2_mirror_flips_sign(d: &MPoly) -> bool {
    let v = |i: usize| MPoly::var(4, i);
    let m = d.compose(&[-&v(0), v(1), v(2), -&v(3)]);
    (&m + d).is_zero()
}

/// The graph wall of OM2: z = r (delta - q1 + (w + 1) sigma(t)), sigma through the knots.
#[derive(Clone, Debug)]
pub struct GraphWall {
    pub delta: Rational,
    /// (t_k, sigma_k), t_0 = 0 < t_1 < ... < t_n = 1.
    pub knots: Vec<(Rational, Rational)>,
    pub max_depth: u32,
}

impl GraphWall {
    /// B with |F| < B on the open disk (r < 1, 0 < q1 <= 1, 0 <= w + 1 <= 2).
    pub fn height_bound(&self) -> Rational {
        let smax = self.knots.iter().map(|(_, s)| Rational::from(s.abs_ref())).max().unwrap_or_default();
        Rational::from(self.delta.abs_ref()) + 1 + smax * 2u32
    }
}

/// What a checked graph wall measured.
#[derive(Clone, Debug, Default)]
pub struct GraphWallReport {
    pub cells: usize,
    pub corner_cells: usize,
    /// The wall contains the singular half-circles (Q divisible by w + 1).
    pub through_circles: bool,
    pub h_terms: usize,
}

/// Q(t, w, sigma) = Ghat(F, q1, r^2, r^3 w) (1 + t^2)^dmax divided by t^3 and, when exact, by
/// (w + 1); the flag says whether the second division was exact.
pub fn om2_wall_polynomial(g: &MPoly, delta: &Rational) -> Option<(MPoly, bool)> {
    let n = 3;
    let (t, w, sg) = (MPoly::var(n, 0), MPoly::var(n, 1), MPoly::var(n, 2));
    let one = MPoly::one(n);
    let tt = &t * &t;
    let big_t = &one + &tt;
    let w1 = &w + &one;
    // Numerators over powers of T = 1 + t^2: z (T^2), q1 (T), u (T^2), s (T^3).
    let zn = &t.scale(&Rational::from(2)) * &(&(&big_t.scale(delta) - &(&one - &tt)) + &(&w1 * &(&sg * &big_t)));
    let q1n = &one - &tt;
    let un = tt.scale(&Rational::from(4));
    let sn = &(&tt * &t).scale(&Rational::from(8)) * &w;
    let weight = |e: &[u32]| 2 * e[0] + e[1] + 2 * e[2] + 3 * e[3];
    let dmax = g.terms().map(|(e, _)| weight(e)).max()?;
    let mut q = MPoly::zero(n);
    for (e, c) in g.terms() {
        let term = &(&(&zn.pow(e[0]) * &q1n.pow(e[1])) * &(&un.pow(e[2]) * &sn.pow(e[3]))) * &big_t.pow(dmax - weight(e));
        q += &term.scale(c);
    }
    let q = q.div_exact(&tt.mul_term(&[1, 0, 0], &Rational::from(1)))?;
    match q.div_exact(&w1) {
        Some(h) => Some((h, true)),
        None => Some((q, false)),
    }
}

/// Checks the graph wall for Ghat: D <= 0 on the whole graph (see the section comment).
pub fn check_graph_wall(g: &MPoly, wall: &GraphWall, budget: &Budget) -> Result<GraphWallReport, VerifyError> {
    let k = &wall.knots;
    if k.len() < 2 || k[0].0 != 0 || k[k.len() - 1].0 != 1 {
        return Err(inv("the knots must run from t = 0 to t = 1"));
    }
    if k.windows(2).any(|p| p[1].0 <= p[0].0) {
        return Err(inv("knot parameters must increase strictly"));
    }
    let (h, through) = om2_wall_polynomial(g, &wall.delta).ok_or_else(|| inv("Ghat on the wall is not divisible by t^3 (no apex of order 3)"))?;
    let mut rep = GraphWallReport { through_circles: through, h_terms: h.num_terms(), ..Default::default() };
    let one = Rational::from(1);
    let minus_one = Rational::from(-1);
    for p in k.windows(2) {
        let (t0, s0) = &p[0];
        let (t1, s1) = &p[1];
        let slope = Rational::from(s1 - s0) / Rational::from(t1 - t0);
        // sigma(t) = s0 + slope (t - t0) substituted: H_k(t, w).
        let (tv, wv) = (MPoly::var(2, 0), MPoly::var(2, 1));
        let sig = &MPoly::constant(2, s0 - Rational::from(&slope * t0)) + &tv.scale(&slope);
        let hk = h.compose(&[tv.clone(), wv.clone(), sig]);
        let two_pass = TwoPass::new(&hk);
        let hc = &two_pass.precise;
        let at_corner = *t1 == one;
        let corner_value_ok = !at_corner || hk.eval(&[one.clone(), minus_one.clone()]) <= 0;
        let corners = std::cell::Cell::new(0usize);
        let neg = |a: &Rational, b: &Rational, c: &Rational, d: &Rational| -> bool {
            if two_pass.negative_on(&[(a.clone(), b.clone()), (c.clone(), d.clone())], budget) {
                return true;
            }
            if at_corner && *b == one && *c == minus_one && corner_value_ok && budget.take(2 * PRECISE_COST) {
                // Monotone towards the corner: dH/dt >= 0 on the cell, dH/dw <= 0 on the edge t = 1.
                let gt = hc.gradient(&[mi(a, b), mi(c, d)])[0].clone();
                let gw = hc.gradient(&[mi(&one, &one), mi(c, d)])[1].clone();
                let t_ok = gt.lo_rational().is_some_and(|l| l >= 0);
                let w_ok = gw.hi_rational().is_some_and(|u| u <= 0);
                if t_ok && w_ok {
                    corners.set(corners.get() + 1);
                    return true;
                }
            }
            false
        };
        let mut count = 0usize;
        bisect2(t0.clone(), t1.clone(), minus_one.clone(), one.clone(), wall.max_depth, &|_, _, _, _| false, &neg, &mut count, budget)
            .map_err(|e| within(&format!("piece t in [{}, {}]", t0, t1))(e))?;
        rep.corner_cells += corners.get();
        rep.cells += count;
    }
    Ok(rep)
}

/// Checks an OM2 `rps3/path/separation/1` certificate (graph wall; see the section comment).
fn verify_separation_om2(v: &Value, design: &Design, rho: &[Rational; 3], budget: &Budget) -> Result<String, VerifyError> {
    let om = Om::Two;
    let sys = dkp_system(design, om);
    let d = &sys.jac_det;
    let g = om2_reduced_det(d).ok_or_else(|| inv("D is not q1 Ghat(z, q1, u, s) modulo N (the reduction failed)"))?;
    let mirror = om2_mirror_flips_sign(d);
    let w = field(v, "wall")?;
    if field(w, "kind")?.as_str() != Some("graph") {
        return Err(mal("OM2 walls are of kind \"graph\""));
    }
    let wall = GraphWall { delta: wall_rat(field(w, "delta")?, "delta")?, knots: read_knots(w, "[t, sigma]")?, max_depth: read_max_depth(w)? };
    let rep = check_graph_wall(&g, &wall, budget).map_err(within("wall"))?;
    let poses = separated_poses(v, design, om, &sys, rho)?;
    let [inside, outside] = &poses;
    let b = wall.height_bound();
    if inside.hi[0] >= Rational::from(-&b) {
        return Err(inv(format!("inside box: not proven below the wall (z < -{b})")));
    }
    if outside.lo[0] <= b {
        return Err(inv(format!("outside box: not proven above the wall (z > {b})")));
    }
    Ok(format!(
        "{} (D = q1 Ghat(z, q1, |q|^2, Im (q2 + i q3)^3) mod N, so the equator q1 = 0 is singular; graph wall through the three singular half-circles{}: {} knots, {} cells ({} corner cells), D <= 0 on the wall){}",
        separation_claim(om, design, rho, &poses),
        if rep.through_circles { "" } else { " (NOT through them)" },
        wall.knots.len(),
        rep.cells,
        rep.corner_cells,
        if mirror { "; mirror (z, q2, q3) -> (-z, q2, -q3) maps D to -D: with the mirror images, at least 4 components of det A != 0 in OM2" } else { "" }
    ) + &budget.used_text())
}
