//! Independent checker of the aspects certificates. This file: shared machinery (work budget,
//! trees, leaf kinds, typed reading) and schema `rps3/aspects/1`; [`cube`]: schema
//! `rps3/aspects/2` in cube charts; [`triple`]: its blow-ups at OM2's triple points.
//!
//! Schema 1: an: an UPPER bound on the number of
//! connected components of {det A != 0} of an operation mode (see docs/workspace.md, "Aspects").
//! Schema `rps3/aspects/2` (the paper's chart in cube charts, with C/A/B leaves on D itself) is
//! checked by [`verify_cube_report`], further down; this header describes schema 1.
//!
//! Space. `"pose"`: the pose space of the mode, R (z, unbounded) times the rotations
//! (quaternions q ~ -q, a projective plane); `"chart"`: the paper's chart, R times the open
//! hemisphere (chart coordinate > 0). Coordinates: the stereographic chart of the quaternion
//! sphere from the pole w = -1 (w the chart coordinate, (qa, qb) the two projection unknowns):
//! (qa, qb, w) = (2A, 2B, 1 - m) / (1 + m), m = A^2 + B^2, so the closed hemisphere w >= 0 is the
//! closed disk m <= 1 and E(z, A, B) = D (1 + m)^dq is a polynomial with the sign of D.
//! Three sub-charts ("trees") cover z: the slab |z| <= 8 in (z, A, B), and the tails z = +-1/tau,
//! tau in (0, 1/8], with T(tau, A, B) = tau^3 E(+-1/tau, A, B) (deg_z E = 3, checked).
//!
//! A tree is an adaptive subdivision of its root box; every leaf is
//! - `O`: misses the closed disk m <= 1 (pose) / the open disk (chart): nothing to cover;
//! - `P` / `N`: f > 0 / f < 0 on the whole box: one piece (the box, convex). Proven by the
//!   Taylor enclosure at the box centre ([`Dense`]: f re-expanded at the centre; the natural and
//!   centred forms of the expanded degree-21 E overestimate by factors 10-100 on boxes of width
//!   1/16), or by a certified partial derivative along an axis and the sign on both end faces
//!   (recursively), or by bisection (depth 4);
//! - `m k e`: the box enlarged e times its width on both sides along axis k (tails: clipped at
//!   tau >= 0) has df/dx_k of one sign d, f of sign d on the whole high face and -d on the whole
//!   low face: then {f > 0} and {f < 0} in the enlarged box are each connected (every point
//!   moves along x_k, keeping its sign, to the face of its sign): two pieces;
//! - `C` (slab only, strictly inside |z| < 8, m < 1): f has no local extremum with f != 0 in the
//!   box: on every cell of a bisection some partial derivative excludes 0 or the Hessian is
//!   certified indefinite;
//! - `A` (slab only, box containing the origin, strictly inside): the same for the apex, in the
//!   directional blow-up x_j = r, x_i = s_i r (|s_i| <= 1): grad E = r^2 G(r, s), Hess E =
//!   r H(r, s), and on every cell G has a component excluding 0 or H is indefinite.
//! Pieces of one sign are joined when a point of both (both closed boxes) has that sign
//! (`pose`: also a point x with m > 1 and its antipode (z, -A, -B)/m, the same pose, q -> -q);
//! the checker finds these points itself (face samples), the certificate carries only the trees.
//!
//! Why it bounds the number of components from above: every piece is a connected subset of
//! {D != 0}, so each class of joined pieces lies in one component. Every component meets a piece:
//! otherwise it lies (its representatives with w >= 0) in the union of C and A leaves, which lie
//! strictly inside the slab and the open disk, so it is a bounded open set with f = 0 on its
//! boundary and |f| takes its maximum inside, at a critical point with a semidefinite Hessian,
//! which the C and A checks exclude. So components <= classes.
//!
//! What the checker takes from the file: the trees (every leaf is checked), g, h and om (read
//! strictly; every polynomial is rebuilt from them) and the claim (compared with the classes it
//! computes). `classes` and `coordinates` are descriptive but checked too (the classes
//! computed, the schema's text); any other field is refused (the typed form of
//! `crate::cert::aspects` denies unknown fields). Names of poses are
//! neither read nor printed.
//!
//! Bounded checking (see the limits below [`LOCAL_CELLS`]): at most [`MAX_LEAVES`] leaves are
//! parsed, each leaf check may spend [`MAX_LEAF_WORK`] work units and all of them
//! [`MAX_WORK`]; schema 1's joins fall back to exact arithmetic at most [`MAX_EXACT_POINTS`]
//! times. Past a limit the file is refused as malformed, naming the limit. All arithmetic of
//! the checks is f64 with proven error bounds ([`Poly3::shift`], [`Poly3::range`],
//! [`Poly3::range_at`], [`Poly3::value_at`]) or outward-rounded intervals ([`F64I`]).

pub mod cube;
pub mod triple;
pub use cube::*;
pub use triple::*;

