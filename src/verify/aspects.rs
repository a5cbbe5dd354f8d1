//! Independent checker of `rps3/aspects/1` certificates: an UPPER bound on the number of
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

use super::VerifyError;
use crate::interval::{CompiledPoly, CompiledWithGradient, Interval, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use rug::Rational;
use serde_json::Value;
use crate::cert::aspects::{AspectsCertificate, Space};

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
    /// Work units spent on this thread (never reset; differences are what count).
    static WORK: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
    /// The value of WORK at which the current leaf check must stop (u64::MAX: no limit, as
    /// for the producer's trial checks).
    static WORK_LIMIT: std::cell::Cell<u64> = const { std::cell::Cell::new(u64::MAX) };
}

fn add_work(n: u64) {
    WORK.with(|w| w.set(w.get().saturating_add(n)));
}

/// Whether the current leaf check has used up its allowance: the recursive proofs then fail at
/// once, and the caller reports the limit rather than a failed check.
fn work_exhausted() -> bool {
    WORK.with(|w| WORK_LIMIT.with(|l| w.get() > l.get()))
}

/// Runs `f` with at most `allowance` work units on this thread: (its result, the work it used,
/// whether the allowance ran out).
fn with_allowance<T>(allowance: u64, f: impl FnOnce() -> T) -> (T, u64, bool) {
    let start = WORK.with(|w| w.get());
    let old = WORK_LIMIT.with(|l| l.replace(start.saturating_add(allowance)));
    let r = f();
    let used = WORK.with(|w| w.get()) - start;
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

// ======================================================================================
// rps3/aspects/2: the paper's chart (z in R, open hemisphere w > 0) in cube charts.
// ======================================================================================
//
// Why a second schema: the stereographic E of schema 1 has degree 21 (large cancelling
// coefficients), its chart boundary m = 1 is curved (monotone leaves along A or B cannot touch
// it), and its C/A leaves use |E|, which is not the same function in two charts, so they must
// stay away from every chart seam, while OM2's singular circle crosses the equator. Here:
// - D is homogenised in q (D is odd in q: every term has odd degree, checked) to D_h, positively
//   homogeneous of degree dq (9) in q. On the cube face q_c = s (|other coordinates| <= 1) the
//   chart polynomial F(z, u, v) = D_h(z, q(u, v)) has the sign of D at the pose q/|q|: degree
//   dq in (u, v), 3 in z, no cancellation blow-up.
// - Faces: top (w = 1, (u, v) = (qa, qb) in [-1, 1]^2) and the four sides q_c = s, c in {qa, qb},
//   (u, v) = (the other of qa, qb, w) in [-1, 1] x [0, 1]: the chart boundary w = 0 is the plane
//   v = 0 of a side face. Each face has the slab |z| <= 8 and the tails z = +-1/tau, tau in
//   (0, 1/8], T = tau^3 F(+-1/tau, u, v): 15 trees.
// - C and A leaves test the chart-independent function g = D on the pose manifold, in chart
//   coordinates g = F / P^(dq/2), P = 1 + u^2 + v^2 = |q|^2: V = 2 P grad F - dq F grad P is a
//   positive multiple (2 P^(dq/2+1)) of grad g and W = 4 P^2 Hess F - 2 dq P (grad F grad P^T +
//   grad P grad F^T) - 2 dq F P Hess P + dq (dq + 2) F grad P grad P^T one (4 P^(dq/2+2)) of
//   Hess g, everywhere. So the C/A checks exclude local extrema of D itself, in any chart.

/// Schema of the cube-chart certificate (chart space).
pub const SCHEMA2: &str = crate::cert::aspects::ASPECTS_SCHEMA_V2;
/// The five faces of the cube chart of the open hemisphere: (fixed coordinate in (qa, qb, w),
/// its value). Face 0 is the top w = 1; faces 1..=4 are the sides, with v = w >= 0.
pub const CUBE_FACES: [(usize, i8); 5] = [(2, 1), (0, 1), (0, -1), (1, 1), (1, -1)];
/// Number of trees: 5 faces x (slab, tail z = +1/tau, tail z = -1/tau); tree = 3 face + part.
pub const CUBE_TREES: usize = 15;
/// Relative error bound of one Taylor shift or face restriction (>= gamma_K for the at most
/// K = 2 (n0 + n1 + n2) <= 240 roundings along any path of the triangular schemes used, see
/// [`MAX_POLY3_LEN_SUM`]).
const REL: f64 = 1e-13;
/// Relative slack for the sums of a range bound (<= MAX_POLY3_TERMS terms, products of at most
/// 4 rounded factors and powers: gamma_5100 < 5.7e-13).
const REL_SUM: f64 = 1e-12;
/// Absolute slack per coefficient (underflow: every rounding adds at most 2^-1074).
const TINY: f64 = 1e-280;
/// Largest n0 + n1 + n2 (degree + 1 per axis) and n0 n1 n2 of a dense chart polynomial: the
/// error model of [`Poly3::shift`] counts on at most K = 2 (n0 + n1 + n2) <= 240 roundings per
/// path (gamma_240 < 2.7e-14 < REL), that of [`Poly3::range`] on at most 5000 terms per sum
/// (gamma_5100 < 5.7e-13 < REL_SUM). The design decides the shapes, so
/// [`CubePolys::new`] checks them; the committed chart polynomials reach 15 + 13 + 14 = 42 and
/// 15 * 13 * 14 = 2730.
pub const MAX_POLY3_LEN_SUM: usize = 120;
pub const MAX_POLY3_TERMS: usize = 5000;
/// Absolute slack per step of a Taylor shift (two underflowing products, 2^-1075 each; see
/// [`Poly3::shift`]).
const ETA: f64 = f64::from_bits(4); // 4 * 2^-1074 = 2^-1072

/// q = (qa, qb, w) of the point (u, v) of a face.
pub fn face_point(face: usize, u: f64, v: f64) -> [f64; 3] {
    let (c, s) = CUBE_FACES[face];
    match c {
        2 => [u, v, 1.0],
        0 => [s as f64, u, v],
        _ => [u, s as f64, v],
    }
}

/// Root box of tree t (coordinates (x0, u, v), x0 = z on the slab, tau on the tails).
pub fn cube_root(t: usize) -> ([f64; 3], [f64; 3]) {
    let (face, part) = (t / 3, t % 3);
    let vlo = if face == 0 { -1.0 } else { 0.0 };
    if part == 0 {
        ([-Z_SLAB, -1.0, vlo], [Z_SLAB, 1.0, 1.0])
    } else {
        ([0.0, -1.0, vlo], [1.0 / Z_SLAB, 1.0, 1.0])
    }
}

/// A polynomial in 3 variables with dense f64 coefficients, each known up to an error bound:
/// the exact coefficient lies in [val - err, val + err].
#[derive(Clone, Debug)]
pub struct Poly3 {
    pub n: [usize; 3],
    pub val: Vec<f64>,
    pub err: Vec<f64>,
}

/// One axis of [`Poly3::shift`] on `len` consecutive rows of `row` coefficients starting at
/// `base` (row t holds the coefficients of degree t along the axis): the synthetic division
/// `row_j += c row_(j+1)` for the values `a` and, with `BOUNDS`, `|c|` for the bounds `b` plus
/// ETA per step; trailing zero rows are trimmed first. Returns the coefficient updates done.
#[inline]
fn shift_rows<const BOUNDS: bool>(a: &mut [f64], b: &mut [f64], base: usize, len: usize, row: usize, cv: f64, ca: f64) -> u64 {
    let zero_row = |t: usize| (base + t * row..base + (t + 1) * row).all(|x| a[x] == 0.0 && (!BOUNDS || b[x] == 0.0));
    let mut len = len;
    while len > 0 && zero_row(len - 1) {
        len -= 1;
    }
    if len < 2 {
        return 0;
    }
    if row == 1 {
        let a = &mut a[base..base + len];
        for i in 0..len - 1 {
            for j in (i..len - 1).rev() {
                a[j] += cv * a[j + 1];
            }
        }
        if BOUNDS {
            let b = &mut b[base..base + len];
            for i in 0..len - 1 {
                for j in (i..len - 1).rev() {
                    b[j] += ca * b[j + 1] + ETA;
                }
            }
        }
    } else {
        for i in 0..len - 1 {
            for j in (i..len - 1).rev() {
                let at = base + j * row;
                let (lo_a, hi_a) = a[at..at + 2 * row].split_at_mut(row);
                for (x, y) in lo_a.iter_mut().zip(hi_a.iter()) {
                    *x += cv * y;
                }
                if BOUNDS {
                    let (lo_b, hi_b) = b[at..at + 2 * row].split_at_mut(row);
                    for (x, y) in lo_b.iter_mut().zip(hi_b.iter()) {
                        *x += ca * y + ETA;
                    }
                }
            }
        }
    }
    (len * (len - 1) / 2 * row) as u64
}

impl Poly3 {
    pub fn from_mpoly(p: &MPoly) -> Poly3 {
        let n: [usize; 3] = std::array::from_fn(|k| p.degree_in(k).unwrap_or(0) as usize + 1);
        let mut val = vec![0.0; n[0] * n[1] * n[2]];
        let mut err = vec![0.0; val.len()];
        for (e, c) in p.terms() {
            let i = (e[0] as usize * n[1] + e[1] as usize) * n[2] + e[2] as usize;
            let iv = F64I::from_rational(c);
            val[i] = iv.lo;
            err[i] = (iv.hi - iv.lo).next_up();
        }
        Poly3 { n, val, err }
    }
    #[inline(always)]
    fn at(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.n[1] + j) * self.n[2] + k
    }
    /// Coefficients of p(c + h) in h (Taylor shift by repeated synthetic division along each
    /// axis, `a[j] += c a[j + 1]`, lines trimmed after their last nonzero entry: the skipped
    /// steps add exact zeros, so the result is the same).
    ///
    /// Error model (why the result is an enclosure). Let L be the same scheme run on
    /// nonnegative numbers with |c| in place of c: linear, positive, monotone.
    /// - Rounding: on any path from an input coefficient to an output one, an elementary term
    ///   is rounded at most twice per pass (the product that moves it, the sum at the position
    ///   it sits in; each pass writes a position once), so at most K = 2 (n0 + n1 + n2 - 3)
    ///   times; K <= 2 MAX_POLY3_LEN_SUM (checked by [`CubePolys::new`]) keeps gamma_K below
    ///   1e-13 = REL. With normal results the computed coefficient is sum_t t (1 + theta_t), |theta_t|
    ///   <= gamma_K, so its error is at most REL L(|a0|), a0 the input values. A product that
    ///   underflows has instead an absolute error <= 2^-1075 (a sum that underflows is exact).
    /// - Input errors: the exact coefficients lie within e0 of a0; the shift moves those
    ///   errors by at most L(e0).
    /// - So `b` runs L on b0 = e0 + REL |a0| + ETA and adds ETA = 2^-1072 at every step: that
    ///   covers the absolute error of this step's product in `a` and of the product in `b`
    ///   itself (each <= 2^-1075, then carried on by L like an input error). Every other
    ///   rounding of `b` is relative (at most 3 per pass and 2 at the start: 2K + 2 in all), so the
    ///   computed b is at least (1 - gamma_(2K+2)) times the exact bound; the factor 1 + REL_SUM
    ///   (1e-12 > gamma_(2K+2) for K <= 2000) and one ulp up restore it.
    /// Overflow gives inf (then no sign is certified); a NaN makes every later range entire.
    pub fn shift(&self, c: &[f64; 3]) -> Poly3 {
        let n = self.n;
        let moved: Vec<usize> = (0..3).filter(|&ax| c[ax] != 0.0 && n[ax] >= 2).collect();
        if moved.is_empty() {
            return self.clone();
        }
        let mut a = self.val.clone();
        let mut b: Vec<f64> = a
            .iter()
            .zip(&self.err)
            .map(|(x, e)| if *x == 0.0 && *e == 0.0 { 0.0 } else { e + REL * x.abs() + ETA })
            .collect();
        let work = self.synthetic::<true>(c, &mut a, &mut b);
        let e = b.iter().map(|x| if *x == 0.0 { 0.0 } else { (x * (1.0 + REL_SUM)).next_up() }).collect();
        add_work(work + a.len() as u64);
        Poly3 { n, val: a, err: e }
    }
    /// The synthetic divisions of [`Poly3::shift`] on the values `a` (and with `BOUNDS` the
    /// bounds `b`): axis 2 first, line by line (its lines are contiguous and, on the sparse
    /// chart polynomials, mostly short), then axes 1 and 0, whose steps add whole contiguous rows
    /// (of n2, resp. n1 n2 coefficients) at once. Returns the coefficient updates done.
    fn synthetic<const BOUNDS: bool>(&self, c: &[f64; 3], a: &mut [f64], b: &mut [f64]) -> u64 {
        let n = self.n;
        let mut work = 0u64;
        for ax in [2, 1, 0] {
            if c[ax] == 0.0 || n[ax] < 2 {
                continue;
            }
            let (cv, ca) = (c[ax], c[ax].abs());
            match ax {
                2 => {
                    for line in 0..n[0] * n[1] {
                        work += shift_rows::<BOUNDS>(a, b, line * n[2], n[2], 1, cv, ca);
                    }
                }
                1 => {
                    for i in 0..n[0] {
                        work += shift_rows::<BOUNDS>(a, b, i * n[1] * n[2], n[1], n[2], cv, ca);
                    }
                }
                _ => work += shift_rows::<BOUNDS>(a, b, 0, n[0], n[1] * n[2], cv, ca),
            }
        }
        work
    }

    /// The range of the polynomial over the box c + [-r, r] (c, r as from [`exact_centre`]),
    /// as `self.shift(c).range(r, [0, 0, 0])` bounds it but at half the cost: only the values
    /// are shifted, and their error is bounded at once over the box instead of per coefficient.
    ///
    /// Why that bound holds. With L the positive scheme of [`Poly3::shift`] (|c| for c), the
    /// computed shifted values err by at most REL L(|a0|) + L(e0) + U coefficientwise (same
    /// rounding and input-error analysis; U the carried underflow errors). Over |h_k| <= r_k,
    /// sum_alpha L(x)_alpha r^alpha = sum_beta x_beta (|c| + r)^beta (binomial theorem, per axis),
    /// so the values' error moves the range by at most B(|c| + r), B = REL |a0| + e0 >= 0,
    /// evaluated upwards at x = |c| + r rounded up (B increases with x >= 0): powers by
    /// repeated products, each (and each product of powers) raised to at least 2^-999 (one
    /// below that may have underflowed and is at most 2^-999 exactly), then a sum of nonnegative terms: all of it at most
    /// gamma_(N + 2 n) low (hence the factor 1 + REL_SUM), plus 2^-1075 per underflowing
    /// product of a coefficient (within TINY). U: each of the S steps may lose
    /// 2^-1075 to underflow, carried by L to at most 2^-1075 max(1, x)^(n - 1) per axis at the
    /// range (x = |c| + r again), so U <= S 2^-1074 prod_k max(1, x_k)^(n_k - 1).
    pub fn range_at(&self, c: &[f64; 3], r: &[f64; 3]) -> F64I {
        let n = self.n;
        let mut a = self.val.clone();
        let steps = self.synthetic::<false>(c, &mut a, &mut []);
        add_work(steps + a.len() as u64);
        let x: [f64; 3] = std::array::from_fn(|k| (c[k].abs() + r[k]).next_up());
        // Powers of x rounded to nearest, each kept >= 2^-999: an upper bound of the exact power
        // within a relative gamma_t (2^-999 is one when the power underflows).
        let floor = f64::from_bits(0x018 << 52); // 2^-999
        let pw: Vec<Vec<f64>> = (0..3)
            .map(|k| {
                let mut v = vec![1.0f64; n[k]];
                for t in 1..n[k] {
                    v[t] = (v[t - 1] * x[k]).max(floor);
                }
                v
            })
            .collect();
        let mut bound = 0.0f64;
        for i in 0..n[0] {
            for j in 0..n[1] {
                let pij = (pw[0][i] * pw[1][j]).max(floor);
                let row = self.at(i, j, 0);
                for (k, (v, e)) in self.val[row..row + n[2]].iter().zip(&self.err[row..row + n[2]]).enumerate() {
                    if *v != 0.0 || *e != 0.0 {
                        bound += (REL * v.abs() + e) * (pij * pw[2][k]).max(floor);
                    }
                }
            }
        }
        let grow: f64 = (0..3).map(|k| x[k].max(1.0).powi(n[k] as i32 - 1)).product();
        let under = steps as f64 * f64::from_bits(2) * grow * 2.0;
        let values = Poly3 { n, val: a, err: Vec::new() };
        let rv = values.range_values(r);
        let slack = ((bound * (1.0 + REL_SUM) + TINY) * (1.0 + REL_SUM) + under).next_up();
        rv.add(F64I::new(-slack, slack))
    }

    /// The value at the point x (exact f64 coordinates), enclosed ([`SparsePoly3::value_at`]).
    pub fn value_at(&self, x: &[f64; 3]) -> F64I {
        SparsePoly3::new(self).value_at(x)
    }
    /// The partial derivative along axis k: each coefficient times its exponent (at most 13,
    /// one rounding, covered by REL relative), moved down one degree.
    pub fn derivative(&self, k: usize) -> Poly3 {
        let n = self.n;
        add_work(self.val.len() as u64);
        let mut nn = n;
        nn[k] = (n[k] - 1).max(1);
        let len = nn[0] * nn[1] * nn[2];
        let mut out = Poly3 { n: nn, val: vec![0.0; len], err: vec![0.0; len] };
        for i in 0..n[0] {
            for j in 0..n[1] {
                for l in 0..n[2] {
                    let e = [i, j, l];
                    if e[k] == 0 {
                        continue;
                    }
                    let mut d = e;
                    d[k] -= 1;
                    let (src, dst) = (self.at(i, j, l), out.at(d[0], d[1], d[2]));
                    let m = e[k] as f64;
                    let x = self.val[src] * m;
                    out.val[dst] = x;
                    out.err[dst] = (self.err[src] * m * (1.0 + REL) + REL * x.abs() + TINY).next_up();
                }
            }
        }
        out
    }
    /// The polynomial with h_k fixed to t (degree 0 in axis k afterwards).
    pub fn face(&self, k: usize, t: f64) -> Poly3 {
        let n = self.n;
        add_work(self.val.len() as u64);
        let mut nn = n;
        nn[k] = 1;
        let pw: Vec<f64> = (0..n[k]).map(|i| t.powi(i as i32)).collect();
        let mut out = Poly3 { n: nn, val: vec![0.0; nn[0] * nn[1] * nn[2]], err: vec![0.0; nn[0] * nn[1] * nn[2]] };
        for i in 0..n[0] {
            for j in 0..n[1] {
                for l in 0..n[2] {
                    let src = self.at(i, j, l);
                    let ijk = [i, j, l];
                    let mut d = ijk;
                    d[k] = 0;
                    let dst = out.at(d[0], d[1], d[2]);
                    let p = pw[ijk[k]];
                    if t != 0.0 && p.abs() < f64::MIN_POSITIVE {
                        // t^i may have underflowed (lost its relative accuracy): the term is
                        // only bounded, by an outward power.
                        let p_hi = F64I::point(t.abs()).powi(ijk[k] as u32).hi;
                        out.err[dst] += (self.val[src].abs() + self.err[src]) * p_hi;
                        continue;
                    }
                    out.val[dst] += self.val[src] * p;
                    // |p| error <= REL relative; the magnitude term covers the sums' rounding.
                    out.err[dst] += self.err[src] * p.abs() + REL * (self.val[src] * p).abs();
                }
            }
        }
        for x in out.err.iter_mut() {
            *x = (*x * (1.0 + REL_SUM) + TINY).next_up();
        }
        out
    }
    /// Range of the partial derivative of order `der` of the polynomial over h in [-r, r]
    /// (componentwise, r >= 0). Each term s_alpha d^der h^alpha is bounded by |s| ff r^(alpha -
    /// der), with sign information when every exponent of alpha - der is even; rounding of the
    /// sums and products is covered by REL_SUM relative slack (all factors and partial products
    /// normal: relative errors only). A term whose factors may have underflowed is only bounded,
    /// by (|s| + err) times an outward-rounded power (`uf`); an underflowing product s p or
    /// err p errs by at most 2^-1075 each, within TINY.
    pub fn range(&self, r: &[f64; 3], der: [usize; 3]) -> F64I {
        let n = self.n;
        if (0..3).any(|k| der[k] >= n[k]) {
            return F64I::ZERO;
        }
        add_work(self.val.len() as u64);
        let pw: Vec<Vec<f64>> = (0..3).map(|k| (0..n[k]).map(|t| r[k].powi(t as i32)).collect()).collect();
        // No factor or partial product can underflow when the product of the smallest powers
        // per axis (each <= 1) is far above 2^-1022 (computed to within a few ulps).
        let smallest: f64 = (0..3).map(|k| if r[k] == 0.0 { 1.0 } else { pw[k][n[k] - 1 - der[k]].min(1.0) }).product();
        match (smallest >= 1e-290, self.err.is_empty()) {
            (true, false) => self.range_terms::<false, true>(r, der, &pw),
            (false, false) => self.range_terms::<true, true>(r, der, &pw),
            (true, true) => self.range_terms::<false, false>(r, der, &pw),
            (false, true) => self.range_terms::<true, false>(r, der, &pw),
        }
    }

    /// [`Poly3::range`] of a polynomial whose coefficients are exactly its values (`err`
    /// empty: the caller accounts for their errors).
    fn range_values(&self, r: &[f64; 3]) -> F64I {
        debug_assert!(self.err.is_empty());
        self.range(r, [0, 0, 0])
    }

    /// The sums of [`Poly3::range`]; with `CHECK`, terms whose factors may have underflowed are
    /// only bounded (`uf`); without `ERR`, the coefficients are exact (no `err`).
    fn range_terms<const CHECK: bool, const ERR: bool>(&self, r: &[f64; 3], der: [usize; 3], pw: &[Vec<f64>]) -> F64I {
        let n = self.n;
        let ff = |a: usize, d: usize| -> f64 { (0..d).map(|t| (a - t) as f64).product() };
        let fk: Vec<f64> = (0..n[2]).map(|k| if k >= der[2] { ff(k, der[2]) * pw[2][k - der[2]] } else { 0.0 }).collect();
        // pos / neg: sums of the positive / negative even terms (h^alpha >= 0); sym: of |t| for
        // the others (h^alpha takes both signs).
        let (mut pos, mut neg, mut sym, mut er, mut mag, mut uf) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let mut centre = 0.0;
        // h_k^e vanishes exactly on [-0, 0] for e > 0.
        let zero = |k: usize, e: usize| e > 0 && r[k] == 0.0;
        let low = |x: f64| x < f64::MIN_POSITIVE;
        let k_end = if r[2] == 0.0 { der[2] + 1 } else { n[2] };
        for i in der[0]..n[0] {
            let (ei, fi) = (i - der[0], ff(i, der[0]));
            if zero(0, ei) {
                continue;
            }
            for j in der[1]..n[1] {
                let (ej, fj) = (j - der[1], ff(j, der[1]));
                if zero(1, ej) {
                    continue;
                }
                let pa = pw[0][ei] * pw[1][ej];
                let pij = pa * fi * fj;
                let row = self.at(i, j, 0);
                let vals = &self.val[row..row + n[2]];
                let errs = if ERR { &self.err[row..row + n[2]] } else { vals };
                let err_of = |k: usize| if ERR { errs[k] } else { 0.0 };
                if CHECK && (low(pw[0][ei]) || low(pw[1][ej]) || low(pa)) {
                    for k in der[2]..k_end {
                        uf += self.underflow_term(r, [ei, ej, k - der[2]], fi * fj * ff(k, der[2]), vals[k], err_of(k));
                    }
                    continue;
                }
                let even_ij = ei % 2 == 0 && ej % 2 == 0;
                for k in der[2]..k_end {
                    let ek = k - der[2];
                    let (s, se) = (vals[k], err_of(k));
                    if CHECK && (low(pw[2][ek]) || low(pij * pw[2][ek])) {
                        uf += self.underflow_term(r, [ei, ej, ek], fi * fj * ff(k, der[2]), s, se);
                        continue;
                    }
                    let p = pij * fk[k];
                    if ERR {
                        er += se * p;
                    }
                    let t = s * p;
                    mag += t.abs();
                    if even_ij && ek % 2 == 0 {
                        if ei == 0 && ej == 0 && ek == 0 {
                            centre = t;
                        } else {
                            pos += t.max(0.0);
                            neg += t.min(0.0);
                        }
                    } else {
                        sym += t.abs();
                    }
                }
            }
        }
        let (lo, hi) = (neg - sym, pos + sym);
        let slack = ((er + REL_SUM * mag + uf) * (1.0 + REL_SUM) + TINY).next_up();
        F64I::point(centre).add(F64I::new(lo.next_down(), hi.next_up())).add(F64I::new(-slack, slack))
    }

    /// A bound of |term| for a term of [`Poly3::range`] whose power of r may have underflowed:
    /// (|s| + err) times the outward-rounded power.
    fn underflow_term(&self, r: &[f64; 3], e: [usize; 3], factor: f64, s: f64, se: f64) -> f64 {
        let pow = |k: usize| F64I::point(r[k]).powi(e[k] as u32);
        (s.abs() + se) * pow(0).mul(pow(1)).mul(pow(2)).scale(factor).hi
    }
}

