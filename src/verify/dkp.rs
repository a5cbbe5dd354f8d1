//! Independent verification of DKP certificates (schemas `rps3/dkp/1`, `/2` and `/3`, see
//! `crate::cert::dkp` and docs/certificates.md).
//!
//! The checker rebuilds the equations from (g, h, rho) with `crate::robot`, proves the leg-sum
//! identity it relies on by exact reduction modulo N, encloses c = d sqrt3 / 6 with its own
//! integer square root, and re-runs every test with its own evaluation code: first in f64
//! outward-rounded intervals (fast), and where that does not decide, in exact rational interval
//! arithmetic (`super::exact`, a second big-number library). Nothing from `crate::solve` is used.
//!
//! Bounded work: the tree's depth and length and the number of solution boxes are limited (the
//! `MAX_*` constants below, refused as malformed beyond them); every number is one the file writes
//! (at most `input::MAX_DIGITS` digits), so the stack of pending boxes is at most the depth times
//! one box. [`Subject`] reads what a DKP certificate is about (design, mode, joint lengths)
//! strictly, for both DKP checkers.

use super::exact::{f64_of, f64_outer, from_rug, parse_q, sqrt3_enclosure, sqrt_bounds_bits, QI};
use super::input::{design_text, parse_rational};
use super::VerifyError;
use crate::cert::dkp::{DkpCertificate, TreeToken, DKP_SCHEMA, DKP_SCHEMA_V1, DKP_SCHEMA_V2};
use crate::interval::F64I;
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cell::Cell;

const NV: usize = 4;

/// Deepest split of the tree. Measured: 40 (certs/, schema 1), 31 (`rps3 solve --four-unknowns`
/// on the 402 points of tests/data/dkp_points.csv x 2 OMs), 58 (near-singular joint positions of
/// the rho1 = 3 slice), 110 (a schema-1 cell certificate in certs/slice_rho1_3_om2.json).
pub const MAX_TREE_DEPTH: usize = 512;
/// Most tree tokens. Measured: 4,807 (certs/), 9,223 (the 402 points), 37,167 (a schema-1 cell
/// certificate of certs/slice_rho1_3_om2.json).
pub const MAX_TREE_TOKENS: usize = 200_000;
/// Most solution boxes (the checks pair them: quadratic). At most 16 real solutions exist in a
/// mode (Table 1 has 16).
pub const MAX_SOLUTIONS: usize = 64;
/// Most tests that f64 does not decide and the exact arithmetic must: about 4 ms each at
/// ordinary joint lengths, 15 ms with 400-digit ones (f64 decides every test of the committed and
/// the 1,600 measured certificates; the MPFR stage's certificates near the OM1 DV need 402).
pub const MAX_EXACT_TESTS: usize = 600;

/// What a DKP certificate is about, read strictly from its header: the design (g, h exact
/// positive rationals written as "p" or "p/q"), the mode (1 or 2) with its unknowns, and the
/// joint lengths (exact positive rationals, no decimals or exponents). Everything the checker
/// derives starts from these, and the summary prints them.
pub(super) struct Subject {
    pub design: Design,
    pub om: Om,
    pub rho: [rug::Rational; 3],
}

/// The mode field of a certificate, read strictly (`input::read_om`: the integer 1 or 2), before
/// the typed reading would report a u8 overflow instead.
pub(super) fn read_mode(v: &serde_json::Value) -> Result<Om, VerifyError> {
    super::input::read_om(v, "om").map_err(|e| match e {
        VerifyError::Malformed(m) => malformed(format!("unknown operation mode: {m}")),
        other => other,
    })
}