use super::VerifyError;
use crate::interval::{CompiledPoly, CompiledWithGradient, Interval, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;
use crate::cert::aspects::{AspectsCertificate, Space};
/// The f64 polynomials with a priori rounding-error bounds that schema 2's leaf checks run on
/// live with the other rounding models in `interval` (re-exported for the producer and tests).
pub use crate::interval::poly3::{add_work, work_spent, Poly3, SparsePoly3, MAX_POLY3_LEN_SUM, MAX_POLY3_TERMS};

pub const SCHEMA: &str = crate::cert::aspects::ASPECTS_SCHEMA_V1;
/// Half height of the slab chart: |z| <= 8 (a power of two: every tree coordinate is dyadic).
pub const Z_SLAB: f64 = 8.0;
/// Largest accepted tree (characters), subdivision depth and local-check depth.
pub const MAX_TREE: usize = 4_000_000;
const MAX_DEPTH: usize = 40;
const FACE_DEPTH: u32 = 6;
const SIGN_DEPTH: u32 = 4;
const LOCAL_DEPTH: u32 = 8;
/// Most cells one C or A check may bisect into.
const LOCAL_CELLS: usize = 4000;

// ---- Bounded checking: limits and the work budget ----
//
// Every file is decided (accepted or refused) in bounded time and memory: the trees are parsed
// only up to MAX_LEAVES leaves in all, and the leaf checks are charged for their arithmetic in
// *work units*, one unit per coefficient update of a Taylor shift (the inner step of
// [`Poly3::shift`] / [`Dense::shift`]) or per coefficient read by a range, face or point
// bound. One leaf may use MAX_LEAF_WORK units, all leaves together MAX_WORK. When a limit
// runs out the certificate is refused as malformed (exit 2), with the limit named; the checks
// themselves are unchanged (a limit never turns a failed check into a pass). The limits are
// a few times what the committed chart certificates need (docs/trust.md, "Limits").

/// Most join points of a schema-1 cover whose sign the f64 enclosure leaves open and exact
/// rational arithmetic decides (each costs up to a millisecond; the small covers of the tests
/// need a few).
pub const MAX_EXACT_POINTS: usize = 20_000;
/// Largest number of leaves in all trees of one certificate (the committed chart certificates
/// have 22 402 (OM1) and 28 912 (OM2)).
pub const MAX_LEAVES: usize = 120_000;
/// Largest work (units above) of one leaf check (the largest committed leaf, an OM1 leaf,
/// uses 147 M units, about 3/8 of it).
pub const MAX_LEAF_WORK: u64 = 400_000_000;
/// Largest work of all leaf checks of one certificate (the committed OM1 certificate uses
/// 2.93 G units, about half of it, OM2 1.03 G; 1 G units take about 1 s on the 2-core box).
pub const MAX_WORK: u64 = 6_000_000_000;

thread_local! {
    /// The value of the thread's work count (`interval::poly3::work_spent`) at which the
    /// current leaf check must stop (u64::MAX: no limit, as for the producer's trial checks).
    static WORK_LIMIT: std::cell::Cell<u64> = const { std::cell::Cell::new(u64::MAX) };
}

/// Whether the current leaf check has used up its allowance: the recursive proofs then fail at
/// once, and the caller reports the limit rather than a failed check.
fn work_exhausted() -> bool {
    WORK_LIMIT.with(|l| work_spent() > l.get())
}

/// Runs `f` with at most `allowance` work units on this thread: (its result, the work it used,
/// whether the allowance ran out).
fn with_allowance<T>(allowance: u64, f: impl FnOnce() -> T) -> (T, u64, bool) {
    let start = work_spent();
    let old = WORK_LIMIT.with(|l| l.replace(start.saturating_add(allowance)));
    let r = f();
    let used = work_spent() - start;
    let out = work_exhausted();
    WORK_LIMIT.with(|l| l.set(old));
    (r, used, out)
}

/// The shared work budget of one certificate's leaf checks (all threads).
pub struct WorkBudget {
    /// The limits: per leaf check and in all (MAX_LEAF_WORK and MAX_WORK unless a test asks
    /// for less).
    pub max_leaf: u64,
    pub max_all: u64,
    used: std::sync::atomic::AtomicU64,
    /// The most one leaf check used.
    most: std::sync::atomic::AtomicU64,
}

impl Default for WorkBudget {
    fn default() -> Self {
        WorkBudget::new(MAX_LEAF_WORK, MAX_WORK)
    }
}

/// Why a leaf was not accepted: its check failed (the certificate is invalid), or a limit ran
/// out first (malformed: the file asks for more work than the checker gives).
#[derive(Clone, Debug, PartialEq)]
pub enum LeafError {
    Failed(String),
    Limit(String),
}

impl From<LeafError> for VerifyError {
    fn from(e: LeafError) -> VerifyError {
        match e {
            LeafError::Failed(m) => VerifyError::Invalid(m),
            LeafError::Limit(m) => VerifyError::Malformed(m),
        }
    }
}

impl From<String> for LeafError {
    fn from(m: String) -> LeafError {
        LeafError::Failed(m)
    }
}

impl std::fmt::Display for LeafError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LeafError::Failed(m) | LeafError::Limit(m) => f.write_str(m),
        }
    }
}

impl WorkBudget {
    pub fn new(max_leaf: u64, max_all: u64) -> WorkBudget {
        WorkBudget { max_leaf, max_all, used: std::sync::atomic::AtomicU64::new(0), most: std::sync::atomic::AtomicU64::new(0) }
    }

    /// Runs one leaf check `f` within MAX_LEAF_WORK and what is left of MAX_WORK (with several
    /// threads the total may pass MAX_WORK by at most one leaf's allowance per thread).
    pub fn run<T>(&self, what: impl Fn() -> String, f: impl FnOnce() -> Result<T, String>) -> Result<T, LeafError> {
        use std::sync::atomic::Ordering::Relaxed;
        let used = self.used.load(Relaxed);
        let global = format!("work above the limit of {} units for all leaf checks (MAX_WORK)", self.max_all);
        if used >= self.max_all {
            return Err(LeafError::Limit(format!("{}: {global}", what())));
        }
        let allowance = self.max_leaf.min(self.max_all - used);
        let (r, spent, out) = with_allowance(allowance, f);
        self.used.fetch_add(spent, Relaxed);
        self.most.fetch_max(spent, Relaxed);
        match r {
            // A check that passed is a proof whatever it cost.
            Ok(x) => Ok(x),
            Err(_) if out && allowance < self.max_leaf => Err(LeafError::Limit(format!("{}: {global}", what()))),
            Err(_) if out => Err(LeafError::Limit(format!("{}: work above the limit of {} units for one leaf check (MAX_LEAF_WORK)", what(), self.max_leaf))),
            Err(m) => Err(LeafError::Failed(format!("{}: {m}", what()))),
        }
    }
    /// Work units used so far, in all and by the most expensive leaf.
    pub fn used(&self) -> (u64, u64) {
        use std::sync::atomic::Ordering::Relaxed;
        (self.used.load(Relaxed), self.most.load(Relaxed))
    }
}

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// Indices of (z, qa, qb) and of the chart coordinate w in the unknowns of `om`.
fn proj_indices(om: Om) -> ([usize; 3], usize) {
    match om {
        Om::One => ([0, 1, 2], 3),
        Om::Two => ([0, 2, 3], 1),
    }
}

/// E(z, A, B) = D(z, 2A/(1+m), 2B/(1+m), w = (1-m)/(1+m)) (1+m)^dq, dq the largest total degree of
/// D in the quaternion unknowns: a polynomial with the sign of D in the stereographic chart.
pub fn stereographic(d: &MPoly, om: Om) -> MPoly {
    let (idx, wi) = proj_indices(om);
    let n = 3;
    let (av, bv) = (MPoly::var(n, 1), MPoly::var(n, 2));
    let m = &(&av * &av) + &(&bv * &bv);
    let one = MPoly::one(n);
    let (minus, plus) = (&one - &m, &one + &m);
    let dq = d.terms().map(|(e, _)| e[idx[1]] + e[idx[2]] + e[wi]).max().unwrap_or(0);
    let mut out = MPoly::zero(n);
    for (e, c) in d.terms() {
        let (i, j, k, l) = (e[idx[0]], e[idx[1]], e[idx[2]], e[wi]);
        let mut coef = c.clone();
        for _ in 0..j + k {
            coef *= 2u32;
        }
        let mono = MPoly::monomial(vec![i, j, k], coef);
        out += &(&(&mono * &minus.pow(l)) * &plus.pow(dq - j - k - l));
    }
    out
}

/// T(tau, A, B) = tau^dz E(sign / tau, A, B), dz = deg_z E: the tail chart z = sign / tau.
pub fn tail(e: &MPoly, sign: i32) -> MPoly {
    let dz = e.degree_in(0).unwrap_or(0);
    let mut out = MPoly::zero(3);
    for (ex, c) in e.terms() {
        let c = if sign < 0 && ex[0] % 2 == 1 { Rational::from(-c) } else { c.clone() };
        out.add_term(vec![dz - ex[0], ex[1], ex[2]], c);
    }
    out
}

/// p(x) with x_j = r, x_i = s_i r, divided by r^d0 (None if p has a term of degree < d0); the
/// variables of the result are (r, s_a, s_b), a < b the two other indices.
pub fn blow_up(p: &MPoly, j: usize, d0: u32) -> Option<MPoly> {
    let others: Vec<usize> = (0..3).filter(|&i| i != j).collect();
    let mut out = MPoly::zero(3);
    for (ex, c) in p.terms() {
        let deg: u32 = ex.iter().sum();
        if deg < d0 {
            return None;
        }
        out.add_term(vec![deg - d0, ex[others[0]], ex[others[1]]], c.clone());
    }
    Some(out)
}