/// The nonzero coefficients of a [`Poly3`] (value, error, exponents), for point values: the
/// joins evaluate the tree polynomials (a tenth of their dense coefficients are nonzero) at
/// about a hundred points per leaf.
#[derive(Clone, Debug)]
pub struct SparsePoly3 {
    n: [usize; 3],
    terms: Vec<([usize; 3], f64, f64)>,
}

impl SparsePoly3 {
    pub fn new(p: &Poly3) -> SparsePoly3 {
        let mut terms = Vec::new();
        for i in 0..p.n[0] {
            for j in 0..p.n[1] {
                for k in 0..p.n[2] {
                    let idx = p.at(i, j, k);
                    if p.val[idx] != 0.0 || p.err[idx] != 0.0 {
                        terms.push(([i, j, k], p.val[idx], p.err[idx]));
                    }
                }
            }
        }
        SparsePoly3 { n: p.n, terms }
    }

    /// The value at the point x (exact f64 coordinates), enclosed. Error model: with every
    /// power and product of powers normal (`smallest` far above 2^-1022), each term v x^beta is
    /// computed with at most n0 + n1 + n2 + 1 roundings and the sum adds at most N (terms)
    /// more, so the computed sum errs by at most gamma_(N + 121) sum |v x^beta| < REL_SUM `mag`
    /// (N <= MAX_POLY3_TERMS); the coefficients' own errors (exact value within err of v) add
    /// at most sum err |x^beta|; an underflowing product v p errs by at most 2^-1075 (within
    /// TINY). Otherwise (a tiny coordinate) the value is computed in outward-rounded intervals.
    pub fn value_at(&self, x: &[f64; 3]) -> F64I {
        let n = self.n;
        add_work(self.terms.len() as u64);
        let smallest: f64 = (0..3).map(|k| if x[k] == 0.0 { 1.0 } else { x[k].abs().min(1.0).powi(n[k] as i32 - 1) }).product();
        if !(smallest >= 1e-290) {
            let pw = |k: usize, t: usize| F64I::point(x[k]).powi(t as u32);
            return self.terms.iter().fold(F64I::ZERO, |acc, (e, v, err)| acc.add(F64I::point(*v).add(F64I::new(-*err, *err)).mul(pw(0, e[0])).mul(pw(1, e[1])).mul(pw(2, e[2]))));
        }
        // Powers x_k^t at off[k] + t of one buffer (on the stack for the chart polynomials).
        let off = [0, n[0], n[0] + n[1]];
        let mut stack = [1.0f64; MAX_POLY3_LEN_SUM];
        let mut heap = Vec::new();
        let pw: &mut [f64] = if off[2] + n[2] <= MAX_POLY3_LEN_SUM {
            &mut stack
        } else {
            heap.resize(off[2] + n[2], 1.0);
            &mut heap
        };
        for k in 0..3 {
            pw[off[k]] = 1.0;
            for t in 1..n[k] {
                pw[off[k] + t] = pw[off[k] + t - 1] * x[k];
            }
        }
        let (mut sum, mut mag, mut er) = (0.0f64, 0.0f64, 0.0f64);
        for (e, v, err) in &self.terms {
            let p = pw[e[0]] * pw[off[1] + e[1]] * pw[off[2] + e[2]];
            let t = v * p;
            sum += t;
            mag += t.abs();
            er += err * p.abs();
        }
        let slack = ((er + REL_SUM * mag) * (1.0 + REL_SUM) + TINY).next_up();
        F64I::point(sum).add(F64I::new(-slack, slack))
    }
}