impl Subject {
    pub(super) fn read(g: &str, h: &str, rho: &[String; 3], om: u8, unknowns: &[String; 4]) -> Result<Subject, VerifyError> {
        let design = Design::new(parse_rational(g, "g")?, parse_rational(h, "h")?).map_err(malformed)?;
        let om = Om::from_number(om).ok_or_else(|| malformed(format!("unknown operation mode: om must be 1 or 2, not {om}")))?;
        let mut lengths: [rug::Rational; 3] = Default::default();
        for (i, r) in rho.iter().enumerate() {
            lengths[i] = parse_rational(r, &format!("rho{}", i + 1))?;
            if lengths[i] <= 0 {
                return Err(malformed(format!("rho{} must be positive, not {r}", i + 1)));
            }
        }
        if unknowns.iter().map(String::as_str).ne(om.unknowns().iter().copied()) {
            return Err(invalid(format!("unknowns {unknowns:?} are not those of OM{}", om.number())));
        }
        Ok(Subject { design, om, rho: lengths })
    }
    /// "DKP OM1, g = 1, h = 1, rho = (39/10, 81/25, 81/25)": the claim's subject as checked.
    pub(super) fn text(&self) -> String {
        let [r1, r2, r3] = &self.rho;
        format!("DKP OM{}, {}, rho = ({r1}, {r2}, {r3})", self.om.number(), design_text(&self.design))
    }
}

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn invalid(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// One equation: polynomial terms (exact) minus an interval constant.
struct Equation {
    terms: Vec<([u32; NV], BigRational)>,
    minus: QI,
    // f64 copies for the fast path
    fterms: Vec<([u32; NV], F64I)>,
    fminus: F64I,
}

impl Equation {
    fn new(p: &MPoly, minus: QI) -> Equation {
        let terms: Vec<([u32; NV], BigRational)> =
            p.terms().map(|(e, c)| ([e[0], e[1], e[2], e[3]], from_rug(c))).collect();
        Equation::from_terms(terms, minus)
    }
    fn from_terms(terms: Vec<([u32; NV], BigRational)>, minus: QI) -> Equation {
        let fterms = terms.iter().map(|(e, c)| (*e, f64_of(c))).collect();
        let fminus = f64_outer(&minus);
        Equation { terms, minus, fterms, fminus }
    }
    fn derivative(&self, var: usize) -> Equation {
        let mut terms = Vec::new();
        for (e, c) in &self.terms {
            if e[var] > 0 {
                let mut e2 = *e;
                e2[var] -= 1;
                terms.push((e2, c * BigRational::from_integer(e[var].into())));
            }
        }
        Equation::from_terms(terms, QI::point(BigRational::zero()))
    }
    fn eval_f64(&self, bx: &[F64I; NV]) -> F64I {
        let mut acc = F64I::ZERO;
        for (e, c) in &self.fterms {
            let mut v = *c;
            for i in 0..NV {
                if e[i] > 0 {
                    v = v.mul(bx[i].powi(e[i]));
                }
            }
            acc = acc.add(v);
        }
        acc.sub(self.fminus)
    }
    fn eval_exact(&self, bx: &[QI; NV]) -> QI {
        let mut acc = QI::point(BigRational::zero());
        for (e, c) in &self.terms {
            let mut v = QI::point(c.clone());
            for i in 0..NV {
                if e[i] > 0 {
                    v = v.mul(&bx[i].powi(e[i]));
                }
            }
            acc = acc.add(&v);
        }
        acc.sub(&self.minus)
    }
}

/// The rebuilt instance: five equations and the Jacobian rows of the first four.
struct Instance {
    eqs: Vec<Equation>,
    /// The square system of the Krawczyk tests, as indices into `eqs`: (F1 - a, F2 - b, F3 - c, N)
    /// in schemas 1 and 2, (G1 - a, E, G3 - c, N) in schema 3 (the same zeros: on N = E = 0 the
    /// substitutions that make G_k from F_k are identities, and E = F1 + 2 F2 - (a + 2b) mod N).
    kraw: [usize; NV],
    grads: Vec<Vec<Equation>>,
    /// Q(q) - (a + 2b): E = 3 z^2 + qrest, so 3 z^2 = -qrest on solutions (narrowing of z).
    qrest: Equation,
    /// How many tests needed the exact arithmetic (f64 did not decide).
    exact_runs: Cell<usize>,
}

impl Instance {
    /// Runs a test in exact arithmetic, counted against [`MAX_EXACT_TESTS`].
    fn exact<T>(&self, test: impl FnOnce() -> T) -> T {
        self.exact_runs.set(self.exact_runs.get() + 1);
        test()
    }
    fn within_budget(&self) -> Result<(), VerifyError> {
        if self.exact_runs.get() > MAX_EXACT_TESTS {
            return Err(malformed(format!("more than {MAX_EXACT_TESTS} tests need exact arithmetic (f64 does not decide them): above the limit")));
        }
        Ok(())
    }
}

fn build_instance(design: &Design, om: Om, rho: &[rug::Rational; 3], kraw: [usize; NV]) -> Result<Instance, VerifyError> {
    let sys = dkp_system(design, om);
    // The leg-sum identity: F1 + 2 F2 - 3 z^2 - Q(q) is 0 modulo N (exact reduction).
    let mut z2 = MPoly::zero(NV);
    z2.add_term(vec![2, 0, 0, 0], rug::Rational::from(3));
    let lhs = &(&(&sys.f[0] + &sys.f[1].scale(&rug::Rational::from(2))) - &z2) - &sys.sum_q;
    if !sys.reduce_mod_n(&lhs).is_zero() {
        return Err(invalid("the leg-sum identity F1 + 2 F2 = 3 z^2 + Q(q) mod N does not hold for this design"));
    }
    let sq = |r: &rug::Rational| from_rug(r) * from_rug(r);
    let a = sq(&rho[0]);
    let two = BigRational::from_integer(2.into());
    let six = BigRational::from_integer(6.into());
    let b = (sq(&rho[1]) + sq(&rho[2])) / &two;
    let d = sq(&rho[1]) - sq(&rho[2]);
    let s3 = sqrt3_enclosure(192);
    let c = s3.scale(&(d / six));
    let e = &z2 + &sys.sum_q;
    let ab2 = &a + &b * &two;
    // Schema 2's G_k = F_k reduced modulo N (q2^2 -> 1 - the other squares) and the leg-sum
    // identity (z^2 -> ((a + 2b) - Q) / 3): equal to F_k on every solution.
    let ab2_rug = rug::Rational::from(&rug::Rational::from(&rho[0] * &rho[0]) + rug::Rational::from(&rho[1] * &rho[1]) + rug::Rational::from(&rho[2] * &rho[2]));
    let z2_image = {
        let q = crate::robot::reduce_mod_unit(&sys.sum_q, om);
        let t = &MPoly::constant(NV, ab2_rug) - &q;
        t.scale(&rug::Rational::from((1, 3)))
    };
    let g: Vec<MPoly> = sys.f.iter().map(|f| crate::robot::algebra::reduce_square(&crate::robot::reduce_mod_unit(f, om), 0, &z2_image)).collect();
    let eqs = vec![
        Equation::new(&sys.f[0], QI::point(a.clone())),
        Equation::new(&sys.f[1], QI::point(b.clone())),
        Equation::new(&sys.f[2], c.clone()),
        Equation::new(&sys.n, QI::point(BigRational::zero())),
        Equation::new(&e, QI::point(ab2.clone())),
        Equation::new(&g[0], QI::point(a)),
        Equation::new(&g[1], QI::point(b)),
        Equation::new(&g[2], c),
    ];
    let grads = eqs.iter().map(|q| (0..NV).map(|j| q.derivative(j)).collect()).collect();
    let qrest = Equation::new(&sys.sum_q, QI::point(ab2.clone()));
    Ok(Instance { eqs, kraw, grads, qrest, exact_runs: Cell::new(0) })
}

/// A box with both exact and f64 (outward) forms.
#[derive(Clone)]
struct VBox {
    q: [QI; NV],
    f: [F64I; NV],
}

impl VBox {
    fn new(q: [QI; NV]) -> VBox {
        let f = std::array::from_fn(|i| f64_outer(&q[i]));
        VBox { q, f }
    }
    fn inside(&self, o: &VBox) -> bool {
        (0..NV).all(|i| self.q[i].subset_of(&o.q[i]))
    }
    fn interiors_meet(&self, o: &VBox) -> bool {
        (0..NV).all(|i| self.q[i].lo < o.q[i].hi && o.q[i].lo < self.q[i].hi)
    }
}

fn parse_pair(p: &[String; 2], what: &str) -> Result<QI, VerifyError> {
    let lo = parse_q(&p[0]).map_err(|e| malformed(format!("{what}: {e}")))?;
    let hi = parse_q(&p[1]).map_err(|e| malformed(format!("{what}: {e}")))?;
    if lo >= hi {
        return Err(malformed(format!("{what}: empty or degenerate interval [{}, {}]", p[0], p[1])));
    }
    Ok(QI::new(lo, hi))
}

/// Passes of the narrowing of schema 2 (docs/certificates.md): each pass narrows z by E, then
/// q_1, q_2, q_3 (the three quaternion unknowns, in order) by N, each with the others as narrowed
/// so far. Every real solution in a box lies in its narrowing.
const NARROW_PASSES: usize = 2;

/// x intersected with {v : v^2 in t} (hull of the two signed pieces), f64 outward.
fn signed_sqrt_cut_f64(x: F64I, t: F64I) -> Option<F64I> {
    let s = t.sqrt()?;
    match (x.intersect(s), x.intersect(s.neg())) {
        (Some(p), Some(n)) => Some(p.hull(n)),
        (Some(p), None) => Some(p),
        (None, Some(n)) => Some(n),
        (None, None) => None,
    }
}

/// The same, exact: sqrt enclosed by `sqrt_bounds`.
fn signed_sqrt_cut_exact(x: &QI, t: &QI, bits: u64) -> Option<QI> {
    if t.hi.is_negative() {
        return None;
    }
    let lo_sq = if t.lo.is_positive() { t.lo.clone() } else { BigRational::zero() };
    let s = QI::new(sqrt_bounds_bits(&lo_sq, bits).0, sqrt_bounds_bits(&t.hi, bits).1);
    let cut = |a: &BigRational, b: &BigRational| -> Option<QI> {
        let lo = if x.lo > *a { x.lo.clone() } else { a.clone() };
        let hi = if x.hi < *b { x.hi.clone() } else { b.clone() };
        if lo <= hi { Some(QI::new(lo, hi)) } else { None }
    };
    let pos = cut(&s.lo, &s.hi);
    let neg = cut(&-s.hi.clone(), &-s.lo.clone());
    match (pos, neg) {
        (Some(p), Some(n)) => Some(QI::new(n.lo, p.hi)),
        (Some(p), None) => Some(p),
        (None, Some(n)) => Some(n),
        (None, None) => None,
    }
}

fn narrow_f64(inst: &Instance, b: &[F64I; NV]) -> Option<[F64I; NV]> {
    let mut b = *b;
    for _ in 0..NARROW_PASSES {
        let t = inst.qrest.eval_f64(&b).neg().div_pos(3.0);
        b[0] = signed_sqrt_cut_f64(b[0], t)?;
        for i in 1..NV {
            let mut t = F64I::ONE;
            for j in 1..NV {
                if j != i {
                    t = t.sub(b[j].sqr());
                }
            }
            b[i] = signed_sqrt_cut_f64(b[i], t)?;
        }
    }
    Some(b)
}

fn narrow_exact(inst: &Instance, b: &[QI; NV]) -> Option<[QI; NV]> {
    // square roots to 128 bits beyond the box's own resolution (its endpoints' denominators):
    // at least as tight as the producer's high-precision stage
    let bits = 128 + b.iter().map(|q| q.lo.denom().bits().max(q.hi.denom().bits())).max().unwrap_or(0);
    let mut b = b.clone();
    let three = BigRational::from_integer(3.into());
    let one = QI::point(BigRational::one());
    for _ in 0..NARROW_PASSES {
        let r = inst.qrest.eval_exact(&b);
        let t = QI::new(-r.hi / &three, -r.lo / &three);
        b[0] = signed_sqrt_cut_exact(&b[0], &t, bits)?;
        for i in 1..NV {
            let mut t = one.clone();
            for j in 1..NV {
                if j != i {
                    t = t.sub(&b[j].powi(2));
                }
            }
            b[i] = signed_sqrt_cut_exact(&b[i], &t, bits)?;
        }
    }
    Some(b)
}

/// An f64 interval as an exact rational interval.
fn q_of_f64(x: F64I) -> Option<QI> {
    Some(QI::new(BigRational::from_float(x.lo)?, BigRational::from_float(x.hi)?))
}

/// Schema 2 leaves: the box's narrowing (f64 first, then exact) passes `test_f64` / `test_exact`,
/// or is empty.
fn narrowed_leaf_holds(
    inst: &Instance,
    b: &VBox,
    test_f64: impl Fn(&[F64I; NV]) -> bool,
    test_exact: impl Fn(&[QI; NV]) -> bool,
) -> bool {
    match narrow_f64(inst, &b.f) {
        None => return true,
        Some(nf) => {
            if test_f64(&nf) {
                return true;
            }
        }
    }
    inst.exact(|| match narrow_exact(inst, &b.q) {
        None => true,
        Some(nq) => test_exact(&nq),
    })
}

/// Row `i` of the Krawczyk operator over the box `bf` (which must hold the center `y`) misses
/// `bf`'s coordinate i (f64 outward).
fn krawczyk_row_misses_f64(inst: &Instance, bf: &[F64I; NV], y: &[BigRational; NV], row: &[BigRational; NV], i: usize) -> bool {
    let yq: Vec<F64I> = y.iter().map(f64_of).collect();
    let yb: [F64I; NV] = std::array::from_fn(|d| yq[d]);
    let inside = (0..NV).all(|d| bf[d].lo <= yq[d].lo && yq[d].hi <= bf[d].hi);
    if !inside {
        return false;
    }
    let rf: Vec<F64I> = row.iter().map(f64_of).collect();
    let mut acc = yq[i];
    for k in 0..NV {
        acc = acc.sub(rf[k].mul(inst.eqs[inst.kraw[k]].eval_f64(&yb)));
    }
    for j in 0..NV {
        let mut m = if i == j { F64I::ONE } else { F64I::ZERO };
        for k in 0..NV {
            m = m.sub(rf[k].mul(inst.grads[inst.kraw[k]][j].eval_f64(bf)));
        }
        acc = acc.add(m.mul(bf[j].sub(yq[j])));
    }
    acc.hi < bf[i].lo || acc.lo > bf[i].hi
}

/// The same in exact arithmetic.
fn krawczyk_row_misses_exact(inst: &Instance, bq: &[QI; NV], y: &[BigRational; NV], row: &[BigRational; NV], i: usize) -> bool {
    if !(0..NV).all(|d| bq[d].lo <= y[d] && y[d] <= bq[d].hi) {
        return false;
    }
    let yq: [QI; NV] = std::array::from_fn(|d| QI::point(y[d].clone()));
    let mut acc = yq[i].clone();
    for k in 0..NV {
        acc = acc.sub(&inst.eqs[inst.kraw[k]].eval_exact(&yq).scale(&row[k]));
    }
    for j in 0..NV {
        let mut m = QI::point(if i == j { BigRational::one() } else { BigRational::zero() });
        for k in 0..NV {
            m = m.sub(&inst.grads[inst.kraw[k]][j].eval_exact(bq).scale(&row[k]));
        }
        acc = acc.add(&m.mul(&bq[j].sub(&yq[j])));
    }
    acc.hi < bq[i].lo || acc.lo > bq[i].hi
}

/// The centred form e(m) + sum_i de/dx_i(H) (X_i - m_i), H the hull of X and m (the mean value
/// theorem holds on H, which holds every segment from m to a point of X), misses 0 (f64 outward).
fn centred_misses_f64(eq: &Equation, grads: &[Equation], x: &[F64I; NV], m: &[BigRational; NV]) -> bool {
    let mf: [F64I; NV] = std::array::from_fn(|d| f64_of(&m[d]));
    let h: [F64I; NV] = std::array::from_fn(|d| x[d].hull(mf[d]));
    let mut acc = eq.eval_f64(&mf);
    for d in 0..NV {
        acc = acc.add(grads[d].eval_f64(&h).mul(x[d].sub(mf[d])));
    }
    !acc.contains_zero()
}

/// The same in exact arithmetic.
fn centred_misses_exact(eq: &Equation, grads: &[Equation], x: &[QI; NV], m: &[BigRational; NV]) -> bool {
    let mq: [QI; NV] = std::array::from_fn(|d| QI::point(m[d].clone()));
    let h: [QI; NV] = std::array::from_fn(|d| {
        let lo = if m[d] < x[d].lo { m[d].clone() } else { x[d].lo.clone() };
        let hi = if m[d] > x[d].hi { m[d].clone() } else { x[d].hi.clone() };
        QI::new(lo, hi)
    });
    let mut acc = eq.eval_exact(&mq);
    for d in 0..NV {
        acc = acc.add(&grads[d].eval_exact(&h).mul(&x[d].sub(&mq[d])));
    }
    !acc.contains_zero()
}

/// Natural extension misses 0 (fast path, then exact).
fn excludes(inst: &Instance, eq: &Equation, b: &VBox) -> bool {
    !eq.eval_f64(&b.f).contains_zero() || inst.exact(|| !eq.eval_exact(&b.q).contains_zero())
}

/// Centred form at the exact midpoint misses 0 (fast path, then exact).
fn excludes_centred(inst: &Instance, eq: &Equation, grads: &[Equation], b: &VBox) -> bool {
    let m: [BigRational; NV] = std::array::from_fn(|i| b.q[i].mid());
    // f64 path: the midpoint enclosed in a tiny interval is still a valid centre.
    let mf: [F64I; NV] = std::array::from_fn(|i| f64_of(&m[i]));
    let mut acc = eq.eval_f64(&mf);
    for i in 0..NV {
        acc = acc.add(grads[i].eval_f64(&b.f).mul(b.f[i].sub(mf[i])));
    }
    if !acc.contains_zero() {
        return true;
    }
    inst.exact(|| {
        let mq: [QI; NV] = std::array::from_fn(|i| QI::point(m[i].clone()));
        let mut acc = eq.eval_exact(&mq);
        for i in 0..NV {
            acc = acc.add(&grads[i].eval_exact(&b.q).mul(&b.q[i].sub(&mq[i])));
        }
        !acc.contains_zero()
    })
}

/// The Krawczyk operator misses the box in some coordinate (center: the exact midpoint).
fn krawczyk_excludes(inst: &Instance, b: &VBox, yy: &[[BigRational; NV]; NV]) -> bool {
    let y: [BigRational; NV] = std::array::from_fn(|i| b.q[i].mid());
    let kf = krawczyk_image_f64(inst, b, &y, yy);
    if (0..NV).any(|i| kf[i].hi < b.f[i].lo || kf[i].lo > b.f[i].hi) {
        return true;
    }
    let k = inst.exact(|| krawczyk_image_exact(inst, b, &y, yy));
    (0..NV).any(|i| k[i].hi < b.q[i].lo || k[i].lo > b.q[i].hi)
}

fn krawczyk_image_f64(inst: &Instance, b: &VBox, y: &[BigRational; NV], yy: &[[BigRational; NV]; NV]) -> Vec<F64I> {
    let yf: [F64I; NV] = std::array::from_fn(|i| f64_of(&y[i]));
    let yyf: [[F64I; NV]; NV] = std::array::from_fn(|i| std::array::from_fn(|j| f64_of(&yy[i][j])));
    let fy: Vec<F64I> = (0..NV).map(|k| inst.eqs[inst.kraw[k]].eval_f64(&yf)).collect();
    let jx: Vec<Vec<F64I>> = (0..NV).map(|k| (0..NV).map(|j| inst.grads[inst.kraw[k]][j].eval_f64(&b.f)).collect()).collect();
    (0..NV)
        .map(|i| {
            let mut acc = yf[i];
            for k in 0..NV {
                acc = acc.sub(yyf[i][k].mul(fy[k]));
            }
            for j in 0..NV {
                let mut m = if i == j { F64I::ONE } else { F64I::ZERO };
                for k in 0..NV {
                    m = m.sub(yyf[i][k].mul(jx[k][j]));
                }
                acc = acc.add(m.mul(b.f[j].sub(yf[j])));
            }
            acc
        })
        .collect()
}

fn krawczyk_image_exact(inst: &Instance, b: &VBox, y: &[BigRational; NV], yy: &[[BigRational; NV]; NV]) -> Vec<QI> {
    let yq: [QI; NV] = std::array::from_fn(|i| QI::point(y[i].clone()));
    let fy: Vec<QI> = (0..NV).map(|k| inst.eqs[inst.kraw[k]].eval_exact(&yq)).collect();
    let jx: Vec<Vec<QI>> = (0..NV).map(|k| (0..NV).map(|j| inst.grads[inst.kraw[k]][j].eval_exact(&b.q)).collect()).collect();
    (0..NV)
        .map(|i| {
            let mut acc = yq[i].clone();
            for k in 0..NV {
                acc = acc.sub(&fy[k].scale(&yy[i][k]));
            }
            for j in 0..NV {
                let mut m = QI::point(if i == j { BigRational::one() } else { BigRational::zero() });
                for k in 0..NV {
                    m = m.sub(&jx[k][j].scale(&yy[i][k]));
                }
                acc = acc.add(&m.mul(&b.q[j].sub(&yq[j])));
            }
            acc
        })
        .collect()
}

/// The Krawczyk test K(X) in int(X) with the recorded center y and preconditioner Y.
fn krawczyk(inst: &Instance, b: &VBox, y: &[BigRational; NV], yy: &[[BigRational; NV]; NV]) -> bool {
    let kf = krawczyk_image_f64(inst, b, y, yy);
    if (0..NV).all(|i| kf[i].interior_of(b.f[i])) {
        return true;
    }
    let k = inst.exact(|| krawczyk_image_exact(inst, b, y, yy));
    (0..NV).all(|i| k[i].interior_of(&b.q[i]))
}

fn mirror(b: &[QI; NV]) -> [QI; NV] {
    std::array::from_fn(|i| if i == 0 { b[0].clone() } else { QI::new(-b[i].hi.clone(), -b[i].lo.clone()) })
}

/// Checks a DKP certificate; Ok carries a one-line summary of what it proves.
pub fn verify(v: &serde_json::Value) -> Result<String, VerifyError> {
    let schema = v.get("schema").and_then(|s| s.as_str());
    if schema == Some(crate::cert::DKP_SCHEMA_V4) || schema == Some(crate::cert::DKP_SCHEMA_V5) {
        return super::dkp_reduced::verify(v);
    }
    read_mode(v)?;
    let cert: DkpCertificate =
        serde_json::from_value(v.clone()).map_err(|e| malformed(format!("not a DKP certificate: {e}")))?;
    verify_certificate(&cert)
}

/// Checks a DKP certificate of either kind.
pub fn verify_any(cert: &crate::cert::DkpCert) -> Result<String, VerifyError> {
    match cert {
        crate::cert::DkpCert::Search(c) => verify_certificate(c),
        crate::cert::DkpCert::Reduced(c) => super::dkp_reduced::verify_certificate(c),
    }
}

/// Checks a parsed DKP certificate.
pub fn verify_certificate(cert: &DkpCertificate) -> Result<String, VerifyError> {
    let schema3 = cert.schema == DKP_SCHEMA;
    let schema2 = schema3 || cert.schema == DKP_SCHEMA_V2;
    if !schema2 && cert.schema != DKP_SCHEMA_V1 {
        return Err(malformed(format!("schema {:?} is none of {DKP_SCHEMA:?}, {DKP_SCHEMA_V2:?}, {DKP_SCHEMA_V1:?}", cert.schema)));
    }
    let subject = Subject::read(&cert.g, &cert.h, &cert.rho, cert.om, &cert.unknowns)?;
    let (rho, h) = (&subject.rho, &subject.design.h);
    if cert.solutions.len() > MAX_SOLUTIONS {
        return Err(malformed(format!("{} solution boxes: above the limit of {MAX_SOLUTIONS}", cert.solutions.len())));
    }
    if cert.tree.len() > MAX_TREE_TOKENS {
        return Err(malformed(format!("a tree of {} tokens: above the limit of {MAX_TREE_TOKENS}", cert.tree.len())));
    }
    let inst = build_instance(&subject.design, subject.om, rho, if schema3 { [5, 4, 7, 3] } else { [0, 1, 2, 3] })?;

    // 1. The domain holds every real solution: |z| <= min rho_i + h, |q_i| <= 1.
    let domain: Vec<QI> = (0..NV).map(|i| parse_pair(&cert.domain[i], "domain")).collect::<Result<_, _>>()?;
    let zb = from_rug(rho.iter().min().expect("three")) + from_rug(h);
    if domain[0].lo > -zb.clone() || domain[0].hi < zb {
        return Err(invalid("the domain does not contain |z| <= min rho_i + h"));
    }
    let one = BigRational::one();
    for d in &domain[1..] {
        if d.lo > -one.clone() || d.hi < one {
            return Err(invalid("the domain does not contain [-1, 1] for a quaternion coordinate"));
        }
    }

    // 2. Solution boxes: Krawczyk, disjoint interiors, mirror pairs.
    let n = cert.solutions.len();
    let mut sols: Vec<VBox> = Vec::with_capacity(n);
    for (j, s) in cert.solutions.iter().enumerate() {
        let q: [QI; NV] = {
            let v: Vec<QI> = (0..NV).map(|i| parse_pair(&s.bx[i], "solution box")).collect::<Result<_, _>>()?;
            std::array::from_fn(|i| v[i].clone())
        };
        let b = VBox::new(q);
        let y: [BigRational; NV] = {
            let v: Vec<BigRational> = s.center.iter().map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
            std::array::from_fn(|i| v[i].clone())
        };
        if !(0..NV).all(|i| b.q[i].lo <= y[i] && y[i] <= b.q[i].hi) {
            return Err(invalid(format!("solution {j}: the Krawczyk center is not in the box")));
        }
        let mut yy: [[BigRational; NV]; NV] = std::array::from_fn(|_| std::array::from_fn(|_| BigRational::zero()));
        for r in 0..NV {
            for c in 0..NV {
                yy[r][c] = parse_q(&s.precond[r][c]).map_err(malformed)?;
            }
        }
        if !krawczyk(&inst, &b, &y, &yy) {
            return Err(invalid(format!("solution {j}: the Krawczyk test fails")));
        }
        inst.within_budget()?;
        sols.push(b);
    }
    for j in 0..n {
        for k in j + 1..n {
            if sols[j].interiors_meet(&sols[k]) {
                return Err(invalid(format!("solution boxes {j} and {k} overlap")));
            }
        }
        let m = cert.solutions[j].mirror;
        if m >= n || m == j || cert.solutions[m].mirror != j || mirror(&sols[j].q) != sols[m].q {
            return Err(invalid(format!("solution {j}: its mirror (q -> -q) is not solution {m}")));
        }
    }

    // 3. The tree tiles the domain; every leaf is excluded or inside a solution box.
    let tokens: Vec<TreeToken> = cert.tree.iter().map(|t| TreeToken::decode(t).map_err(malformed)).collect::<Result<_, _>>()?;
    let root = VBox::new(std::array::from_fn(|i| domain[i].clone()));
    let mut pos = 0usize;
    let mut leaves = 0usize;
    // explicit stack of boxes still to be covered, in preorder, with their depths
    let mut stack: Vec<(VBox, usize)> = vec![(root, 0)];
    while let Some((b, depth)) = stack.pop() {
        inst.within_budget()?;
        let tok = tokens.get(pos).ok_or_else(|| invalid("the tree ends before the domain is covered"))?;
        pos += 1;
        match tok {
            TreeToken::Split(d, v) => {
                if *d >= NV {
                    return Err(malformed(format!("split on unknown {d}")));
                }
                let at = parse_q(v).map_err(malformed)?;
                if !(b.q[*d].lo < at && at < b.q[*d].hi) {
                    return Err(invalid(format!("split point {v} outside the box")));
                }
                if depth >= MAX_TREE_DEPTH {
                    return Err(malformed(format!("the tree is deeper than the limit of {MAX_TREE_DEPTH} splits")));
                }
                let mut lo = b.q.clone();
                let mut hi = b.q.clone();
                lo[*d] = QI::new(b.q[*d].lo.clone(), at.clone());
                hi[*d] = QI::new(at, b.q[*d].hi.clone());
                stack.push((VBox::new(hi), depth + 1));
                stack.push((VBox::new(lo), depth + 1));
            }
            TreeToken::Excluded(e) => {
                let eq = inst.eqs.get(*e).ok_or_else(|| malformed(format!("no equation {e}")))?;
                if !excludes(&inst, eq, &b) {
                    return Err(invalid(format!("leaf {pos}: equation {e} does not exclude its box")));
                }
                leaves += 1;
            }
            TreeToken::ExcludedCentred(e) => {
                let eq = inst.eqs.get(*e).ok_or_else(|| malformed(format!("no equation {e}")))?;
                if !excludes_centred(&inst, eq, &inst.grads[*e], &b) {
                    return Err(invalid(format!("leaf {pos}: the centred form of equation {e} does not exclude its box")));
                }
                leaves += 1;
            }
            TreeToken::ExcludedKrawczyk(entries) => {
                let v: Vec<BigRational> = entries.iter().map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
                let yy: [[BigRational; NV]; NV] = std::array::from_fn(|i| std::array::from_fn(|j| v[4 * i + j].clone()));
                if !krawczyk_excludes(&inst, &b, &yy) {
                    return Err(invalid(format!("leaf {pos}: the Krawczyk operator does not exclude its box")));
                }
                leaves += 1;
            }
            TreeToken::Covered(j) => {
                let s = sols.get(*j).ok_or_else(|| malformed(format!("no solution box {j}")))?;
                if !b.inside(s) {
                    return Err(invalid(format!("leaf {pos}: not inside solution box {j}")));
                }
                leaves += 1;
            }
            t @ (TreeToken::NarrowEmpty | TreeToken::NarrowExcluded(_) | TreeToken::NarrowCovered(_) | TreeToken::NarrowKrawczyk(..) | TreeToken::NarrowCentred(..)) => {
                if !schema2 {
                    return Err(malformed(format!("leaf {pos}: narrowed leaves need schema {DKP_SCHEMA_V2} or later")));
                }
                if matches!(t, TreeToken::NarrowCentred(..)) && !schema3 {
                    return Err(malformed(format!("leaf {pos}: narrowed centred leaves need schema {DKP_SCHEMA}")));
                }
                let ok = match t {
                    TreeToken::NarrowEmpty => narrowed_leaf_holds(&inst, &b, |_| false, |_| false),
                    TreeToken::NarrowExcluded(e) => {
                        let eq = inst.eqs.get(*e).ok_or_else(|| malformed(format!("no equation {e}")))?;
                        narrowed_leaf_holds(&inst, &b, |nf| !eq.eval_f64(nf).contains_zero(), |nq| !eq.eval_exact(nq).contains_zero())
                    }
                    TreeToken::NarrowCovered(j) => {
                        let s = sols.get(*j).ok_or_else(|| malformed(format!("no solution box {j}")))?;
                        let inside_q = |nq: &[QI; NV]| (0..NV).all(|d| nq[d].subset_of(&s.q[d]));
                        narrowed_leaf_holds(
                            &inst,
                            &b,
                            |nf| (0..NV).all(|d| q_of_f64(nf[d]).is_some_and(|q| q.subset_of(&s.q[d]))),
                            inside_q,
                        )
                    }
                    TreeToken::NarrowKrawczyk(i, v) => {
                        if *i >= NV {
                            return Err(malformed(format!("leaf {pos}: Krawczyk row {i}")));
                        }
                        let v: Vec<BigRational> = v.iter().map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
                        let y: [BigRational; NV] = std::array::from_fn(|d| v[d].clone());
                        let row: [BigRational; NV] = std::array::from_fn(|d| v[NV + d].clone());
                        narrowed_leaf_holds(
                            &inst,
                            &b,
                            |nf| krawczyk_row_misses_f64(&inst, nf, &y, &row, *i),
                            |nq| krawczyk_row_misses_exact(&inst, nq, &y, &row, *i),
                        )
                    }
                    TreeToken::NarrowCentred(e, m) => {
                        let eq = inst.eqs.get(*e).ok_or_else(|| malformed(format!("no equation {e}")))?;
                        let grads = &inst.grads[*e];
                        let m: Vec<BigRational> = m.iter().map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
                        let m: [BigRational; NV] = std::array::from_fn(|d| m[d].clone());
                        narrowed_leaf_holds(&inst, &b, |nf| centred_misses_f64(eq, grads, nf, &m), |nq| centred_misses_exact(eq, grads, nq, &m))
                    }
                    _ => false,
                };
                if !ok {
                    return Err(invalid(format!("leaf {pos}: the narrowed test {} does not hold on its box", t.encode())));
                }
                leaves += 1;
            }
        }
    }
    inst.within_budget()?;
    if pos != tokens.len() {
        return Err(invalid("the tree has tokens left after the domain is covered"));
    }

    // 4. The claim.
    if cert.claim.real_solutions != n || cert.claim.poses.checked_mul(2) != Some(n) {
        return Err(invalid(format!(
            "the claim ({} real solutions, {} poses) is not what the boxes prove ({n} real solutions, {} poses)",
            cert.claim.real_solutions,
            cert.claim.poses,
            n / 2
        )));
    }
    Ok(format!("{}: exactly {} real solutions = {} poses ({} leaves checked)", subject.text(), n, n / 2, leaves))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A test that f64 cannot decide and the exact arithmetic can: N = q2^2 + q3^2 + q4^2 - 1 > 0
    /// on a box whose q2 starts at 1 + 2^-80 (which rounds down to 1 in f64).
    #[test]
    fn exact_tests_beyond_the_budget_are_refused() {
        let rho = [rug::Rational::from((39, 10)), rug::Rational::from((81, 25)), rug::Rational::from((81, 25))];
        let inst = build_instance(&Design::unit(), Om::One, &rho, [5, 4, 7, 3]).unwrap();
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let above_one = BigRational::one() + BigRational::new(1.into(), num_bigint::BigInt::from(1) << 80);
        let b = VBox::new([QI::new(q(-1, 1), q(1, 1)), QI::new(above_one, q(2, 1)), QI::new(q(0, 1), q(1, 2)), QI::new(q(0, 1), q(1, 2))]);
        let n = &inst.eqs[3];
        assert!(n.eval_f64(&b.f).contains_zero(), "f64 must not decide this test");
        for _ in 0..MAX_EXACT_TESTS {
            assert!(excludes(&inst, n, &b));
        }
        assert!(inst.within_budget().is_ok());
        assert!(excludes(&inst, n, &b));
        match inst.within_budget() {
            Err(VerifyError::Malformed(m)) => assert!(m.contains(&format!("more than {MAX_EXACT_TESTS} tests need exact arithmetic")), "{m}"),
            other => panic!("{other:?}"),
        }
    }
}