/// A polynomial with what the leaf checks need: itself, its first partials (with their
/// gradients, for centred forms) and its second partials.
pub struct Compiled {
    pub f: CompiledWithGradient<F64I>,
    pub d1: Vec<CompiledWithGradient<F64I>>,
    pub d2: Vec<Vec<CompiledPoly<F64I>>>,
    pub poly: MPoly,
}

impl Compiled {
    pub fn new(p: &MPoly) -> Compiled {
        let d1p: Vec<MPoly> = (0..3).map(|k| p.derivative(k)).collect();
        Compiled {
            f: CompiledWithGradient::new(p, &()),
            d1: d1p.iter().map(|q| CompiledWithGradient::new(q, &())).collect(),
            d2: d1p.iter().map(|q| (0..3).map(|k| CompiledPoly::new(&q.derivative(k), &())).collect()).collect(),
            poly: p.clone(),
        }
    }
}

fn ibox(lo: &[f64; 3], hi: &[f64; 3]) -> [F64I; 3] {
    std::array::from_fn(|k| F64I::new(lo[k], hi[k]))
}

fn sign_of(v: F64I) -> Option<i8> {
    v.certified_sign()
}

/// Exact-centre Taylor enclosures of a 3-variate polynomial: p(c + h) is re-expanded at the box
/// centre c (dense Taylor shift in outward-rounded f64 intervals from the exact coefficients), and
/// its range over h in [-r, r]^3 bounded term by term. Unlike the natural or centred forms of the
/// expanded E (degree 21, large cancelling coefficients), this has no cancellation blow-up: the
/// low-order coefficients, values of derivatives at one point, dominate on small boxes.
pub struct Dense {
    n: [usize; 3],
    coef: Vec<F64I>,
}

impl Dense {
    pub fn new(p: &MPoly) -> Dense {
        let n: [usize; 3] = std::array::from_fn(|k| p.degree_in(k).unwrap_or(0) as usize + 1);
        let mut coef = vec![F64I::ZERO; n[0] * n[1] * n[2]];
        for (e, c) in p.terms() {
            let i = (e[0] as usize * n[1] + e[1] as usize) * n[2] + e[2] as usize;
            coef[i] = coef[i].add(F64I::from_rational(c));
        }
        Dense { n, coef }
    }
    fn at(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.n[1] + j) * self.n[2] + k
    }
    /// Coefficients of p(c + h) in h.
    pub fn shift(&self, c: &[f64; 3]) -> Vec<F64I> {
        let mut a = self.coef.clone();
        let n = self.n;
        let mut line = vec![F64I::ZERO; n[0].max(n[1]).max(n[2])];
        for ax in 0..3 {
            if c[ax] == 0.0 {
                continue;
            }
            let cv = F64I::point(c[ax]);
            let (o1, o2) = ((ax + 1) % 3, (ax + 2) % 3);
            for u in 0..n[o1] {
                for v in 0..n[o2] {
                    let idx = |t: usize| {
                        let mut ijk = [0usize; 3];
                        ijk[ax] = t;
                        ijk[o1] = u;
                        ijk[o2] = v;
                        self.at(ijk[0], ijk[1], ijk[2])
                    };
                    let mut len = 0usize;
                    for t in 0..n[ax] {
                        line[t] = a[idx(t)];
                        if line[t] != F64I::ZERO {
                            len = t + 1;
                        }
                    }
                    if len <= 1 {
                        continue;
                    }
                    add_work((len * (len - 1) / 2) as u64);
                    for i in 0..len.saturating_sub(1) {
                        for j in (i..len - 1).rev() {
                            line[j] = line[j].add(cv.mul(line[j + 1]));
                        }
                    }
                    for t in 0..len {
                        a[idx(t)] = line[t];
                    }
                }
            }
        }
        a
    }
    /// Range of sum_alpha s_alpha d^beta h^alpha over h in [-r, r]^3, where d^beta is the partial
    /// derivative of multi-order `der` (applied to the shifted polynomial, evaluated at h).
    pub fn range(&self, s: &[F64I], r: &[f64; 3], der: [usize; 3]) -> F64I {
        let n = self.n;
        add_work(s.len() as u64);
        let pw: Vec<Vec<F64I>> = (0..3)
            .map(|k| {
                (0..n[k])
                    .map(|t| {
                        if t == 0 {
                            F64I::ONE
                        } else if r[k] == 0.0 {
                            F64I::ZERO
                        } else {
                            F64I::new(-r[k], r[k]).powi(t as u32)
                        }
                    })
                    .collect()
            })
            .collect();
        let fall = |a: usize, d: usize| -> f64 { (0..d).map(|t| (a - t) as f64).product() };
        let mut acc = F64I::ZERO;
        for i in der[0]..n[0] {
            for j in der[1]..n[1] {
                for k in der[2]..n[2] {
                    let c = s[self.at(i, j, k)];
                    if c == F64I::ZERO {
                        continue;
                    }
                    let m = fall(i, der[0]) * fall(j, der[1]) * fall(k, der[2]);
                    let t = c.mul(F64I::point(m)).mul(pw[0][i - der[0]]).mul(pw[1][j - der[1]]).mul(pw[2][k - der[2]]);
                    acc = acc.add(t);
                }
            }
        }
        acc
    }
    /// Centre (exact dyadic midpoint) and radii (rounded up) of a box.
    pub fn centre_radius(lo: &[f64; 3], hi: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        let r: [f64; 3] = std::array::from_fn(|k| F64I::point(c[k]).sub(F64I::point(lo[k])).hi.max(F64I::point(hi[k]).sub(F64I::point(c[k])).hi));
        (c, r)
    }
    pub fn value(&self, lo: &[f64; 3], hi: &[f64; 3]) -> F64I {
        let (c, r) = Dense::centre_radius(lo, hi);
        self.range(&self.shift(&c), &r, [0, 0, 0])
    }
    pub fn deriv(&self, k: usize, lo: &[f64; 3], hi: &[f64; 3]) -> F64I {
        let (c, r) = Dense::centre_radius(lo, hi);
        let mut d = [0usize; 3];
        d[k] = 1;
        self.range(&self.shift(&c), &r, d)
    }
}