/// Centre and half-widths of a box, both exact (None if the f64 midpoint is not exact, which
/// never happens for the dyadic boxes of the trees).
fn exact_centre(lo: &[f64; 3], hi: &[f64; 3]) -> Option<([f64; 3], [f64; 3])> {
    let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let r: [f64; 3] = std::array::from_fn(|k| 0.5 * (hi[k] - lo[k]));
    if (0..3).all(|k| c[k] - r[k] == lo[k] && c[k] + r[k] == hi[k] && r[k] >= 0.0) {
        Some((c, r))
    } else {
        None
    }
}

/// Whether the polynomial `s` (expanded at the centre of a box of half-widths r) has sign `want`
/// on the whole closed box: its range, or certified monotonicity along an axis and the sign on
/// both end faces, or both halves of a bisection (the halves re-expanded from s).
pub fn sign_shifted(s: &Poly3, r: &[f64; 3], want: i8, depth: u32) -> bool {
    if sign_of(s.range(r, [0, 0, 0])) == Some(want) {
        return true;
    }
    if depth == 0 || work_exhausted() {
        return false;
    }
    for k in 0..3 {
        if r[k] == 0.0 || s.n[k] < 2 {
            continue;
        }
        let mut d = [0usize; 3];
        d[k] = 1;
        if sign_of(s.range(r, d)).is_some() {
            let mut rf = *r;
            rf[k] = 0.0;
            return sign_shifted(&s.face(k, r[k]), &rf, want, depth - 1) && sign_shifted(&s.face(k, -r[k]), &rf, want, depth - 1);
        }
    }
    let k = (0..3).filter(|&k| s.n[k] > 1).max_by(|&a, &b| r[a].partial_cmp(&r[b]).unwrap_or(std::cmp::Ordering::Equal));
    let Some(k) = k else { return false };
    if r[k] == 0.0 {
        return false;
    }
    let mut rh = *r;
    rh[k] = 0.5 * r[k];
    [-1.0, 1.0].iter().all(|&sg| {
        let mut c = [0.0; 3];
        c[k] = sg * rh[k];
        sign_shifted(&s.shift(&c), &rh, want, depth - 1)
    })
}

/// The boundary of the chart inside a tree's boxes: axis 0 (tau = 0, tails) and axis 2 (v = 0,
/// side faces) are excluded planes; `vanish[m]` (m a mask of bits 0, 1 and 2 with at least one
/// excluded bit; bit 1 stands for the plane u = 0) says whether the tree's polynomial vanishes
/// identically on {x_j = 0 for j in m} (exact, from its terms).
#[derive(Clone, Copy, Debug, Default)]
pub struct OpenFaces {
    pub excluded: [bool; 3],
    pub vanish: [bool; 8],
}

/// The excluded planes of tree t and the exact vanishing of its polynomial p on them.
pub fn open_faces(t: usize, p: &MPoly) -> OpenFaces {
    let excluded = [t % 3 > 0, false, t / 3 > 0];
    let mut vanish = [false; 8];
    for m in 1usize..8 {
        let bits_ok = (0..3).all(|j| m >> j & 1 == 0 || excluded[j] || j == 1);
        let has_excluded = (0..3).any(|j| m >> j & 1 == 1 && excluded[j]);
        if bits_ok && has_excluded {
            vanish[m] = !p.terms().any(|(e, c)| *c != 0 && (0..3).all(|j| m >> j & 1 == 0 || e[j] == 0));
        }
    }
    OpenFaces { excluded, vanish }
}

/// What the open-part sign proofs may use: the excluded planes and exact vanishing of the
/// polynomial (`of`); the same for its partial derivatives (`dof`: a derivative's sign may then
/// itself be proven on the open part, one level deep); and `null_u` (-1 / +1: the low / high
/// face along u of the *original* box lies on the plane u = 0; only faces of the original box
/// qualify, bisection never creates one).
#[derive(Clone, Copy)]
pub struct OpenCtx<'a> {
    pub of: &'a OpenFaces,
    pub dof: Option<&'a [OpenFaces; 3]>,
    pub null_u: i8,
}

/// Sign `want` on the box minus its faces on excluded planes (`at_zero[k]`: the low face along k
/// lies on the excluded plane x_k = 0; `mask`: the axes already fixed to 0): the range, or, for an
/// excluded low face, dp/dx_k of sign `want` on the box and want p >= 0 on that face minus its own
/// excluded parts (p vanishes identically there, or recursively), or bisection. Why: a point
/// with x_k > 0 has p(x) - p(x with x_k = 0) of sign want. This proves the sign on every point of
/// the box that is in the chart (tau > 0, v > 0), which is all a piece needs.
pub fn sign_open(s: &Poly3, r: &[f64; 3], at_zero: [bool; 3], of: &OpenFaces, mask: usize, want: i8, depth: u32) -> bool {
    sign_open_ctx(s, r, at_zero, OpenCtx { of, dof: None, null_u: 0 }, mask, want, depth)
}

/// [`sign_open`] with more tools (see [`OpenCtx`]):
/// - the derivative dp/dx_k of an excluded low face may have its sign proven on the box minus
///   excluded faces (by this same proof, with `dof[k]`): the segment from a point of the chart
///   to its foot on the face has all its points but the foot in that set;
/// - on an excluded face (mask has an excluded bit), when the original box's face along u lies
///   on u = 0 and p vanishes identically on {u = 0} there (exact, `vanish[mask | 2]`), and dp/du
///   has sign want (low face; -want for a high face) as above, p has sign want on the face minus
///   that edge. The claim then excludes this edge of the excluded face; the set where the sign
///   is proven is still the face minus some of its own edges (convex), and p = 0 >= 0 on the
///   edge, which is what the callers need (the connectivity of a face's sign set, or want p >= 0
///   at the feet of the segments).
pub fn sign_open_ctx(s: &Poly3, r: &[f64; 3], at_zero: [bool; 3], ctx: OpenCtx, mask: usize, want: i8, depth: u32) -> bool {
    if sign_of(s.range(r, [0, 0, 0])) == Some(want) {
        return true;
    }
    if depth == 0 || work_exhausted() {
        return false;
    }
    let of = ctx.of;
    let deriv_sign = |k: usize, w: i8| -> bool {
        let mut d = [0usize; 3];
        d[k] = 1;
        if sign_of(s.range(r, d)) == Some(w) {
            return true;
        }
        match ctx.dof {
            Some(dd) if at_zero.iter().any(|&b| b) || mask != 0 => {
                sign_open_ctx(&s.derivative(k), r, at_zero, OpenCtx { of: &dd[k], dof: None, null_u: 0 }, mask, w, depth - 1)
            }
            _ => false,
        }
    };
    for k in 0..3 {
        if !at_zero[k] || r[k] == 0.0 {
            continue;
        }
        if !deriv_sign(k, want) {
            continue;
        }
        let m2 = mask | 1 << k;
        if of.vanish[m2] {
            return true;
        }
        let mut rf = *r;
        rf[k] = 0.0;
        let mut az = at_zero;
        az[k] = false;
        if sign_open_ctx(&s.face(k, -r[k]), &rf, az, ctx, m2, want, depth - 1) {
            return true;
        }
    }
    let on_excluded = (0..3).any(|j| mask >> j & 1 == 1 && of.excluded[j]);
    if ctx.null_u != 0 && on_excluded && r[1] > 0.0 && mask & 2 == 0 && of.vanish[mask | 2] && deriv_sign(1, if ctx.null_u < 0 { want } else { -want }) {
        return true;
    }
    if !at_zero.iter().any(|&b| b) && !(ctx.null_u != 0 && mask != 0) {
        return sign_shifted(s, r, want, depth);
    }
    let k = (0..3).filter(|&k| s.n[k] > 1 && r[k] > 0.0).max_by(|&a, &b| r[a].partial_cmp(&r[b]).unwrap_or(std::cmp::Ordering::Equal));
    let Some(k) = k else { return false };
    let mut rh = *r;
    rh[k] = 0.5 * r[k];
    [-1.0, 1.0].iter().all(|&sg| {
        let mut c = [0.0; 3];
        c[k] = sg * rh[k];
        let mut az = at_zero;
        if sg > 0.0 {
            az[k] = false;
        }
        let mut cx = ctx;
        if k == 1 && (ctx.null_u as f64) * sg < 0.0 {
            cx.null_u = 0;
        }
        sign_open_ctx(&s.shift(&c), &rh, az, cx, mask, want, depth - 1)
    })
}

/// Which low faces of a box lie on excluded planes.
fn at_zero_of(of: &OpenFaces, lo: &[f64; 3]) -> [bool; 3] {
    std::array::from_fn(|k| of.excluded[k] && lo[k] == 0.0)
}

/// The u-faces of a box on the plane u = 0 (see [`OpenCtx::null_u`]).
fn null_u_of(lo: &[f64; 3], hi: &[f64; 3]) -> i8 {
    if lo[1] == 0.0 {
        -1
    } else if hi[1] == 0.0 {
        1
    } else {
        0
    }
}

/// The context of the open-part proofs of a box of tree t.
pub fn open_ctx<'a>(cp: &'a CubePolys, t: usize, lo: &[f64; 3], hi: &[f64; 3]) -> OpenCtx<'a> {
    OpenCtx { of: &cp.open[t], dof: Some(&cp.deriv_open[t]), null_u: null_u_of(lo, hi) }
}

/// The cube-chart sign proof on the part of a box in the chart.
pub fn cube_sign_open(p: &Poly3, of: &OpenFaces, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    cube_sign_open_ctx(p, OpenCtx { of, dof: None, null_u: 0 }, lo, hi, want, depth)
}

/// [`cube_sign_open`] with the tools of [`OpenCtx`].
pub fn cube_sign_open_ctx(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    let Some((c, r)) = exact_centre(lo, hi) else { return false };
    let s = p.shift(&c);
    let az = at_zero_of(ctx.of, lo);
    if az.iter().any(|&b| b) {
        sign_open_ctx(&s, &r, az, ctx, 0, want, depth)
    } else {
        sign_shifted(&s, &r, want, depth)
    }
}

/// The monotone test with the face signs proven on the faces' parts in the chart (see
/// [`sign_open`]): Some(d) when dp/dx_k has sign d on the box, p has sign d on the high face and
/// -d on the low face, each minus its excluded parts.
pub fn cube_monotone_open(p: &Poly3, of: &OpenFaces, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    cube_monotone_open_ctx(p, OpenCtx { of, dof: None, null_u: 0 }, lo, hi, k)
}

/// [`cube_monotone_open`] with the tools of [`OpenCtx`].
pub fn cube_monotone_open_ctx(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    let m = AlongAxis::new(p, ctx, lo, hi, k)?;
    let (s, r, rf, az, cx, d) = (&m.s, m.r, m.rf, m.az, m.cx, m.d);
    (sign_open_ctx(&s.face(k, r[k]), &rf, az, cx, 0, d, FACE_DEPTH) && sign_open_ctx(&s.face(k, -r[k]), &rf, az, cx, m.low_mask, -d, FACE_DEPTH)).then_some(d)
}

/// The expansion of p at the box's exact centre, its half-widths, those of the end faces along
/// k (0 along k), and the sign of dp/dx_k on the closed box (None when it is not certified).
fn axis_expansion(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<(Poly3, [f64; 3], [f64; 3], i8)> {
    let (c, r) = exact_centre(lo, hi)?;
    let s = p.shift(&c);
    let mut der = [0usize; 3];
    der[k] = 1;
    let d = sign_of(s.range(&r, der))?;
    let mut rf = r;
    rf[k] = 0.0;
    Some((s, r, rf, d))
}

/// What the two monotone tests along axis k share: the expansion at the box's exact centre,
/// the sign d of dp/dx_k on the box, the end faces' half-widths and excluded planes (the low
/// face's own plane goes into `low_mask`), and the context for the faces (u = 0 edges are not
/// dropped on faces normal to u).
struct AlongAxis<'a> {
    s: Poly3,
    r: [f64; 3],
    rf: [f64; 3],
    az: [bool; 3],
    low_mask: usize,
    cx: OpenCtx<'a>,
    d: i8,
}

impl<'a> AlongAxis<'a> {
    fn new(p: &Poly3, ctx: OpenCtx<'a>, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<AlongAxis<'a>> {
        let (s, r, rf, d) = axis_expansion(p, lo, hi, k)?;
        let mut az = at_zero_of(ctx.of, lo);
        let low_mask = if az[k] { 1 << k } else { 0 };
        az[k] = false;
        let mut cx = ctx;
        if k == 1 {
            cx.null_u = 0;
        }
        Some(AlongAxis { s, r, rf, az, low_mask, cx, d })
    }
}

/// Whether a face of a box (centred expansion `fs`, half-widths `rf` with 0 along the face's
/// normal, excluded low faces `az`, excluded axes already fixed `mask`) is monotone along j
/// within the face: dp/dx_j has one sign d2 on the face's part in the chart (proven with the
/// excluded planes of dp/dx_j), p has sign d2 on the edge x_j = hi_j and -d2 on the edge
/// x_j = lo_j (each on its part in the chart). Then for each sign s the s-set of the face's part
/// in the chart is connected: a point moves along x_j (j is not excluded at 0, so it stays in
/// that part) with s p increasing to the edge of sign s, whose part in the chart is convex.
fn face_monotone_within(fs: &Poly3, rf: &[f64; 3], az: [bool; 3], ctx: OpenCtx, mask: usize, j: usize) -> bool {
    let Some(dof) = ctx.dof else { return false };
    if rf[j] == 0.0 || az[j] || fs.n[j] < 2 || mask >> j & 1 == 1 {
        return false;
    }
    let dj = fs.derivative(j);
    let first: i8 = if dj.val[0] < 0.0 { -1 } else { 1 };
    let dctx = OpenCtx { of: &dof[j], dof: None, null_u: 0 };
    let Some(d2) = [first, -first].into_iter().find(|&w| sign_open_ctx(&dj, rf, az, dctx, mask, w, FACE_DEPTH)) else { return false };
    let mut re = *rf;
    re[j] = 0.0;
    let mut ex = ctx;
    if j == 1 {
        ex.null_u = 0;
    }
    sign_open_ctx(&fs.face(j, rf[j]), &re, az, ex, mask, d2, FACE_DEPTH) && sign_open_ctx(&fs.face(j, -rf[j]), &re, az, ex, mask, -d2, FACE_DEPTH)
}

/// The face-monotone test (leaf `f k j`): Some(d) when dp/dx_k has sign d on the closed box and
/// each end face along k either has the sign of the monotone test (d on the high face, -d on the
/// low face, on their parts in the chart) or is monotone along j within the face
/// ([`face_monotone_within`]). Each sign set of the box (in the chart) is then connected: a point
/// of sign s moves along x_k, keeping its sign, to the end face where p has sign s there (high
/// face for s = d), and lands in that face's s-set, which is connected; on an excluded face the
/// point lands near it, inside the half-neighbourhoods of the face's s-set, which overlap in a
/// chain because that s-set is connected and open in the face.
pub fn cube_face_monotone(p: &Poly3, ctx: OpenCtx, lo: &[f64; 3], hi: &[f64; 3], k: usize, j: usize) -> Option<i8> {
    if k > 2 || j > 2 || j == k {
        return None;
    }
    let m = AlongAxis::new(p, ctx, lo, hi, k)?;
    let (s, r, rf, az, cx, d, low_mask) = (&m.s, m.r, m.rf, m.az, m.cx, m.d, m.low_mask);
    let side = |x: f64, mask: usize, want: i8| {
        let fs = s.face(k, x);
        sign_open_ctx(&fs, &rf, az, cx, mask, want, FACE_DEPTH) || face_monotone_within(&fs, &rf, az, cx, mask, j)
    };
    (side(r[k], 0, d) && side(-r[k], low_mask, -d)).then_some(d)
}

/// The cube-chart sign proof of a closed box.
pub fn cube_sign(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], want: i8, depth: u32) -> bool {
    let Some((c, r)) = exact_centre(lo, hi) else { return false };
    sign_shifted(&p.shift(&c), &r, want, depth)
}