/// Whether p has sign `want` on the whole (possibly flat) box: the Taylor enclosure, or p
/// monotone along an axis (certified partial derivative) and of sign `want` on both end faces (p
/// lies between its face values on every segment along that axis), or both halves of a bisection
/// (depth-limited).
pub fn sign_proof(c: &Dense, lo: [f64; 3], hi: [f64; 3], want: i8, depth: u32) -> bool {
    let (cc, r) = Dense::centre_radius(&lo, &hi);
    let sh = c.shift(&cc);
    if sign_of(c.range(&sh, &r, [0, 0, 0])) == Some(want) {
        return true;
    }
    if depth == 0 || work_exhausted() {
        return false;
    }
    for k in 0..3 {
        let mut d = [0usize; 3];
        d[k] = 1;
        if hi[k] > lo[k] && sign_of(c.range(&sh, &r, d)).is_some() {
            let (mut hl, mut lh) = (lo, hi);
            hl[k] = hi[k];
            lh[k] = lo[k];
            return sign_proof(c, lo, lh, want, depth - 1) && sign_proof(c, hl, hi, want, depth - 1);
        }
    }
    let k = (0..3).max_by(|&a, &b| (hi[a] - lo[a]).partial_cmp(&(hi[b] - lo[b])).unwrap_or(std::cmp::Ordering::Equal)).unwrap_or(0);
    let mid = 0.5 * (lo[k] + hi[k]);
    if !(mid > lo[k] && mid < hi[k]) {
        return false;
    }
    let (mut h1, mut l2) = (hi, lo);
    h1[k] = mid;
    l2[k] = mid;
    sign_proof(c, lo, h1, want, depth - 1) && sign_proof(c, l2, hi, want, depth - 1)
}

/// The monotone test: Some(d) when dp/dx_k has sign d on the box and p has sign d on the whole
/// high face and -d on the whole low face.
pub fn dense_monotone_sign(c: &Dense, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    let d = sign_of(c.deriv(k, lo, hi))?;
    let (mut hl, mut lh) = (*lo, *hi);
    hl[k] = hi[k];
    lh[k] = lo[k];
    if sign_proof(c, hl, *hi, d, FACE_DEPTH) && sign_proof(c, *lo, lh, -d, FACE_DEPTH) {
        Some(d)
    } else {
        None
    }
}

/// Interval bounds of m = A^2 + B^2 over the box.
fn m_range(lo: &[f64; 3], hi: &[f64; 3]) -> F64I {
    F64I::new(lo[1], hi[1]).sqr().add(F64I::new(lo[2], hi[2]).sqr())
}

/// The enlarged box of a monotone leaf: e widths on both sides along k (tails: tau >= 0).
pub fn enlarged(lo: &[f64; 3], hi: &[f64; 3], k: usize, e: u32, tail_chart: bool) -> ([f64; 3], [f64; 3]) {
    let (mut l, mut h) = (*lo, *hi);
    let w = hi[k] - lo[k];
    l[k] = lo[k] - e as f64 * w;
    h[k] = hi[k] + e as f64 * w;
    if tail_chart && k == 0 && l[0] < 0.0 {
        l[0] = 0.0;
    }
    (l, h)
}

/// Indefinite on the whole interval matrix: neither negative nor positive semidefinite.
fn hessian_indefinite(h: &[[F64I; 3]; 3]) -> bool {
    let minors: Vec<F64I> = [(0, 1), (0, 2), (1, 2)].iter().map(|&(i, j)| h[i][i].mul(h[j][j]).sub(h[i][j].mul(h[j][i]))).collect();
    let cof = |i: usize, j: usize| {
        let (i1, i2, j1, j2) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
        h[i1][j1].mul(h[i2][j2]).sub(h[i1][j2].mul(h[i2][j1]))
    };
    let det = h[0][0].mul(cof(0, 0)).add(h[0][1].mul(cof(0, 1))).add(h[0][2].mul(cof(0, 2)));
    let neg_minor = minors.iter().any(|m| m.hi < 0.0);
    let not_nsd = (0..3).any(|i| h[i][i].lo > 0.0) || neg_minor || det.lo > 0.0;
    let not_psd = (0..3).any(|i| h[i][i].hi < 0.0) || neg_minor || det.hi < 0.0;
    not_nsd && not_psd
}

/// No local extremum of a function with gradient `g` and Hessian `h` on the box: by bisection,
/// each cell has a gradient component excluding 0 or an indefinite Hessian.
fn no_extremum(g: &[CompiledWithGradient<F64I>], h: &[Vec<CompiledPoly<F64I>>], lo: [f64; 3], hi: [f64; 3], depth: u32) -> bool {
    // Work of one cell: the terms read (eval_best: natural and centred forms of each gradient
    // component, the natural form of each Hessian entry), counted as in the cube checks.
    let terms = |c: &CompiledPoly<F64I>| c.num_terms() as u64;
    let cell_work = g.iter().map(|gi| 2 * terms(&gi.f) + gi.grad.iter().map(terms).sum::<u64>()).sum::<u64>() + h.iter().flatten().map(terms).sum::<u64>();
    let mut stack = vec![(lo, hi, 0u32)];
    let mut cells = 0usize;
    while let Some((l, u, d)) = stack.pop() {
        cells += 1;
        if cells > LOCAL_CELLS || work_exhausted() {
            return false;
        }
        add_work(cell_work);
        let bx = ibox(&l, &u);
        if g.iter().any(|gi| !gi.eval_best(&bx).contains_zero()) {
            continue;
        }
        let hm: [[F64I; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| h[i][j].eval(&bx)));
        if hessian_indefinite(&hm) {
            continue;
        }
        if d >= depth {
            return false;
        }
        let mids: [f64; 3] = std::array::from_fn(|k| 0.5 * (l[k] + u[k]));
        for c in 0..8 {
            let nl: [f64; 3] = std::array::from_fn(|k| if c >> k & 1 == 0 { l[k] } else { mids[k] });
            let nu: [f64; 3] = std::array::from_fn(|k| if c >> k & 1 == 0 { mids[k] } else { u[k] });
            stack.push((nl, nu, d + 1));
        }
    }
    true
}

/// The polynomials of the apex blow-up charts: per chart j, G (3) and H (3 x 3).
pub struct ApexCharts {
    pub g: Vec<Vec<CompiledWithGradient<F64I>>>,
    pub h: Vec<Vec<Vec<CompiledPoly<F64I>>>>,
}

impl ApexCharts {
    pub fn new(e: &MPoly) -> Option<ApexCharts> {
        let mut g = Vec::new();
        let mut h = Vec::new();
        for j in 0..3 {
            let mut gj = Vec::new();
            let mut hj = Vec::new();
            for v in 0..3 {
                let dv = e.derivative(v);
                gj.push(CompiledWithGradient::new(&blow_up(&dv, j, 2)?, &()));
                let mut row = Vec::new();
                for w in 0..3 {
                    row.push(CompiledPoly::new(&blow_up(&dv.derivative(w), j, 1)?, &()));
                }
                hj.push(row);
            }
            g.push(gj);
            h.push(hj);
        }
        Some(ApexCharts { g, h })
    }
}

/// Whether a box lies strictly inside the slab and the open disk (where C and A leaves may be).
fn strictly_inside(lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    lo[0] > -Z_SLAB && hi[0] < Z_SLAB && m_range(lo, hi).hi < 1.0
}

/// The critical-free check of a `C` leaf.
pub fn check_c(c: &Compiled, lo: &[f64; 3], hi: &[f64; 3], depth: u32) -> bool {
    strictly_inside(lo, hi) && no_extremum(&c.d1, &c.d2, *lo, *hi, depth)
}

/// The apex check of an `A` leaf (box containing the origin).
pub fn check_a(ap: &ApexCharts, lo: &[f64; 3], hi: &[f64; 3], depth: u32) -> bool {
    if !strictly_inside(lo, hi) || (0..3).any(|k| !(lo[k] <= 0.0 && hi[k] >= 0.0)) {
        return false;
    }
    (0..3).all(|j| no_extremum(&ap.g[j], &ap.h[j], [lo[j], -1.0, -1.0], [hi[j], 1.0, 1.0], depth))
}