/// Some(d) when dp/dx_k has sign d on the closed box and p has sign d on its whole high face and
/// -d on its whole low face.
pub fn cube_monotone(p: &Poly3, lo: &[f64; 3], hi: &[f64; 3], k: usize) -> Option<i8> {
    let (s, r, rf, d) = axis_expansion(p, lo, hi, k)?;
    if sign_shifted(&s.face(k, r[k]), &rf, d, FACE_DEPTH) && sign_shifted(&s.face(k, -r[k]), &rf, -d, FACE_DEPTH) {
        Some(d)
    } else {
        None
    }
}

/// The polynomials of the critical-point tests for g = D in one chart: V (3) and W (3 x 3).
pub struct CritPolys {
    pub v: Vec<Poly3>,
    pub w: Vec<Vec<Poly3>>,
    /// Boundary plane only: when G = z^m K on v = 0 (m >= 1), the critical points of g there with
    /// z != 0 are the common zeros of m K + z K_z and 2 P K_u - dq K P_u (g = z^m K / P^(dq/2)):
    /// a cell where one of them excludes 0 has no extremum of g with g != 0 (g = 0 at z = 0).
    pub off_zero: Vec<Poly3>,
}

/// V = 2 P grad F - dq F grad P and W (see the section comment) for F in (z, u, v).
pub fn crit_mpolys(f: &MPoly, dq: u32) -> (Vec<MPoly>, Vec<Vec<MPoly>>) {
    let n = 3;
    let (u, v) = (MPoly::var(n, 1), MPoly::var(n, 2));
    let p = &(&MPoly::one(n) + &(&u * &u)) + &(&v * &v);
    let c = |x: i64| MPoly::constant(n, Rational::from(x));
    let dqi = dq as i64;
    let gf: Vec<MPoly> = (0..3).map(|k| f.derivative(k)).collect();
    let gp: Vec<MPoly> = (0..3).map(|k| p.derivative(k)).collect();
    let vv: Vec<MPoly> = (0..3).map(|i| &(&(&c(2) * &p) * &gf[i]) - &(&(&c(dqi) * f) * &gp[i])).collect();
    let p2 = &p * &p;
    let ww: Vec<Vec<MPoly>> = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    let fij = gf[i].derivative(j);
                    let pij = gp[i].derivative(j);
                    let t1 = &(&c(4) * &p2) * &fij;
                    let t2 = &(&c(2 * dqi) * &p) * &(&(&gf[i] * &gp[j]) + &(&gf[j] * &gp[i]));
                    let t3 = &(&(&c(2 * dqi) * f) * &p) * &pij;
                    let t4 = &(&c(dqi * (dqi + 2)) * f) * &(&gp[i] * &gp[j]);
                    &(&(&t1 - &t2) - &t3) + &t4
                })
                .collect()
        })
        .collect();
    (vv, ww)
}

impl CritPolys {
    pub fn from_mpolys(v: &[MPoly], w: &[Vec<MPoly>]) -> CritPolys {
        CritPolys { v: v.iter().map(Poly3::from_mpoly).collect(), w: w.iter().map(|row| row.iter().map(Poly3::from_mpoly).collect()).collect(), off_zero: Vec::new() }
    }
}

/// No point of the closed box where the gradient V vanishes and W is semidefinite: by
/// bisection, every cell has a component of V excluding 0 or W certified indefinite. With
/// `face2d`, the same for the restriction to the plane x_2 = lo_2 (2 x 2 block; indefinite means
/// a negative determinant).
fn cube_no_extremum(cp: &CritPolys, lo: [f64; 3], hi: [f64; 3], depth: u32, face2d: bool) -> bool {
    let axes: &[usize] = if face2d { &[0, 1] } else { &[0, 1, 2] };
    let mut stack = vec![(lo, hi, 0u32)];
    let mut cells = 0usize;
    while let Some((l, u, d)) = stack.pop() {
        cells += 1;
        if cells > LOCAL_CELLS || work_exhausted() {
            return false;
        }
        let Some((c, r)) = exact_centre(&l, &u) else { return false };
        let range = |p: &Poly3| p.range_at(&c, &r);
        if axes.iter().any(|&i| !range(&cp.v[i]).contains_zero()) {
            continue;
        }
        if face2d && cp.off_zero.iter().any(|p| !range(p).contains_zero()) {
            continue;
        }
        let mut hm = [[F64I::ZERO; 3]; 3];
        for &i in axes {
            for &j in axes {
                if j >= i {
                    hm[i][j] = range(&cp.w[i][j]);
                    hm[j][i] = hm[i][j];
                }
            }
        }
        let ok = if face2d { hm[0][0].mul(hm[1][1]).sub(hm[0][1].mul(hm[1][0])).hi < 0.0 } else { hessian_indefinite(&hm) };
        if ok {
            continue;
        }
        if d >= depth {
            return false;
        }
        let mids: [f64; 3] = std::array::from_fn(|k| 0.5 * (l[k] + u[k]));
        let nsplit = axes.len();
        for ch in 0..(1usize << nsplit) {
            let (mut nl, mut nu) = (l, u);
            for (bit, &k) in axes.iter().enumerate() {
                if ch >> bit & 1 == 0 {
                    nu[k] = mids[k];
                } else {
                    nl[k] = mids[k];
                }
            }
            stack.push((nl, nu, d + 1));
        }
    }
    true
}

/// For G0 = G(z, u, 0) = z^m K (m >= 1, the largest such power, exact): m K + z K_z and
/// 2 P K_u - dq K P_u, P = 1 + u^2 (see [`CritPolys::off_zero`]); empty when m = 0.
pub fn off_zero_polys(g0: &MPoly, dq: u32) -> Vec<MPoly> {
    let n = 3;
    let zv = MPoly::var(n, 0);
    let mut k = g0.clone();
    let mut m = 0i64;
    while !k.is_zero() && k.eval_var(0, &Rational::new()).is_zero() {
        match k.div_exact(&zv) {
            Some(q) => {
                k = q;
                m += 1;
            }
            None => return Vec::new(),
        }
    }
    if m == 0 || k.is_zero() {
        return Vec::new();
    }
    let c = |x: i64| MPoly::constant(n, Rational::from(x));
    let u = MPoly::var(n, 1);
    let p = &MPoly::one(n) + &(&u * &u);
    let a = &(&c(m) * &k) + &(&zv * &k.derivative(0));
    let b = &(&(&c(2) * &p) * &k.derivative(1)) - &(&(&c(dq as i64) * &k) * &p.derivative(1));
    vec![a, b]
}

/// The chart polynomials of the 15 trees and the critical-point polynomials.
pub struct CubePolys {
    pub om: Om,
    /// Degree of G = D_h / w^w_power in q.
    pub dq: u32,
    /// Power of the chart coordinate w divided out of D_h (1 for OM2, 0 for OM1).
    pub w_power: u32,
    /// F per face (z, u, v).
    pub f: Vec<MPoly>,
    /// Per tree: F (slab) or T (tails).
    pub trees: Vec<Poly3>,
    /// The same, nonzero coefficients only (point values in the joins).
    pub points: Vec<SparsePoly3>,
    /// Per face: V, W of g in (z, u, v) (slab trees only).
    pub crit: Vec<CritPolys>,
    /// Per face: V, W restricted to v = 0 (the chart boundary; side faces).
    pub crit_v0: Vec<CritPolys>,
    /// The apex blow-up (top face) per chart j: G = V / r^2, H = W / r.
    pub apex: Option<Vec<CritPolys>>,
    /// Per face: the triple points (0, +-1/sqrt3, 0) where G vanishes to order 3 (side faces).
    pub triple: Vec<Vec<Option<TriplePoint>>>,
    /// Per tree: its excluded planes and where its polynomial vanishes on them.
    pub open: Vec<OpenFaces>,
    /// Per tree and axis k: the same for the partial derivative along k (face-monotone leaves).
    pub deriv_open: Vec<[OpenFaces; 3]>,
}

/// D homogenised in q: every term times |q|^(dq - deg), dq the largest q-degree (D must be odd
/// in q: all q-degrees odd). Unknown order of `om`.
pub fn homogenise(d: &MPoly, om: Om) -> Result<(MPoly, u32), String> {
    let (idx, wi) = proj_indices(om);
    let qdeg = |e: &[u32]| e[idx[1]] + e[idx[2]] + e[wi];
    let dq = d.terms().map(|(e, _)| qdeg(e)).max().unwrap_or(0);
    if d.terms().any(|(e, _)| (dq - qdeg(e)) % 2 == 1) {
        return Err("D has q-degrees of both parities: not odd in q".into());
    }
    let n = d.nvars();
    let s = &(&(&MPoly::var(n, idx[1]) * &MPoly::var(n, idx[1])) + &(&MPoly::var(n, idx[2]) * &MPoly::var(n, idx[2]))) + &(&MPoly::var(n, wi) * &MPoly::var(n, wi));
    let mut out = MPoly::zero(n);
    for (e, c) in d.terms() {
        let mono = MPoly::monomial(e.clone(), c.clone());
        out += &(&mono * &s.pow((dq - qdeg(e)) / 2));
    }
    Ok((out, dq))
}

/// F of a face: D_h(z, q(u, v)) in (z, u, v).
pub fn face_poly(dh: &MPoly, om: Om, face: usize) -> MPoly {
    let (idx, wi) = proj_indices(om);
    let (c, s) = CUBE_FACES[face];
    let (u, v) = (MPoly::var(3, 1), MPoly::var(3, 2));
    let sc = MPoly::constant(3, Rational::from(s as i32));
    let q: [MPoly; 3] = match c {
        2 => [u, v, MPoly::one(3)],
        0 => [sc, u, v],
        _ => [u, sc, v],
    };
    let mut images = vec![MPoly::zero(3); dh.nvars()];
    images[idx[0]] = MPoly::var(3, 0);
    images[idx[1]] = q[0].clone();
    images[idx[2]] = q[1].clone();
    images[wi] = q[2].clone();
    dh.compose(&images)
}

impl CubePolys {
    pub fn new(design: &Design, om: Om) -> Result<CubePolys, String> {
        let d = dkp_system(design, om).jac_det;
        let (mut dh, mut dq) = homogenise(&d, om)?;
        // OM2: w divides D_h (det A = 0 on the whole equator w = 0). In the chart w > 0 the sign
        // of D is that of G = D_h / w^k, and G (homogeneous of degree dq - k) is the function the
        // leaves test; it is nonzero on most of the equator, so the boundary v = 0 is not singular.
        let (_, wi) = proj_indices(om);
        let mut w_power = 0;
        while dq > 0 && dh.eval_var(wi, &Rational::new()).is_zero() {
            dh = dh.div_exact(&MPoly::var(dh.nvars(), wi)).ok_or("D_h vanishes at w = 0 but w does not divide it")?;
            dq -= 1;
            w_power += 1;
        }
        let f: Vec<MPoly> = (0..5).map(|face| face_poly(&dh, om, face)).collect();
        if f.iter().any(|p| p.degree_in(0) != Some(3)) {
            return Err("deg_z F is not 3".into());
        }
        let mut trees = Vec::new();
        let mut open = Vec::new();
        let mut deriv_open = Vec::new();
        for (face, fp) in f.iter().enumerate() {
            for (part, tp) in [fp.clone(), tail(fp, 1), tail(fp, -1)].iter().enumerate() {
                let t = 3 * face + part;
                trees.push(Poly3::from_mpoly(tp));
                open.push(open_faces(t, tp));
                deriv_open.push(std::array::from_fn(|k| open_faces(t, &tp.derivative(k))));
            }
        }
        let mut crit = Vec::new();
        let mut crit_v0 = Vec::new();
        let mut apex = None;
        for (face, fp) in f.iter().enumerate() {
            let (v, w) = crit_mpolys(fp, dq);
            crit.push(CritPolys::from_mpolys(&v, &w));
            let at0 = |p: &MPoly| p.eval_var(2, &Rational::new());
            let mut cv0 = CritPolys::from_mpolys(&v.iter().map(at0).collect::<Vec<_>>(), &w.iter().map(|r| r.iter().map(at0).collect()).collect::<Vec<_>>());
            if face > 0 {
                cv0.off_zero = off_zero_polys(&at0(fp), dq).iter().map(Poly3::from_mpoly).collect();
            }
            crit_v0.push(cv0);
            if face == 0 {
                let mut charts = Vec::new();
                for j in 0..3 {
                    let g: Option<Vec<MPoly>> = v.iter().map(|p| blow_up(p, j, 2)).collect();
                    let h: Option<Vec<Vec<MPoly>>> = w.iter().map(|row| row.iter().map(|p| blow_up(p, j, 1)).collect()).collect();
                    match (g, h) {
                        (Some(g), Some(h)) => charts.push(CritPolys::from_mpolys(&g, &h)),
                        _ => break,
                    }
                }
                if charts.len() == 3 && blow_up(fp, 0, 3).is_some() {
                    apex = Some(charts);
                }
            }
        }
        let triple = f.iter().enumerate().map(|(face, fp)| if face == 0 { vec![] } else { vec![triple_point(fp, dq, 0), triple_point(fp, dq, 1), triple_point(fp, dq, -1)] }).collect();
        let points = trees.iter().map(SparsePoly3::new).collect();
        let cp = CubePolys { om, dq, w_power, f, trees, points, crit, crit_v0, apex, triple, open, deriv_open };
        cp.check_shapes()?;
        Ok(cp)
    }
}

impl CubePolys {
    /// The certified sign of tree t's polynomial at the point p (None when its enclosure
    /// holds 0).
    pub fn point_sign(&self, t: usize, p: &[f64; 3]) -> Option<i8> {
        sign_of(self.points[t].value_at(p))
    }

    /// The error models of [`Poly3`] need the shapes within [`MAX_POLY3_LEN_SUM`] and
    /// [`MAX_POLY3_TERMS`]; the design decides the degrees, so they are checked, not assumed.
    fn check_shapes(&self) -> Result<(), String> {
        let crit = |c: &CritPolys| c.v.iter().chain(c.w.iter().flatten()).chain(c.off_zero.iter()).map(|p| p.n).collect::<Vec<_>>();
        let mut shapes: Vec<[usize; 3]> = self.trees.iter().map(|p| p.n).collect();
        for c in self.crit.iter().chain(&self.crit_v0).chain(self.apex.iter().flatten()) {
            shapes.extend(crit(c));
        }
        for tp in self.triple.iter().flatten().flatten() {
            for c in tp.charts3.iter().chain(&tp.charts2).chain(tp.weighted.iter().map(|w| &w.2)) {
                shapes.extend(crit(c));
            }
        }
        match shapes.iter().find(|n| n.iter().sum::<usize>() > MAX_POLY3_LEN_SUM || n.iter().product::<usize>() > MAX_POLY3_TERMS) {
            Some(n) => Err(format!("a chart polynomial of shape {n:?}: above the limits of the f64 error model (n0 + n1 + n2 <= {MAX_POLY3_LEN_SUM}, n0 n1 n2 <= {MAX_POLY3_TERMS})")),
            None => Ok(()),
        }
    }
}

/// The enlarged box of a cube-chart monotone leaf: e widths both ways along k, clipped at the
/// chart boundary v >= 0 (side faces) and at tau >= 0 (tails).
pub fn cube_enlarged(t: usize, lo: &[f64; 3], hi: &[f64; 3], k: usize, e: u32) -> ([f64; 3], [f64; 3]) {
    let (mut l, mut h) = (*lo, *hi);
    let w = hi[k] - lo[k];
    l[k] = lo[k] - e as f64 * w;
    h[k] = hi[k] + e as f64 * w;
    let floor = if k == 0 && t % 3 > 0 { Some(0.0) } else if k == 2 && t / 3 > 0 { Some(0.0) } else { None };
    if let Some(f) = floor {
        if l[k] < f {
            l[k] = f;
        }
    }
    (l, h)
}

/// Checks one leaf of a cube-chart tree; Err with the reason. Ok carries, for a monotone leaf,
/// the sign d of its derivative (the high face of the enlarged box has sign d).
pub fn check_cube_leaf(cp: &CubePolys, t: usize, lo: &[f64; 3], hi: &[f64; 3], kind: LeafKind) -> Result<Option<i8>, String> {
    let p = &cp.trees[t];
    match kind {
        LeafKind::Outside => Err("no O leaves in the cube chart (every box meets the chart)".into()),
        LeafKind::Sign(s) => {
            if cube_sign(p, lo, hi, s, SIGN_DEPTH) || cube_sign_open_ctx(p, open_ctx(cp, t, lo, hi), lo, hi, s, SIGN_DEPTH) {
                Ok(None)
            } else {
                Err("sign not proven on a P/N leaf".into())
            }
        }
        LeafKind::Monotone { axis, enlarge } => {
            if enlarge > 3 {
                return Err("enlargement > 3".into());
            }
            let (l, h) = cube_enlarged(t, lo, hi, axis, enlarge);
            match cube_monotone(p, &l, &h, axis).or_else(|| cube_monotone_open_ctx(p, open_ctx(cp, t, &l, &h), &l, &h, axis)) {
                Some(d) => Ok(Some(d)),
                None => Err("monotone test fails".into()),
            }
        }
        LeafKind::CriticalFree => {
            if t % 3 != 0 {
                return Err("C leaves only on the slab trees (bounded z)".into());
            }
            let face = t / 3;
            if !cube_no_extremum(&cp.crit[face], *lo, *hi, LOCAL_DEPTH, false) {
                return Err("critical-free check fails".into());
            }
            // A side-face box on the chart boundary: no extremum of D on the boundary plane either.
            if face > 0 && lo[2] <= 0.0 {
                let (mut h0, l0) = (*hi, *lo);
                h0[2] = l0[2];
                if !cube_no_extremum(&cp.crit_v0[face], l0, h0, LOCAL_DEPTH, true) {
                    return Err("critical-free check fails on the chart boundary v = 0".into());
                }
            }
            Ok(None)
        }
        LeafKind::Triple => {
            if t % 3 != 0 || t / 3 == 0 || !check_triple_bounded(&cp.triple[t / 3], Some(&cp.crit_v0[t / 3]), lo, hi) {
                return Err("triple-point check fails".into());
            }
            Ok(None)
        }
        LeafKind::FaceMonotone { axis, face_axis } => match cube_face_monotone(p, open_ctx(cp, t, lo, hi), lo, hi, axis, face_axis) {
            Some(d) => Ok(Some(d)),
            None => Err("face-monotone test fails".into()),
        },
        LeafKind::Apex => {
            let ap = cp.apex.as_ref().ok_or("F has terms of degree < 3 at the apex: no blow-up")?;
            if t != 0 || (0..3).any(|k| !(lo[k] <= 0.0 && hi[k] >= 0.0)) {
                return Err("an A leaf must be a top-face slab box containing the apex (0, 0, 0)".into());
            }
            let ok = (0..3).all(|j| {
                let (mut l, mut h) = ([-1.0; 3], [1.0; 3]);
                l[0] = lo[j];
                h[0] = hi[j];
                cube_no_extremum(&ap[j], l, h, LOCAL_DEPTH + 2, false)
            });
            if ok {
                Ok(None)
            } else {
                Err("apex check fails".into())
            }
        }
    }
}

/// Whether a point of tree t is a pose of the chart space (tau > 0 on tails, v > 0 on sides).
fn cube_in_space(t: usize, p: &[f64; 3]) -> bool {
    !(t % 3 > 0 && p[0] <= 0.0) && !(t / 3 > 0 && p[2] <= 0.0)
}

/// Every (tree, leaf) whose closed box holds the pose of point p of tree t: in t (ties on split
/// planes by `pref`) and, for p on the boundary of its root box, in the trees across (the
/// slab z = +-8 and the tails tau = 1/8 share their faces; cube faces share their edges, where
/// q is the same vector, so F takes the same value).
pub fn cube_locate_all(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3]) -> Vec<(usize, usize)> {
    if !cube_in_space(t, p) {
        return Vec::new();
    }
    locate_across(trees, t, p, pref, true)
}

/// [`cube_locate_all`] for a point of the closed root box that may lie on an excluded plane
/// (tau = 0, v = 0): the leaves of the closed boxes holding it, in t and across.
pub fn cube_locate_closed(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3]) -> Vec<(usize, usize)> {
    locate_across(trees, t, p, pref, false)
}