/// Leaf kinds of a tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LeafKind {
    Outside,
    Sign(i8),
    Monotone { axis: usize, enlarge: u32 },
    CriticalFree,
    Apex,
    /// Cube charts only: the blow-up at a triple point of the chart boundary.
    Triple,
    /// Cube charts only: monotone along `axis` where each end face has one sign or is itself
    /// monotone along `face_axis` (within the face, with end edges of opposite signs), so each
    /// sign set of the box is still connected (see [`cube_face_monotone`]).
    FaceMonotone { axis: usize, face_axis: usize },
}

impl LeafKind {
    pub fn code(&self) -> String {
        match self {
            LeafKind::Outside => "O".into(),
            LeafKind::Sign(1) => "P".into(),
            LeafKind::Sign(_) => "N".into(),
            LeafKind::Monotone { axis, enlarge } => format!("m{axis}{enlarge}"),
            LeafKind::CriticalFree => "C".into(),
            LeafKind::Apex => "A".into(),
            LeafKind::Triple => "B".into(),
            LeafKind::FaceMonotone { axis, face_axis } => format!("f{axis}{face_axis}"),
        }
    }
}

/// Split codes: `S` all three axes, `Z` axis 0 only, `Q` axes 1 and 2.
pub fn split_axes(code: u8) -> Option<&'static [usize]> {
    match code {
        b'S' => Some(&[0, 1, 2]),
        b'Z' => Some(&[0]),
        b'Q' => Some(&[1, 2]),
        _ => None,
    }
}

/// Split codes of cube-chart trees: those of [`split_axes`] and `U` (axis 1), `V` (axis 2).
pub fn split_axes_cube(code: u8) -> Option<&'static [usize]> {
    match code {
        b'U' => Some(&[1]),
        b'V' => Some(&[2]),
        _ => split_axes(code),
    }
}

#[derive(Clone, Debug)]
enum Node {
    Split { axes: &'static [usize], first: usize },
    Leaf(usize),
}

/// A parsed tree: nodes (children of a split are consecutive), their boxes, and the leaves.
pub struct Tree {
    nodes: Vec<(Node, [f64; 3], [f64; 3])>,
    pub leaves: Vec<([f64; 3], [f64; 3], LeafKind)>,
}

impl Tree {
    pub fn parse(code: &str, lo: [f64; 3], hi: [f64; 3]) -> Result<Tree, String> {
        Tree::parse_with(code, lo, hi, false, MAX_LEAVES)
    }

    /// A cube-chart tree (schema 2): split codes also `U` (axis 1) and `V` (axis 2), no `O`.
    pub fn parse_cube(code: &str, lo: [f64; 3], hi: [f64; 3]) -> Result<Tree, String> {
        Tree::parse_with(code, lo, hi, true, MAX_LEAVES)
    }

    /// Parses a tree of either schema with at most `max_leaves` leaves (the rest of the
    /// certificate's [`MAX_LEAVES`]): memory stays proportional to the leaves allowed.
    pub fn parse_limited(code: &str, lo: [f64; 3], hi: [f64; 3], cube: bool, max_leaves: usize) -> Result<Tree, String> {
        Tree::parse_with(code, lo, hi, cube, max_leaves)
    }

    fn parse_with(code: &str, lo: [f64; 3], hi: [f64; 3], cube: bool, max_leaves: usize) -> Result<Tree, String> {
        let splits = if cube { split_axes_cube } else { split_axes };
        if code.len() > MAX_TREE {
            return Err(format!("a tree of {} characters, above the limit of MAX_TREE = {MAX_TREE}", code.len()));
        }
        let b = code.as_bytes();
        let mut pos = 0usize;
        let mut t = Tree { nodes: vec![(Node::Leaf(0), lo, hi)], leaves: Vec::new() };
        // Breadth-first would need child counts; we parse in preorder with an explicit stack of
        // node indices to fill.
        let mut stack = vec![(0usize, 0usize)];
        while let Some((ni, depth)) = stack.pop() {
            if depth > MAX_DEPTH {
                return Err(format!("tree deeper than the limit of MAX_DEPTH = {MAX_DEPTH} levels"));
            }
            if t.leaves.len() >= max_leaves {
                return Err(format!("more leaves than the limit of MAX_LEAVES = {MAX_LEAVES} in all trees"));
            }
            let c = *b.get(pos).ok_or("tree string ends early")?;
            pos += 1;
            let (l, h) = (t.nodes[ni].1, t.nodes[ni].2);
            if let Some(axes) = splits(c) {
                let first = t.nodes.len();
                let n = 1usize << axes.len();
                for ch in 0..n {
                    let (mut cl, mut chh) = (l, h);
                    for (bit, &k) in axes.iter().enumerate() {
                        let mid = 0.5 * (l[k] + h[k]);
                        if ch >> bit & 1 == 0 {
                            chh[k] = mid;
                        } else {
                            cl[k] = mid;
                        }
                    }
                    t.nodes.push((Node::Leaf(usize::MAX), cl, chh));
                }
                t.nodes[ni].0 = Node::Split { axes, first };
                for ch in (0..n).rev() {
                    stack.push((first + ch, depth + 1));
                }
                continue;
            }
            let kind = match c {
                b'O' if !cube => LeafKind::Outside,
                b'P' => LeafKind::Sign(1),
                b'N' => LeafKind::Sign(-1),
                b'C' => LeafKind::CriticalFree,
                b'A' => LeafKind::Apex,
                b'B' if cube => LeafKind::Triple,
                b'm' => {
                    let ax = *b.get(pos).ok_or("tree string ends early")?;
                    let en = *b.get(pos + 1).ok_or("tree string ends early")?;
                    pos += 2;
                    if !(b'0'..=b'2').contains(&ax) || !(b'0'..=b'9').contains(&en) {
                        return Err(format!("bad monotone leaf code at {pos}"));
                    }
                    LeafKind::Monotone { axis: (ax - b'0') as usize, enlarge: (en - b'0') as u32 }
                }
                b'f' if cube => {
                    let ax = *b.get(pos).ok_or("tree string ends early")?;
                    let fa = *b.get(pos + 1).ok_or("tree string ends early")?;
                    pos += 2;
                    if !(b'0'..=b'2').contains(&ax) || !(b'0'..=b'2').contains(&fa) || ax == fa {
                        return Err(format!("bad face-monotone leaf code at {pos}"));
                    }
                    LeafKind::FaceMonotone { axis: (ax - b'0') as usize, face_axis: (fa - b'0') as usize }
                }
                _ => return Err(format!("unknown tree code {:?} at {}", c as char, pos - 1)),
            };
            t.nodes[ni].0 = Node::Leaf(t.leaves.len());
            t.leaves.push((l, h, kind));
        }
        if pos != b.len() {
            return Err("trailing characters after the tree".into());
        }
        Ok(t)
    }

    /// The leaf whose closed box holds p (ties on a split plane go to the side `pref` says).
    pub fn locate(&self, p: &[f64; 3], pref: &[i8; 3]) -> Option<usize> {
        let (_, lo, hi) = &self.nodes[0];
        if (0..3).any(|k| !(p[k] >= lo[k] && p[k] <= hi[k])) {
            return None;
        }
        let mut ni = 0usize;
        loop {
            match &self.nodes[ni].0 {
                Node::Leaf(id) => return Some(*id),
                Node::Split { axes, first } => {
                    let (l, h) = (self.nodes[ni].1, self.nodes[ni].2);
                    let mut ch = 0usize;
                    for (bit, &k) in axes.iter().enumerate() {
                        let mid = 0.5 * (l[k] + h[k]);
                        if p[k] > mid || (p[k] == mid && pref[k] > 0) {
                            ch |= 1 << bit;
                        }
                    }
                    ni = first + ch;
                }
            }
        }
    }
}

/// The three sub-charts: 0 = slab (z, A, B), 1 = tail z = +1/tau, 2 = tail z = -1/tau.
pub fn chart_root(chart: usize) -> ([f64; 3], [f64; 3]) {
    if chart == 0 {
        ([-Z_SLAB, -1.0, -1.0], [Z_SLAB, 1.0, 1.0])
    } else {
        ([0.0, -1.0, -1.0], [1.0 / Z_SLAB, 1.0, 1.0])
    }
}

/// The polynomials of the three sub-charts for a mode (unit design or any design).
pub struct ChartPolys {
    pub e: MPoly,
    /// Per sub-chart: the dense Taylor evaluator of E (slab) or T (tails).
    pub dense: Vec<Dense>,
    pub charts: Vec<Compiled>,
    pub apex: Option<ApexCharts>,
}

impl ChartPolys {
    pub fn new(design: &Design, om: Om) -> Result<ChartPolys, String> {
        let d = dkp_system(design, om).jac_det;
        let e = stereographic(&d, om);
        if e.degree_in(0) != Some(3) {
            return Err("deg_z E is not 3".into());
        }
        let charts = vec![Compiled::new(&e), Compiled::new(&tail(&e, 1)), Compiled::new(&tail(&e, -1))];
        let apex = ApexCharts::new(&e);
        let dense = vec![Dense::new(&e), Dense::new(&tail(&e, 1)), Dense::new(&tail(&e, -1))];
        Ok(ChartPolys { e, dense, charts, apex })
    }
}

/// Checks one leaf; Err with the reason.
pub fn check_leaf(cp: &ChartPolys, chart: usize, lo: &[f64; 3], hi: &[f64; 3], kind: LeafKind, chart_space: bool) -> Result<(), String> {
    let c = &cp.charts[chart];
    let m = m_range(lo, hi);
    match kind {
        LeafKind::Triple => return Err("no B leaves in schema 1".into()),
        LeafKind::FaceMonotone { .. } => return Err("no f leaves in schema 1".into()),
        LeafKind::Outside => {
            let ok = if chart_space { m.lo >= 1.0 } else { m.lo > 1.0 };
            if !ok {
                return Err("an O leaf meets the disk".into());
            }
        }
        LeafKind::Sign(s) => {
            if !sign_proof(&cp.dense[chart], *lo, *hi, s, SIGN_DEPTH) {
                return Err("sign not proven on a P/N leaf".into());
            }
        }
        LeafKind::Monotone { axis, enlarge } => {
            if enlarge > 3 {
                return Err("enlargement > 3".into());
            }
            let (l, h) = enlarged(lo, hi, axis, enlarge, chart > 0);
            if chart_space && axis > 0 && m_range(&l, &h).hi >= 1.0 {
                return Err("chart space: a monotone leaf along A or B must lie in the open disk".into());
            }
            if dense_monotone_sign(&cp.dense[chart], &l, &h, axis).is_none() {
                return Err("monotone test fails".into());
            }
        }
        LeafKind::CriticalFree => {
            if chart != 0 || !check_c(c, lo, hi, LOCAL_DEPTH) {
                return Err("critical-free check fails".into());
            }
        }
        LeafKind::Apex => {
            let ap = cp.apex.as_ref().ok_or("E has terms of degree < 3: no apex blow-up")?;
            if chart != 0 || !check_a(ap, lo, hi, LOCAL_DEPTH + 2) {
                return Err("apex check fails".into());
            }
        }
    }
    Ok(())
}

fn find(p: &mut [usize], mut x: usize) -> usize {
    while p[x] != x {
        p[x] = p[p[x]];
        x = p[x];
    }
    x
}

/// Certified sign of f at an exact point (f64 point interval, exact rational fallback).
/// `exact` counts the exact evaluations (the slow path, bounded by [`MAX_EXACT_POINTS`]).
fn point_sign(c: &Compiled, p: &[Rational; 3], exact: &mut usize) -> Option<i8> {
    let bx: [F64I; 3] = std::array::from_fn(|k| F64I::from_rational(&p[k]));
    if let Some(s) = sign_of(c.f.eval(&bx)) {
        return Some(s);
    }
    *exact += 1;
    if *exact > MAX_EXACT_POINTS {
        return None;
    }
    let v = c.poly.eval(p);
    match v.cmp0() {
        std::cmp::Ordering::Greater => Some(1),
        std::cmp::Ordering::Less => Some(-1),
        std::cmp::Ordering::Equal => None,
    }
}

fn in_box(p: &[Rational; 3], lo: &[f64; 3], hi: &[f64; 3]) -> bool {
    (0..3).all(|k| {
        let (l, h) = (Rational::from_f64(lo[k]), Rational::from_f64(hi[k]));
        matches!((l, h), (Some(l), Some(h)) if p[k] >= l && p[k] <= h)
    })
}

fn rat(x: f64) -> Rational {
    Rational::from_f64(x).unwrap_or_default()
}

/// One class of joined pieces (the certificate's row type).
pub use crate::cert::aspects::ChartClass as ClassInfo;

/// What the cover proves.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CoverReport {
    pub leaves: [usize; 3],
    pub pieces: usize,
    pub joins: usize,
    pub classes: Vec<ClassInfo>,
    /// Leaves per kind: O, P/N, monotone, C, A.
    pub kinds: [usize; 5],
    /// Work units of the leaf checks: in all, and of the most expensive leaf (0 when the leaves
    /// were not checked here).
    #[serde(skip)]
    pub work: [u64; 2],
}

/// (z, A, B) of a sub-chart point.
pub fn to_zab(chart: usize, p: &[f64; 3]) -> [f64; 3] {
    match chart {
        0 => *p,
        1 => [1.0 / p[0], p[1], p[2]],
        _ => [-1.0 / p[0], p[1], p[2]],
    }
}

/// Checks all leaves of the three trees (within the work limits) and computes the classes.
pub fn check_cover(cp: &ChartPolys, trees: &[Tree; 3], chart_space: bool) -> Result<CoverReport, LeafError> {
    check_cover_within(cp, trees, chart_space, &WorkBudget::default())
}

/// [`check_cover`] within the limits of `budget`.
pub fn check_cover_within(cp: &ChartPolys, trees: &[Tree; 3], chart_space: bool, budget: &WorkBudget) -> Result<CoverReport, LeafError> {
    for (ch, t) in trees.iter().enumerate() {
        for (i, (lo, hi, kind)) in t.leaves.iter().enumerate() {
            budget.run(|| format!("tree {ch} leaf {i} [{lo:?}, {hi:?}]"), || check_leaf(cp, ch, lo, hi, *kind, chart_space))?;
        }
    }
    let mut rep = join_pieces(cp, trees, chart_space)?;
    let (all, most) = budget.used();
    rep.work = [all, most];
    Ok(rep)
}