fn locate_across(trees: &[Tree], t: usize, p: &[f64; 3], pref: &[i8; 3], in_space: bool) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    if let Some(j) = trees[t].locate(p, pref) {
        out.push((t, j));
    } else if in_space {
        return cube_locate_outside(trees, t, p);
    } else {
        return out;
    }
    let (face, part) = (t / 3, t % 3);
    let mut across: Vec<(usize, [f64; 3])> = Vec::new();
    match part {
        0 if p[0] == Z_SLAB => across.push((3 * face + 1, [1.0 / Z_SLAB, p[1], p[2]])),
        0 if p[0] == -Z_SLAB => across.push((3 * face + 2, [1.0 / Z_SLAB, p[1], p[2]])),
        1 | 2 if p[0] == 1.0 / Z_SLAB => across.push((3 * face, [if part == 1 { Z_SLAB } else { -Z_SLAB }, p[1], p[2]])),
        _ => {}
    }
    let q = face_point(face, p[1], p[2]);
    for (f2, &(c, s)) in CUBE_FACES.iter().enumerate() {
        if f2 == face || q[c] != s as f64 {
            continue;
        }
        let others: Vec<f64> = (0..3).filter(|&i| i != c).map(|i| q[i]).collect();
        across.push((3 * f2 + part, [p[0], others[0], others[1]]));
    }
    for (t2, p2) in across {
        if in_space && !cube_in_space(t2, &p2) {
            continue;
        }
        if let Some(j) = trees[t2].locate(&p2, &[0, 0, 0]) {
            out.push((t2, j));
        }
    }
    out
}

/// a / b for b > 0 or b < 0 (outward: each quotient is correctly rounded, one ulp out).
fn idiv(a: F64I, b: F64I) -> F64I {
    if b.contains_zero() {
        return F64I::ENTIRE;
    }
    let qs = [a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi];
    let lo = qs.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = qs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if lo.is_nan() || hi.is_nan() {
        return F64I::ENTIRE;
    }
    F64I::new(lo.next_down(), hi.next_up())
}

/// The leaves holding the pose of a point p outside the root box of its tree t (an enlarged
/// face of a monotone leaf): its coordinates in every other tree are enclosed in intervals (the
/// representative q / (s q_c) of face (c, s), a positive multiple of q, so F keeps its sign), and
/// a leaf counts only when its closed box holds the whole enclosure.
fn cube_locate_outside(trees: &[Tree], t: usize, p: &[f64; 3]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let z = match t % 3 {
        0 => F64I::point(p[0]),
        1 => idiv(F64I::ONE, F64I::point(p[0])),
        _ => idiv(F64I::ONE, F64I::point(p[0])).neg(),
    };
    let q = face_point(t / 3, p[1], p[2]);
    for (f2, &(c, s)) in CUBE_FACES.iter().enumerate() {
        let qc = q[c] * s as f64;
        if !(qc > 0.0) {
            continue;
        }
        let oth: Vec<F64I> = (0..3).filter(|&i| i != c).map(|i| idiv(F64I::point(q[i]), F64I::point(qc))).collect();
        let parts: Vec<(usize, F64I)> = if z.hi <= Z_SLAB && z.lo >= -Z_SLAB {
            vec![(0, z)]
        } else if z.lo >= Z_SLAB {
            vec![(1, idiv(F64I::ONE, z))]
        } else if z.hi <= -Z_SLAB {
            vec![(2, idiv(F64I::ONE, z.neg()))]
        } else {
            vec![]
        };
        for (part, x0) in parts {
            let t2 = 3 * f2 + part;
            if t2 == t {
                continue;
            }
            let enc = [x0, oth[0], oth[1]];
            let mid: [f64; 3] = std::array::from_fn(|k| 0.5 * (enc[k].lo + enc[k].hi));
            if (part > 0 && enc[0].lo <= 0.0) || (f2 > 0 && enc[2].lo <= 0.0) {
                continue;
            }
            if let Some(j) = trees[t2].locate(&mid, &[0, 0, 0]) {
                let (l, h, _) = &trees[t2].leaves[j];
                if (0..3).all(|k| enc[k].lo >= l[k] && enc[k].hi <= h[k]) {
                    out.push((t2, j));
                }
            }
        }
    }
    out
}

/// The pose (z, q normalised) of a point of tree t (for samples).
pub fn cube_pose(t: usize, p: &[f64; 3]) -> [f64; 4] {
    let z = match t % 3 {
        0 => p[0],
        1 => 1.0 / p[0],
        _ => -1.0 / p[0],
    };
    let q = face_point(t / 3, p[1], p[2]);
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    [z, q[0] / n, q[1] / n, q[2] / n]
}

/// One class of joined pieces of a cube-chart cover (the certificate's row type).
pub use crate::cert::aspects::CubeClass;

/// What a cube-chart cover proves.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CubeReport {
    pub leaves: usize,
    pub pieces: usize,
    pub joins: usize,
    /// Leaves per kind: P/N, monotone, C, A.
    pub kinds: [usize; 4],
    pub classes: Vec<CubeClass>,
    /// Per tree and leaf: the index in `classes` of its (sign -1, sign +1) pieces.
    #[serde(skip)]
    pub leaf_class: Vec<Vec<[Option<usize>; 2]>>,
    /// Work units of the leaf checks: in all, and of the most expensive leaf (0 when the leaves
    /// were not checked here).
    #[serde(skip)]
    pub work: [u64; 2],
}

/// The joins found at one point of certified sign s, in the s-piece `mine` of leaf `own`, that
/// lies in (or on the closure of, as `place` says) the leaves `hits`: their s-pieces are
/// joined to it (pairs pushed to `out`); a leaf of certified sign -s there is an error.
#[allow(clippy::too_many_arguments)]
fn joins_at(trees: &[Tree], piece_of: &[Vec<[Option<usize>; 2]>], own: (usize, usize), hits: Vec<(usize, usize)>, s: i8, mine: usize, place: &str, out: &mut Vec<(usize, usize)>) -> Result<(), String> {
    for (t2, j) in hits {
        if (t2, j) == own {
            continue;
        }
        if let LeafKind::Sign(s2) = trees[t2].leaves[j].2 {
            if s2 != s {
                return Err(format!("a point of certified sign {s} lies {place} a box of certified sign {s2}"));
            }
        }
        if let Some(theirs) = piece_of[t2][j][(s > 0) as usize] {
            if out.last() != Some(&(mine, theirs)) {
                out.push((mine, theirs));
            }
        }
    }
    Ok(())
}

/// Joins the pieces of checked leaves (`mono[t][i]`: the derivative sign of a monotone leaf).
/// Every join is at a point whose sign is certified by a leaf check, so no evaluation is needed:
/// a point of a closed P/N box has that box's sign; a point of the high (low) face of a monotone
/// leaf's enlarged box has sign d (-d). Such a point, of sign s, lies in the s-piece of every
/// other leaf whose closed box holds it (a P/N box of sign s, or a monotone leaf: the point is
/// in its enlarged box); a P/N box of sign -s there is a contradiction (error).
///
/// A monotone leaf's own faces are also sampled: there the sign is computed (certified point
/// enclosure, skipped when it contains 0) and the point joins the pieces of that sign of every
/// leaf holding it (both enlarged boxes hold it).
/// The joins are found per leaf in parallel ([`leaf_joins`]) and applied in leaf order.
pub fn join_cube(cp: &CubePolys, trees: &[Tree], mono: &[Vec<Option<i8>>]) -> Result<CubeReport, String> {
    let mut kinds = [0usize; 4];
    let mut piece_of: Vec<Vec<[Option<usize>; 2]>> = Vec::new();
    let mut sample: Vec<(usize, [f64; 3], i8, usize)> = Vec::new();
    for (t, tr) in trees.iter().enumerate() {
        let mut v = Vec::with_capacity(tr.leaves.len());
        for (li, (lo, hi, kind)) in tr.leaves.iter().enumerate() {
            let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
            let mut slots = [None, None];
            let signs: &[i8] = match kind {
                LeafKind::Sign(s) => {
                    kinds[0] += 1;
                    if *s > 0 { &[1] } else { &[-1] }
                }
                LeafKind::Monotone { .. } | LeafKind::FaceMonotone { .. } => {
                    kinds[1] += 1;
                    &[-1, 1]
                }
                LeafKind::CriticalFree => {
                    kinds[2] += 1;
                    &[]
                }
                LeafKind::Apex | LeafKind::Triple => {
                    kinds[3] += 1;
                    &[]
                }
                LeafKind::Outside => return Err("no O leaves in the cube chart".into()),
            };
            for &s in signs {
                slots[(s > 0) as usize] = Some(sample.len());
                sample.push((t, c, s, li));
            }
            v.push(slots);
        }
        piece_of.push(v);
    }
    // The joins of each leaf, found in parallel (chunks bound the memory) and applied in leaf
    // order, so the classes do not depend on the threads.
    let mut parent: Vec<usize> = (0..sample.len()).collect();
    let mut joins = 0usize;
    let all: Vec<(usize, usize)> = trees.iter().enumerate().flat_map(|(t, tr)| (0..tr.leaves.len()).map(move |i| (t, i))).collect();
    for chunk in all.chunks(JOIN_CHUNK) {
        use rayon::prelude::*;
        let found: Result<Vec<Vec<(usize, usize)>>, String> = chunk.par_iter().map(|&(t, i)| leaf_joins(cp, trees, mono, &piece_of, t, i)).collect();
        for (a, b) in found?.into_iter().flatten() {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra != rb {
                parent[ra] = rb;
                joins += 1;
            }
        }
    }
    let mut roots: std::collections::BTreeMap<usize, CubeClass> = Default::default();
    for pid in 0..sample.len() {
        let r = find(&mut parent, pid);
        let (t, c, s, li) = sample[pid];
        let e = roots.entry(r).or_insert(CubeClass { sign: s, pieces: 0, sample: cube_pose(t, &c), leaf: [t, li] });
        e.pieces += 1;
    }
    let mut order: Vec<(usize, CubeClass)> = roots.into_iter().collect();
    order.sort_by(|a, b| b.1.pieces.cmp(&a.1.pieces).then(a.0.cmp(&b.0)));
    let index: std::collections::HashMap<usize, usize> = order.iter().enumerate().map(|(i, (r, _))| (*r, i)).collect();
    let classes: Vec<CubeClass> = order.into_iter().map(|(_, c)| c).collect();
    let leaf_class = piece_of.iter().map(|v| v.iter().map(|sl| [sl[0].map(|p| index[&find(&mut parent, p)]), sl[1].map(|p| index[&find(&mut parent, p)])]).collect()).collect();
    Ok(CubeReport { leaves: trees.iter().map(|t| t.leaves.len()).sum(), pieces: sample.len(), joins, kinds, classes, leaf_class, work: [0, 0] })
}

/// Leaves per parallel batch of [`join_cube`] (the pairs of a batch are kept until applied).
const JOIN_CHUNK: usize = 4096;