/// The classes of joined pieces of the leaves *as claimed* (the leaf checks are
/// [`check_cover`]'s first step): pieces per leaf kind, joined through face samples (and
/// antipodes in the pose space) where E has the pieces' sign.
pub fn join_pieces(cp: &ChartPolys, trees: &[Tree; 3], chart_space: bool) -> Result<CoverReport, LeafError> {
    let mut exact = 0usize;
    let rep = join_pieces_counted(cp, trees, chart_space, &mut exact)?;
    if exact > MAX_EXACT_POINTS {
        return Err(LeafError::Limit(format!("more than {MAX_EXACT_POINTS} join points whose sign needs exact arithmetic (MAX_EXACT_POINTS)")));
    }
    Ok(rep)
}

fn join_pieces_counted(cp: &ChartPolys, trees: &[Tree; 3], chart_space: bool, exact: &mut usize) -> Result<CoverReport, String> {
    let mut kinds = [0usize; 5];
    // Pieces: per (chart, leaf) its piece ids for sign -1 and +1.
    let mut piece_of: Vec<Vec<[Option<usize>; 2]>> = Vec::new();
    let mut npieces = 0usize;
    let mut piece_sample: Vec<(usize, [f64; 3], i8)> = Vec::new();
    for (ch, t) in trees.iter().enumerate() {
        let mut v = Vec::with_capacity(t.leaves.len());
        for (lo, hi, kind) in t.leaves.iter() {
            let centre: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
            let mut slots = [None, None];
            match kind {
                LeafKind::Outside => kinds[0] += 1,
                LeafKind::Sign(s) => {
                    kinds[1] += 1;
                    slots[(*s > 0) as usize] = Some(npieces);
                    piece_sample.push((ch, centre, *s));
                    npieces += 1;
                }
                LeafKind::Monotone { .. } => {
                    kinds[2] += 1;
                    for s in [-1i8, 1] {
                        slots[(s > 0) as usize] = Some(npieces);
                        piece_sample.push((ch, centre, s));
                        npieces += 1;
                    }
                }
                LeafKind::CriticalFree => kinds[3] += 1,
                LeafKind::Apex | LeafKind::Triple => kinds[4] += 1,
                LeafKind::FaceMonotone { .. } => return Err("no f leaves in schema 1".into()),
            }
            v.push(slots);
        }
        piece_of.push(v);
    }
    let mut parent: Vec<usize> = (0..npieces).collect();
    let mut joins = 0usize;
    let mut join = |parent: &mut Vec<usize>, a: Option<usize>, b: Option<usize>| {
        if let (Some(a), Some(b)) = (a, b) {
            let (ra, rb) = (find(parent, a), find(parent, b));
            if ra != rb {
                parent[ra] = rb;
                joins += 1;
            }
        }
    };
    let fr = [0.25, 0.5, 0.75];
    for ch in 0..3 {
        for (i, (lo, hi, _)) in trees[ch].leaves.iter().enumerate() {
            let mine = piece_of[ch][i];
            if mine == [None, None] {
                continue;
            }
            // Face samples, located in the same tree or (slab z = +-8 <-> tails tau = 1/8) across.
            for k in 0..3 {
                for side in [0usize, 1] {
                    let (a, b) = ((k + 1) % 3, (k + 2) % 3);
                    for fa in fr {
                        for fb in fr {
                            let mut p = [0.0; 3];
                            p[k] = if side == 0 { lo[k] } else { hi[k] };
                            p[a] = lo[a] + fa * (hi[a] - lo[a]);
                            p[b] = lo[b] + fb * (hi[b] - lo[b]);
                            let mut pref = [0i8; 3];
                            pref[k] = if side == 0 { -1 } else { 1 };
                            let pr: [Rational; 3] = std::array::from_fn(|j| rat(p[j]));
                            if chart_space && !(Rational::from(&pr[1] * &pr[1]) + Rational::from(&pr[2] * &pr[2]) < 1) {
                                continue;
                            }
                            // The neighbour: same tree, or the other chart across z = +-8.
                            if ch > 0 && p[0] <= 0.0 {
                                continue; // tau = 0 is not a pose
                            }
                            let tau_face = ch > 0 && k == 0 && side == 1 && p[0] == 1.0 / Z_SLAB;
                            let (och, q, opref) = if ch == 0 && k == 0 && p[0] == Z_SLAB && side == 1 {
                                (1, [1.0 / Z_SLAB, p[1], p[2]], [-1, pref[1], pref[2]])
                            } else if ch == 0 && k == 0 && p[0] == -Z_SLAB && side == 0 {
                                (2, [1.0 / Z_SLAB, p[1], p[2]], [-1, pref[1], pref[2]])
                            } else if tau_face {
                                let z = if ch == 1 { Z_SLAB } else { -Z_SLAB };
                                (0, [z, p[1], p[2]], [if ch == 1 { -1 } else { 1 }, pref[1], pref[2]])
                            } else {
                                (ch, p, pref)
                            };
                            let Some(j) = trees[och].locate(&q, &opref) else { continue };
                            if och == ch && j == i {
                                continue;
                            }
                            let theirs = piece_of[och][j];
                            if theirs == [None, None] {
                                continue;
                            }
                            let Some(s) = point_sign(&cp.charts[ch], &pr, exact) else { continue };
                            if och != ch {
                                // Same point, the other chart's polynomial: the sign must agree.
                                let qr: [Rational; 3] = std::array::from_fn(|j| rat(q[j]));
                                if point_sign(&cp.charts[och], &qr, exact) != Some(s) && *exact <= MAX_EXACT_POINTS {
                                    return Err("slab and tail polynomials disagree in sign at z = +-8".into());
                                }
                            }
                            let si = (s > 0) as usize;
                            join(&mut parent, mine[si], theirs[si]);
                        }
                    }
                }
            }
            // Antipodal joins (pose space): x with m > 1 and (z, -A/m, -B/m) are one pose.
            if !chart_space && m_range(lo, hi).hi > 1.0 {
                for fz in fr {
                    for fa in [0.0, 0.5, 1.0] {
                        for fb in [0.0, 0.5, 1.0] {
                            let p = [lo[0] + fz * (hi[0] - lo[0]), lo[1] + fa * (hi[1] - lo[1]), lo[2] + fb * (hi[2] - lo[2])];
                            let pr: [Rational; 3] = std::array::from_fn(|j| rat(p[j]));
                            let m = Rational::from(&pr[1] * &pr[1]) + Rational::from(&pr[2] * &pr[2]);
                            if m <= 1 {
                                continue;
                            }
                            let ar = [pr[0].clone(), Rational::from(-&pr[1]) / m.clone(), Rational::from(-&pr[2]) / m.clone()];
                            let af = [ar[0].to_f64(), ar[1].to_f64(), ar[2].to_f64()];
                            let Some(j) = trees[ch].locate(&af, &[0, 0, 0]) else { continue };
                            let (jl, jh, _) = &trees[ch].leaves[j];
                            if !in_box(&ar, jl, jh) {
                                continue;
                            }
                            let (Some(s1), Some(s2)) = (point_sign(&cp.charts[ch], &pr, exact), point_sign(&cp.charts[ch], &ar, exact)) else { continue };
                            if s1 != -s2 {
                                return Err("E(antipode) does not have the opposite sign: D is not odd in q".into());
                            }
                            join(&mut parent, mine[(s1 > 0) as usize], piece_of[ch][j][(s2 > 0) as usize]);
                        }
                    }
                }
            }
        }
    }
    let mut roots: std::collections::BTreeMap<usize, ClassInfo> = Default::default();
    for pid in 0..npieces {
        let r = find(&mut parent, pid);
        let (ch, c, s) = piece_sample[pid];
        let e = roots.entry(r).or_insert(ClassInfo { sign: s, pieces: 0, sample_zab: to_zab(ch, &c) });
        e.pieces += 1;
    }
    let mut classes: Vec<ClassInfo> = roots.into_values().collect();
    classes.sort_by(|a, b| b.pieces.cmp(&a.pieces));
    Ok(CoverReport { leaves: [trees[0].leaves.len(), trees[1].leaves.len(), trees[2].leaves.len()], pieces: npieces, joins, classes, kinds, work: [0, 0] })
}

fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, VerifyError> {
    v.get(k).ok_or_else(|| mal(format!("missing field \"{k}\"")))
}

/// Checks a `rps3/aspects/1` certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    if v.get("schema").and_then(|s| s.as_str()) == Some(SCHEMA2) {
        return verify_cube_report(v).map(|(text, _)| text);
    }
    let (text, _) = verify_report(v)?;
    Ok(text)
}

/// What the checker reads of an aspects certificate besides its trees: the design and mode
/// (strictly, the model is rebuilt from them) and the claim.
struct Header {
    design: Design,
    om: Om,
    at_most: usize,
}

/// Reads a certificate of `schema` into its typed form (`crate::cert::aspects`: serde refuses
/// an unknown field, so a file cannot carry a claim the checker does not look at), with its
/// design, mode and claim read strictly; `coordinates`, if present, must be the schema's text.
fn read_typed<C: serde::de::DeserializeOwned>(v: &Value, schema: &str, coordinates: &str) -> Result<(Header, AspectsCertificate<C>), VerifyError> {
    if field(v, "schema")?.as_str() != Some(schema) {
        return Err(mal(format!("schema is not {schema}")));
    }
    let design = super::input::read_design(v)?;
    let om = super::input::read_om(v, "om")?;
    let cert: AspectsCertificate<C> = super::input::typed(v, "aspects certificate")?;
    if cert.coordinates.as_deref().is_some_and(|c| c != coordinates) {
        return Err(mal("coordinates: not the text of this schema (the trees are read in the schema's coordinates)"));
    }
    let max = 2 * MAX_LEAVES as u64;
    if cert.claim.at_most > max {
        return Err(mal(format!("claim: at_most must be an integer from 0 to {max}, not {}", cert.claim.at_most)));
    }
    Ok((Header { design, om, at_most: cert.claim.at_most as usize }, cert))
}

/// Parses the trees of a certificate (`roots.len()` strings), within MAX_LEAVES in all.
fn read_trees(trees_s: &[String], roots: &[([f64; 3], [f64; 3])], cube: bool) -> Result<Vec<Tree>, VerifyError> {
    let n = roots.len();
    if trees_s.len() != n {
        return Err(mal(format!("trees: an array of {n} strings, not {}", trees_s.len())));
    }
    let mut trees = Vec::with_capacity(n);
    let mut left = MAX_LEAVES;
    for (t, (s, (lo, hi))) in trees_s.iter().zip(roots).enumerate() {
        let tree = Tree::parse_limited(s, *lo, *hi, cube, left).map_err(|m| mal(format!("tree {t}: {m}")))?;
        left -= tree.leaves.len();
        trees.push(tree);
    }
    Ok(trees)
}

/// The claim and the listed classes against what the checker found: `at_most` must be the
/// number of classes, and `classes` (if present) must list exactly the classes computed, so
/// that a reader of the file is not shown anything the checker did not establish.
fn check_claim<C: serde::Serialize>(h: &Header, listed: Option<&Vec<C>>, classes: &[C]) -> Result<(), VerifyError> {
    if classes.len() != h.at_most {
        return Err(inv(format!("the cover has {} classes of joined pieces, the claim says {}", classes.len(), h.at_most)));
    }
    if let Some(listed) = listed {
        let (listed, found) = (serde_json::to_value(listed).map_err(|e| mal(e.to_string()))?, serde_json::to_value(classes).map_err(|e| mal(e.to_string()))?);
        if !same_json(&listed, &found) {
            return Err(inv("classes: the listed classes are not those of the cover (sign, pieces, sample leaf and pose)"));
        }
    }
    Ok(())
}

/// JSON equality, numbers that are not both integers compared as f64 within 1e-9 relative
/// (the file's samples went through decimal text).
fn same_json(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => match (x.as_i64(), y.as_i64()) {
            (Some(i), Some(j)) => i == j,
            _ => match (x.as_f64(), y.as_f64()) {
                (Some(p), Some(q)) => (p - q).abs() <= 1e-9 * p.abs().max(q.abs()).max(1.0),
                _ => false,
            },
        },
        (Value::Array(x), Value::Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_json(p, q)),
        (Value::Object(x), Value::Object(y)) => x.len() == y.len() && x.iter().all(|(k, p)| y.get(k).is_some_and(|q| same_json(p, q))),
        _ => a == b,
    }
}

/// What schema 1's trees mean (the `coordinates` text of its certificates).
pub const COORDINATES1: &str = "stereographic chart (qa, qb, w) = (2A, 2B, 1 - m)/(1 + m), m = A^2 + B^2, w the chart coordinate (q4 in OM1, q1 in OM2), (qa, qb) = (q2, q3); trees: slab z in [-8, 8] x [-1, 1]^2 in (z, A, B); tails z = +1/tau and z = -1/tau, tau in [0, 1/8]";

/// Checks a certificate and returns the summary and the cover report.
pub fn verify_report(v: &Value) -> Result<(String, CoverReport), VerifyError> {
    let (h, cert) = read_typed::<ClassInfo>(v, SCHEMA, COORDINATES1)?;
    let chart_space = cert.space == Space::Chart;
    let roots: Vec<_> = (0..3).map(chart_root).collect();
    let trees: [Tree; 3] = read_trees(&cert.trees, &roots, false)?.try_into().map_err(|_| mal("three trees"))?;
    let cp = ChartPolys::new(&h.design, h.om).map_err(inv)?;
    let rep = check_cover(&cp, &trees, chart_space)?;
    check_claim(&h, cert.classes.as_ref(), &rep.classes)?;
    let text = format!(
        "aspects OM{} ({}): {{det A != 0}} in the {} has at most {} connected components ({} + {} + {} leaves, {} pieces, {} joins)",
        h.om.number(),
        super::input::design_text(&h.design),
        if chart_space { "chart (z, open hemisphere)" } else { "pose space (z in R, q ~ -q)" },
        h.at_most,
        rep.leaves[0],
        rep.leaves[1],
        rep.leaves[2],
        rep.pieces,
        rep.joins
    );
    Ok((text, rep))
}