/// The pairs of pieces joined at the sample points of leaf i of tree t (see [`join_cube`]).
fn leaf_joins(cp: &CubePolys, trees: &[Tree], mono: &[Vec<Option<i8>>], piece_of: &[Vec<[Option<usize>; 2]>], t: usize, i: usize) -> Result<Vec<(usize, usize)>, String> {
    let (lo, hi, kind) = &trees[t].leaves[i];
    let fr = [0.25, 0.5, 0.75];
    let mut out = Vec::new();
    // (axis, face coordinate, outward direction, sign there (0: evaluate), box spanned in
    // the others)
    let mut faces: Vec<(usize, f64, i8, i8, [f64; 3], [f64; 3])> = Vec::new();
    match kind {
        LeafKind::Sign(s) => {
            for k in 0..3 {
                faces.push((k, lo[k], -1, *s, *lo, *hi));
                faces.push((k, hi[k], 1, *s, *lo, *hi));
            }
        }
        LeafKind::Monotone { axis, enlarge } => {
            let d = mono[t][i].ok_or("a monotone leaf without its checked derivative sign")?;
            let (l, h) = cube_enlarged(t, lo, hi, *axis, *enlarge);
            faces.push((*axis, h[*axis], 1, d, l, h));
            faces.push((*axis, l[*axis], -1, -d, l, h));
            for k in 0..3 {
                faces.push((k, lo[k], -1, 0, *lo, *hi));
                faces.push((k, hi[k], 1, 0, *lo, *hi));
            }
        }
        LeafKind::FaceMonotone { .. } => {
            for k in 0..3 {
                faces.push((k, lo[k], -1, 0, *lo, *hi));
                faces.push((k, hi[k], 1, 0, *lo, *hi));
            }
        }
        _ => return Ok(out),
    }
    // Points of the box's edges on an excluded plane (tau = 0 or v = 0; not poses of the
    // chart): where the sign s of the polynomial there is certified nonzero, a
    // neighbourhood of the point has sign s, and its part in the chart is a half-ball
    // (connected) meeting the interior of every box that holds the point; so the
    // s-pieces of all leaves holding it are joined.
    let of = &cp.open[t];
    for a in (0..3).filter(|&a| of.excluded[a] && lo[a] == 0.0) {
        for k in (0..3).filter(|&k| k != a) {
            let b = 3 - a - k;
            for (x, dir) in [(lo[k], -1i8), (hi[k], 1)] {
                for fb in fr {
                    let mut p = [0.0; 3];
                    p[a] = 0.0;
                    p[k] = x;
                    p[b] = lo[b] + fb * (hi[b] - lo[b]);
                    let Some(s) = cp.point_sign(t, &p) else { continue };
                    let mine = piece_of[t][i][(s > 0) as usize].ok_or("a point of certified sign on the closure of a box of the other sign")?;
                    let mut pref = [0i8; 3];
                    pref[k] = dir;
                    let hits = cube_locate_closed(trees, t, &p, &pref);
                    joins_at(trees, piece_of, (t, i), hits, s, mine, "on the closure of", &mut out)?;
                }
            }
        }
    }
    // A monotone leaf's sign sets on its own side faces lie towards the ends of its axis:
    // sample those faces also near both ends (thin sign regions would be missed).
    let mono_axis = match kind {
        LeafKind::Monotone { axis, .. } | LeafKind::FaceMonotone { axis, .. } => Some(*axis),
        _ => None,
    };
    const NEAR_ENDS: [f64; 7] = [1.0 / 1024.0, 1.0 / 64.0, 0.25, 0.5, 0.75, 63.0 / 64.0, 1023.0 / 1024.0];
    for (k, x, dir, s0, l, h) in faces {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let fra: &[f64] = if s0 == 0 && mono_axis == Some(a) { &NEAR_ENDS } else { &fr };
        let frb: &[f64] = if s0 == 0 && mono_axis == Some(b) { &NEAR_ENDS } else { &fr };
        for &fa in fra {
            for &fb in frb {
                let mut p = [0.0; 3];
                p[k] = x;
                p[a] = l[a] + fa * (h[a] - l[a]);
                p[b] = l[b] + fb * (h[b] - l[b]);
                let s = if s0 != 0 {
                    s0
                } else {
                    match cp.point_sign(t, &p) {
                        Some(s) => s,
                        None => continue,
                    }
                };
                let mine = piece_of[t][i][(s > 0) as usize].ok_or("missing piece")?;
                let mut pref = [0i8; 3];
                pref[k] = dir;
                let hits = cube_locate_all(trees, t, &p, &pref);
                joins_at(trees, piece_of, (t, i), hits, s, mine, "in", &mut out)?;
            }
        }
    }
    Ok(out)
}

/// Checks every leaf (in parallel, within the work limits) and joins the pieces.
pub fn check_cube_cover(cp: &CubePolys, trees: &[Tree]) -> Result<CubeReport, LeafError> {
    check_cube_cover_within(cp, trees, &WorkBudget::default())
}

/// [`check_cube_cover`] within the limits of `budget`.
pub fn check_cube_cover_within(cp: &CubePolys, trees: &[Tree], budget: &WorkBudget) -> Result<CubeReport, LeafError> {
    use rayon::prelude::*;
    let mut mono = Vec::new();
    for (t, tr) in trees.iter().enumerate() {
        let res: Result<Vec<Option<i8>>, LeafError> = tr
            .leaves
            .par_iter()
            .enumerate()
            .map(|(i, (lo, hi, kind))| budget.run(|| format!("tree {t} leaf {i} [{lo:?}, {hi:?}]"), || check_cube_leaf(cp, t, lo, hi, *kind)))
            .collect();
        mono.push(res?);
    }
    let mut rep = join_cube(cp, trees, &mono)?;
    let (all, most) = budget.used();
    rep.work = [all, most];
    Ok(rep)
}

impl From<LeafError> for String {
    fn from(e: LeafError) -> String {
        e.to_string()
    }
}

/// What schema 2's trees mean (the `coordinates` text of its certificates).
pub const COORDINATES2: &str = "cube charts of the open hemisphere w > 0 (w = q4 in OM1, q1 in OM2; (qa, qb) = (q2, q3)): tree 3 f + p, face f: 0 top w = 1 with (u, v) = (qa, qb) in [-1, 1]^2; 1, 2: qa = +1, -1 with (u, v) = (qb, w) in [-1, 1] x [0, 1]; 3, 4: qb = +1, -1 with (u, v) = (qa, w); part p: 0 slab z in [-8, 8], 1 tail z = 1/tau, 2 tail z = -1/tau, tau in [0, 1/8]";

/// Checks a `rps3/aspects/2` certificate; Ok carries the summary and the report.
pub fn verify_cube_report(v: &Value) -> Result<(String, CubeReport), VerifyError> {
    let (h, cert) = read_typed::<CubeClass>(v, SCHEMA2, COORDINATES2)?;
    if cert.space != Space::Chart {
        return Err(mal("schema 2 covers the chart space only (space: \"chart\")"));
    }
    let roots: Vec<_> = (0..CUBE_TREES).map(cube_root).collect();
    let trees = read_trees(&cert.trees, &roots, true)?;
    let cp = CubePolys::new(&h.design, h.om).map_err(inv)?;
    let rep = check_cube_cover(&cp, &trees)?;
    check_claim(&h, cert.classes.as_ref(), &rep.classes)?;
    let text = format!(
        "aspects OM{} ({}): {{det A != 0}} in the paper's chart (z in R, open hemisphere) has at most {} connected components (cube charts: {} leaves, {} pieces, {} joins)",
        h.om.number(),
        super::input::design_text(&h.design),
        h.at_most,
        rep.leaves,
        rep.pieces,
        rep.joins
    );
    Ok((text, rep))
}

// ---- Blow-ups at the triple points (0, u0, 0), u0 in {0, +-1/sqrt3}, of the side faces (OM2) ----
//
// OM2's G vanishes to order 3 at the four equator points z = 0, q = (qa, qb, w) = (+-1, +-1/sqrt3,
// 0) (up to scale): side faces 1, 2 at (z, u, v) = (0, +-1/sqrt3, 0), and at the two points where
// the singular circle meets the equator, q = (0, +-1, 0): faces 3, 4 at (0, 0, 0). There the Hessian of G
// vanishes, so no C leaf can hold them. A `B` leaf blows up at the point p = (0, sigma y, 0),
// y = sqrt(1/3), computed exactly in Q(y) (coefficients a + b y, y^2 = 1/3): the order >= 3 is
// checked exactly (both a and b vanish), then the blown-up V / r^2 and W / r are enclosed in
// intervals and tested as for the apex, in 3D and, for the chart boundary, on the plane v = 0.

/// Poly3 from interval coefficients (exponent, enclosure).
fn poly3_from_intervals(n: [usize; 3], terms: &[([usize; 3], F64I)]) -> Poly3 {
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
fn shift_to_algebraic(p: &MPoly, sigma: i32) -> MPoly {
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
fn algebraic_blow_up(p: &MPoly, active: &[usize], j: usize, d0: usize, sigma: i32) -> Option<Poly3> {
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
fn weighted_blow_up(p: &MPoly, j: usize, side: i8, d0: u32, sigma: i32) -> Option<Poly3> {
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
fn dy_down(x: f64) -> f64 {
    ((x * 1099511627776.0).floor() / 1099511627776.0).min(x.next_down())
}
fn dy_up(x: f64) -> f64 {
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
fn check_weighted(t: &TriplePoint, u0: F64I, lo: &[f64; 3], hi: &[f64; 3]) -> bool {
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

/// The class of a pose (z, q = (qa, qb, w), w > 0) in a checked cube cover: the pose is moved to
/// a point of a face (f64 coordinates: the statement is about that exact point, within rounding
/// of the given pose), its leaf found, and the sign there certified (the leaf's, or a certified
/// point enclosure for a monotone leaf). None when the point is in a C/A/B leaf or its sign is
/// undecided.
pub fn cube_class_of(cp: &CubePolys, trees: &[Tree], rep: &CubeReport, z: f64, q: [f64; 3]) -> Option<(usize, i8)> {
    if !(q[2] > 0.0) {
        return None;
    }
    let (face, c) = if q[2] >= q[0].abs() && q[2] >= q[1].abs() {
        (0usize, 2usize)
    } else if q[0].abs() >= q[1].abs() {
        (if q[0] > 0.0 { 1 } else { 2 }, 0)
    } else {
        (if q[1] > 0.0 { 3 } else { 4 }, 1)
    };
    let sc = q[c].abs();
    let oth: Vec<f64> = (0..3).filter(|&i| i != c).map(|i| q[i] / sc).collect();
    let (part, x0) = if z.abs() <= Z_SLAB { (0, z) } else if z > 0.0 { (1, 1.0 / z) } else { (2, -1.0 / z) };
    let t = 3 * face + part;
    let p = [x0, oth[0], oth[1]];
    let j = trees[t].locate(&p, &[0, 0, 0])?;
    let s = match trees[t].leaves[j].2 {
        LeafKind::Sign(s) => s,
        LeafKind::Monotone { .. } => cp.point_sign(t, &p)?,
        _ => return None,
    };
    rep.leaf_class[t][j][(s > 0) as usize].map(|k| (k, s))
}
