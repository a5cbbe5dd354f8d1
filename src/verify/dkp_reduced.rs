//! Independent verification of reduced DKP certificates (schema `rps3/dkp/5`, see
//! `crate::cert::dkp_reduced` and docs/certificates.md).
//!
//! The checker derives the reduction itself, exactly, from the geometry (`crate::robot` and the
//! polynomial normal form `algebra::reduce_square`): it reduces F1, F3 and the leg sum modulo
//! v^2 = 1 - u^2 - w^2 and z^2 = ((a + 2b) - T) / 3 for the roles the certificate names, checks the
//! shape G1 - a = alpha z u v + R1(w^2, u^2), G3 = w (beta z u + v M(w^2, u^2)) with alpha, beta
//! nonzero, builds C1 and C3 with its own big-rational arithmetic (num-rational), and re-runs every
//! leaf and Krawczyk test: first in outward-rounded f64 intervals (fast), where that does not
//! decide in outward-rounded MPFR at a precision taken from the certificate's numbers, and only
//! where that does not decide either, in exact rational interval arithmetic (`super::exact`) — one
//! formula for all three ([`Forms`] over [`Enclosure`]). Nothing from `crate::solve` is used. Why
//! the count is 4 per solution box: docs/certificates.md ("schema 5").
//!
//! Bounded work: the trees' depth and length and the number of boxes are limited (the `MAX_*`
//! constants below, refused as malformed beyond them); with a bounded depth the boxes' numbers
//! stay bounded, and the stack of pending boxes holds at most one box per level.

use super::dkp::{expect_schema, read_mode, Subject};
use super::exact::{from_rug, mpfr_precision, parse_q, Enclosure, Passes, QI};
use super::VerifyError;
use crate::cert::dkp_reduced::{ReducedDkpCertificate, DKP_SCHEMA_V5};
use crate::interval::{MpfrI, F64I};
use crate::poly::MPoly;
use crate::robot::{algebra, dkp_system, Design, Om};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::BTreeMap;

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn invalid(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// A polynomial in (W, U) with exact coefficients.
#[derive(Clone, Debug, Default, PartialEq)]
struct Bi(BTreeMap<(u32, u32), BigRational>);

impl Bi {
    fn c(x: BigRational) -> Bi {
        let mut m = BTreeMap::new();
        if !x.is_zero() {
            m.insert((0, 0), x);
        }
        Bi(m)
    }
    fn mono(i: u32, j: u32, x: BigRational) -> Bi {
        let mut m = BTreeMap::new();
        m.insert((i, j), x);
        Bi(m)
    }
    fn add(&self, o: &Bi) -> Bi {
        let mut m = self.0.clone();
        for (k, v) in &o.0 {
            let e = m.entry(*k).or_insert_with(BigRational::zero);
            *e += v;
            if e.is_zero() {
                m.remove(k);
            }
        }
        Bi(m)
    }
    fn scale(&self, k: &BigRational) -> Bi {
        Bi(self.0.iter().filter(|_| !k.is_zero()).map(|(e, v)| (*e, v * k)).collect())
    }
    fn sub(&self, o: &Bi) -> Bi {
        self.add(&o.scale(&-BigRational::one()))
    }
    fn mul(&self, o: &Bi) -> Bi {
        let mut r = Bi::default();
        for ((i, j), a) in &self.0 {
            for ((k, l), b) in &o.0 {
                r = r.add(&Bi::mono(i + k, j + l, a * b));
            }
        }
        r
    }
    fn deriv(&self, var: usize) -> Bi {
        let mut r = Bi::default();
        for ((i, j), a) in &self.0 {
            let k = if var == 0 { *i } else { *j };
            if k > 0 {
                let (i2, j2) = if var == 0 { (i - 1, *j) } else { (*i, j - 1) };
                r = r.add(&Bi::mono(i2, j2, a * BigRational::from_integer(k.into())));
            }
        }
        r
    }
}

/// The reduced instance rebuilt from the geometry.
struct Reduced {
    c1: Bi,
    c3: Bi,
    grads: [[Bi; 2]; 2],
    /// (d/dW d/dW, d/dW d/dU, d/dU d/dU) of each equation.
    hess: [[Bi; 3]; 2],
    zsq: Bi,
    r1: Bi,
    m: Bi,
    alpha_sq: BigRational,
    beta_sq: BigRational,
    two_beta_over_alpha: BigRational,
    c2: BigRational,
    alpha: BigRational,
    beta: BigRational,
    /// rho2 = rho3: the 2D equations are (L, K), and C1(0, U) on the line W = 0 is searched too.
    c_zero: bool,
    line: Bi,
    line_d: Bi,
}

fn unknown_index(om: Om, name: &str) -> Option<usize> {
    om.unknowns().iter().position(|n| *n == name).filter(|&i| i > 0)
}

fn build(design: &Design, om: Om, rho: &[rug::Rational; 3], roles: [usize; 3]) -> Result<Reduced, VerifyError> {
    let [u, v, w] = roles;
    let sys = dkp_system(design, om);
    let n = 4;
    let mut unit_rest = MPoly::one(n);
    for k in [u, w] {
        let mut e = vec![0u32; n];
        e[k] = 2;
        unit_rest.add_term(e, rug::Rational::from(-1));
    }
    let mut z2 = MPoly::zero(n);
    z2.add_term(vec![2, 0, 0, 0], rug::Rational::from(3));
    let sum = algebra::sub(&algebra::add(&sys.f[0], &algebra::scale(&sys.f[1], &rug::Rational::from(2))), &z2);
    let t = algebra::reduce_square(&sum, v, &unit_rest);
    let sq = |r: &rug::Rational| rug::Rational::from(r * r);
    let a = sq(&rho[0]);
    let b = rug::Rational::from(sq(&rho[1]) + sq(&rho[2])) / 2u32;
    let d = rug::Rational::from(sq(&rho[1]) - sq(&rho[2]));
    let ab2 = rug::Rational::from(&a + rug::Rational::from(&b * 2u32));
    // z^2 -> (ab2 - T) / 3
    let zimg = algebra::scale(&algebra::sub(&MPoly::constant(n, ab2.clone()), &t), &rug::Rational::from((1, 3)));
    let reduce = |p: &MPoly| algebra::reduce_square(&algebra::reduce_square(p, v, &unit_rest), 0, &zimg);
    let g1 = algebra::sub(&reduce(&sys.f[0]), &MPoly::constant(n, a.clone()));
    let g3 = reduce(&sys.f[2]);
    let shape = |m: &str| invalid(format!("the reduced form does not hold for roles u, v, w = {}: {m}", roles.map(|i| om.unknowns()[i]).join(", ")));
    // T in u^2 only
    let mut zsq = Bi::c(from_rug(&ab2) / BigRational::from_integer(3.into()));
    for (e, c) in t.terms() {
        if (0..n).any(|k| k != u && e[k] != 0) || e[u] % 2 != 0 {
            return Err(shape("the leg sum involves more than u^2"));
        }
        zsq = zsq.sub(&Bi::mono(0, e[u] / 2, from_rug(c) / BigRational::from_integer(3.into())));
    }
    let mut alpha = BigRational::zero();
    let mut r1 = Bi::default();
    for (e, c) in g1.terms() {
        if e[0] == 1 && e[u] == 1 && e[v] == 1 && e[w] == 0 {
            alpha = from_rug(c);
        } else if e[0] == 0 && e[v] == 0 && e[u] % 2 == 0 && e[w] % 2 == 0 {
            r1 = r1.add(&Bi::mono(e[w] / 2, e[u] / 2, from_rug(c)));
        } else {
            return Err(shape("G1 has a term outside alpha z u v + R1(w^2, u^2)"));
        }
    }
    let mut beta = BigRational::zero();
    let mut m = Bi::default();
    for (e, c) in g3.terms() {
        if e[0] == 1 && e[u] == 1 && e[w] == 1 && e[v] == 0 {
            beta = from_rug(c);
        } else if e[0] == 0 && e[v] == 1 && e[u] % 2 == 0 && e[w] % 2 == 1 {
            m = m.add(&Bi::mono((e[w] - 1) / 2, e[u] / 2, from_rug(c)));
        } else {
            return Err(shape("G3 has a term outside w (beta z u + v M(w^2, u^2))"));
        }
    }
    if alpha.is_zero() || beta.is_zero() {
        return Err(shape("alpha or beta is zero"));
    }
    let d = from_rug(&d);
    let c_zero = d.is_zero();
    let c2 = &d * &d / BigRational::from_integer(12.into());
    let one = BigRational::one();
    let vv = Bi::c(one.clone()).sub(&Bi::mono(1, 0, one.clone())).sub(&Bi::mono(0, 1, one.clone()));
    let pq = Bi::mono(0, 1, one.clone()).mul(&zsq);
    let alpha_sq = &alpha * &alpha;
    let beta_sq = &beta * &beta;
    let two_beta_over_alpha = BigRational::from_integer(2.into()) * &beta / &alpha;
    let c1 = pq.mul(&vv).scale(&alpha_sq).sub(&r1.mul(&r1));
    let k3 = pq.scale(&beta_sq).sub(&r1.mul(&m).scale(&two_beta_over_alpha)).add(&vv.mul(&m).mul(&m));
    let c3 = Bi::mono(1, 0, one).mul(&k3).sub(&Bi::c(c2.clone()));
    let line = Bi(c1.0.iter().filter(|((i, _), _)| *i == 0).map(|(k, v)| (*k, v.clone())).collect());
    let line_d = line.deriv(1);
    // c = 0: L = beta R1 - alpha V M, K = beta^2 U Zsq - V M^2 in place of (C1, C3)
    let (c1, c3) = if c_zero { (r1.scale(&beta).sub(&vv.mul(&m).scale(&alpha)), pq.scale(&beta_sq).sub(&vv.mul(&m).mul(&m))) } else { (c1, c3) };
    let grads = [[c1.deriv(0), c1.deriv(1)], [c3.deriv(0), c3.deriv(1)]];
    let hess = [0, 1].map(|k| [grads[k][0].deriv(0), grads[k][0].deriv(1), grads[k][1].deriv(1)]);
    Ok(Reduced { c1, c3, grads, hess, zsq, r1, m, alpha_sq, beta_sq, two_beta_over_alpha, c2, alpha, beta, c_zero, line, line_d })
}


/// Deepest split of the 2D tree and of the line tree. Measured: 16 (certs/), 32 (`rps3 batch` on
/// tests/data/dkp_points.csv, 402 points x 2 OMs), 56 (near-singular joint positions of the
/// rho1 = 3 slice); the producer stops near width 1e-9. A midpoint split adds one bit to the
/// box's numbers, so the depth also bounds their size, and the stack of pending boxes holds at
/// most one box per level (memory linear in the depth, not quadratic in the tokens).
pub const MAX_REDUCED_DEPTH: usize = 256;
/// Most tokens of the 2D tree, and of the line tree. Measured: 791 (batch), 533 (near-singular);
/// the producer's own budget is 20,000 boxes.
pub const MAX_REDUCED_TOKENS: usize = 100_000;
/// Most solution boxes, and most line roots. Each box holds 4 (or 8) real solutions and there
/// are at most 16; measured: 4 boxes, 2 roots.
pub const MAX_REDUCED_SOLUTIONS: usize = 16;
/// Most tests that f64 does not decide and MPFR must (well under 1 ms each). f64 decides every
/// test of the committed and the 870 measured certificates.
pub const MAX_REDUCED_MPFR_TESTS: usize = 1_000;
/// Most tests that neither f64 nor MPFR decides and the exact arithmetic must: under 1 ms each on
/// the Table 1 certificates, up to 80 ms (a Krawczyk leaf) with 400-digit joint lengths, 0.3 s for
/// a solution box with 1,500-digit free data. No certificate the solver writes needs one.
pub const MAX_REDUCED_EXACT_TESTS: usize = 10;

/// A polynomial in (W, U) with coefficients enclosed in the interval type I.
struct Poly2<I> {
    terms: Vec<(u32, u32, I)>,
    degrees: (u32, u32),
}

impl<I: Enclosure> Poly2<I> {
    fn of(p: &Bi, ctx: &I::Ctx) -> Poly2<I> {
        let mut terms: Vec<(u32, u32, I)> = p.0.iter().map(|((i, j), c)| (*i, *j, I::of(c, ctx))).collect();
        if terms.is_empty() {
            // the zero polynomial, as one term: eval always has a first term
            terms.push((0, 0, I::of(&BigRational::zero(), ctx)));
        }
        let degrees = terms.iter().fold((0, 0), |(a, b), (i, j, _)| (a.max(*i), b.max(*j)));
        Poly2 { terms, degrees }
    }
    /// The natural interval extension over the box (W, U).
    fn eval(&self, b: &[I; 2]) -> I {
        let powers = |x: &I, n: u32| -> Vec<I> { (0..=n).map(|k| x.powi(k)).collect() };
        let (pw, pu) = (powers(&b[0], self.degrees.0), powers(&b[1], self.degrees.1));
        let mut terms = self.terms.iter().map(|(i, j, c)| pw[*i as usize].mul(&pu[*j as usize]).scale_by(c));
        let first = terms.next().expect("at least one term");
        terms.fold(first, |acc, t| acc.add(&t))
    }
}

/// The reduced instance's forms in one interval type: outward f64, outward MPFR or exact.
struct Forms<I: Enclosure> {
    ctx: I::Ctx,
    /// C1, C3 (L, K when c = 0).
    eqs: [Poly2<I>; 2],
    grads: [[Poly2<I>; 2]; 2],
    /// (d/dW d/dW, d/dW d/dU, d/dU d/dU) of each equation.
    hess: [[Poly2<I>; 3]; 2],
    zsq: Poly2<I>,
    r1: Poly2<I>,
    m: Poly2<I>,
    /// C1(0, U) and its derivative (the line W = 0, c = 0 only).
    line: Poly2<I>,
    line_d: Poly2<I>,
    alpha_sq: I,
    beta_sq: I,
    two_beta_over_alpha: I,
    c2: I,
    alpha: I,
    beta: I,
    zero: I,
    one: I,
    two: I,
    half: I,
    c_zero: bool,
}

impl<I: Enclosure> Forms<I> {
    fn of(r: &Reduced, ctx: I::Ctx) -> Forms<I> {
        let q = |x: &BigRational| I::of(x, &ctx);
        let p = |b: &Bi| Poly2::of(b, &ctx);
        Forms {
            eqs: [p(&r.c1), p(&r.c3)],
            grads: r.grads.each_ref().map(|g| g.each_ref().map(p)),
            hess: r.hess.each_ref().map(|h| h.each_ref().map(p)),
            zsq: p(&r.zsq),
            r1: p(&r.r1),
            m: p(&r.m),
            line: p(&r.line),
            line_d: p(&r.line_d),
            alpha_sq: q(&r.alpha_sq),
            beta_sq: q(&r.beta_sq),
            two_beta_over_alpha: q(&r.two_beta_over_alpha),
            c2: q(&r.c2),
            alpha: q(&r.alpha),
            beta: q(&r.beta),
            zero: q(&BigRational::zero()),
            one: q(&BigRational::one()),
            two: q(&BigRational::from_integer(2.into())),
            half: q(&BigRational::new(1.into(), 2.into())),
            c_zero: r.c_zero,
            ctx,
        }
    }
    fn v(&self, b: &[I; 2]) -> I {
        self.one.sub(&b[0]).sub(&b[1])
    }
    /// The structured form (the same formula as the producer's).
    fn structured(&self, b: &[I; 2], k: usize) -> I {
        let v = self.v(b);
        let pq = b[1].mul(&self.zsq.eval(b));
        let r1 = self.r1.eval(b);
        if self.c_zero {
            let m = self.m.eval(b);
            return if k == 0 { r1.scale_by(&self.beta).sub(&v.mul(&m).scale_by(&self.alpha)) } else { pq.scale_by(&self.beta_sq).sub(&v.mul(&m.powi(2))) };
        }
        if k == 0 {
            return pq.mul(&v).scale_by(&self.alpha_sq).sub(&r1.powi(2));
        }
        let m = self.m.eval(b);
        let k3 = pq.scale_by(&self.beta_sq).sub(&r1.mul(&m).scale_by(&self.two_beta_over_alpha)).add(&v.mul(&m.powi(2)));
        b[0].mul(&k3).sub(&self.c2)
    }
    /// Centred form C_k(m) + sum_d dC_k/dx_d(X) (X_d - m_d), m in X.
    fn centred(&self, b: &[I; 2], k: usize, m: &[I; 2]) -> I {
        let mut acc = self.eqs[k].eval(m);
        for d in 0..2 {
            acc = acc.add(&self.grads[k][d].eval(b).mul(&b[d].sub(&m[d])));
        }
        acc
    }
    /// Taylor form C(m) + grad C(m) . d + (H00 d0^2 + 2 H01 d0 d1 + H11 d1^2) / 2, d = X - m,
    /// H over X (Taylor's theorem on the segment from m, inside the convex box).
    fn taylor(&self, b: &[I; 2], k: usize, m: &[I; 2]) -> I {
        let d0 = b[0].sub(&m[0]);
        let d1 = b[1].sub(&m[1]);
        let h: Vec<I> = self.hess[k].iter().map(|p| p.eval(b)).collect();
        let quad = h[0].mul(&d0.powi(2)).add(&h[1].mul(&d0.mul(&d1)).scale_by(&self.two)).add(&h[2].mul(&d1.powi(2))).scale_by(&self.half);
        let g0 = self.grads[k][0].eval(m);
        let g1 = self.grads[k][1].eval(m);
        self.eqs[k].eval(m).add(&g0.mul(&d0)).add(&g1.mul(&d1)).add(&quad)
    }
    /// K(X) = m - Y f(m) + (I - Y J(X)) (X - m), in the producer's order of operations.
    fn krawczyk(&self, b: &[I; 2], m: &[I; 2], y: &[[I; 2]; 2]) -> [I; 2] {
        let fm = [self.eqs[0].eval(m), self.eqs[1].eval(m)];
        let j: [[I; 2]; 2] = std::array::from_fn(|i| std::array::from_fn(|k| self.grads[i][k].eval(b)));
        let dx: [I; 2] = std::array::from_fn(|d| b[d].sub(&m[d]));
        std::array::from_fn(|i| {
            let mut k = m[i].clone();
            for r in 0..2 {
                k = k.sub(&fm[r].scale_by(&y[i][r]));
            }
            for c in 0..2 {
                let mut e = if i == c { self.one.clone() } else { self.zero.clone() };
                for r in 0..2 {
                    e = e.sub(&j[r][c].scale_by(&y[i][r]));
                }
                k = k.add(&e.mul(&dx[c]));
            }
            k
        })
    }
    fn in_open_region(&self, b: &[I; 2]) -> bool {
        b[0].is_positive() && b[1].is_positive() && self.v(b).is_positive() && self.zsq.eval(b).is_positive()
    }
    /// On the line W = 0 (b[0] = 0): alpha^2 U Zsq (1 - U) - R1^2.
    fn line_structured(&self, b: &[I; 2]) -> I {
        let pq = b[1].mul(&self.zsq.eval(b));
        pq.scale_by(&self.alpha_sq).mul(&self.one.sub(&b[1])).sub(&self.r1.eval(b).powi(2))
    }
    /// The 1D Krawczyk image of U (b[1]) with center m and preconditioner y.
    fn line_krawczyk(&self, b: &[I; 2], m: &I, y: &I) -> I {
        let mq = [self.zero.clone(), m.clone()];
        let fm = self.line.eval(&mq);
        let d = self.line_d.eval(b);
        m.sub(&fm.scale_by(y)).add(&self.one.sub(&d.scale_by(y)).mul(&b[1].sub(m)))
    }
}

/// One test on a box (W, U) (on the line W = 0 for the `Line*` tests), with the exact data of its
/// token.
enum Test {
    VNegative,
    ZsqNegative,
    Natural(usize),
    Structured(usize),
    Centred(usize, [BigRational; 2]),
    Taylor(usize, [BigRational; 2]),
    KrawczykMisses([BigRational; 2], [[BigRational; 2]; 2]),
    InOpenRegion,
    /// The Krawczyk image lies in the box's interior (a solution box).
    KrawczykInside([BigRational; 2], [[BigRational; 2]; 2]),
    LineStructured,
    LineNatural,
    LineCentred(BigRational),
    LineKrawczykMisses(BigRational, BigRational),
    /// 0 < U < 1, Zsq > 0 and the 1D Krawczyk image in the interval's interior (a line root).
    LineRoot(BigRational, BigRational),
}

/// Whether the test holds on `b`, an enclosure in I of the exact box `exact`.
fn holds<I: Enclosure>(f: &Forms<I>, b: &[I; 2], exact: &[QI; 2], t: &Test) -> bool {
    let of = |x: &BigRational| I::of(x, &f.ctx);
    let point = |m: &[BigRational; 2]| m.each_ref().map(of);
    let matrix = |y: &[[BigRational; 2]; 2]| y.each_ref().map(|row| row.each_ref().map(of));
    match t {
        Test::VNegative => f.v(b).is_negative(),
        Test::ZsqNegative => f.zsq.eval(b).is_negative(),
        Test::Natural(k) => !f.eqs[*k].eval(b).contains_zero(),
        Test::Structured(k) => !f.structured(b, *k).contains_zero(),
        Test::Centred(k, m) => !f.centred(b, *k, &point(m)).contains_zero(),
        Test::Taylor(k, m) => !f.taylor(b, *k, &point(m)).contains_zero(),
        Test::KrawczykMisses(m, y) => {
            let k = f.krawczyk(b, &point(m), &matrix(y));
            (0..2).any(|d| k[d].misses(&b[d]))
        }
        Test::InOpenRegion => f.in_open_region(b),
        Test::KrawczykInside(m, y) => {
            let k = f.krawczyk(b, &point(m), &matrix(y));
            (0..2).all(|d| k[d].interior_of_exact(&exact[d]))
        }
        Test::LineStructured => !f.line_structured(b).contains_zero(),
        Test::LineNatural => !f.line.eval(b).contains_zero(),
        Test::LineCentred(m) => {
            let mq = [f.zero.clone(), of(m)];
            !f.line.eval(&mq).add(&f.line_d.eval(b).mul(&b[1].sub(&mq[1]))).contains_zero()
        }
        Test::LineKrawczykMisses(m, y) => f.line_krawczyk(b, &of(m), &of(y)).misses(&b[1]),
        Test::LineRoot(m, y) => {
            b[1].is_positive()
                && f.one.sub(&b[1]).is_positive()
                && f.zsq.eval(b).is_positive()
                && f.line_krawczyk(b, &of(m), &of(y)).interior_of_exact(&exact[1])
        }
    }
}

/// The tests in three arithmetics: f64 first, MPFR where f64 does not decide, exact where MPFR
/// does not either.
struct Checker {
    fast: Forms<F64I>,
    mpfr: Forms<MpfrI>,
    exact: Forms<QI>,
    passes: Passes,
}

impl Checker {
    fn new(red: &Reduced, prec: u32) -> Checker {
        Checker { fast: Forms::of(red, ()), mpfr: Forms::of(red, prec), exact: Forms::of(red, ()), passes: Passes::new(MAX_REDUCED_MPFR_TESTS, MAX_REDUCED_EXACT_TESTS) }
    }
    /// Whether the test holds; Malformed beyond the MPFR or exact budget.
    fn decide(&mut self, b: &[QI; 2], t: &Test) -> Result<bool, VerifyError> {
        let (fast, mpfr, exact) = (&self.fast, &self.mpfr, &self.exact);
        self.passes.decide(
            || holds(fast, &b.each_ref().map(|x| F64I::of_interval(x, &())), b, t),
            || holds(mpfr, &b.each_ref().map(|x| MpfrI::of_interval(x, &mpfr.ctx)), b, t),
            || holds(exact, b, b, t),
        )
    }
    /// A test on the line W = 0: the box [0, 0] x u.
    fn decide_line(&mut self, u: &QI, t: &Test) -> Result<bool, VerifyError> {
        self.decide(&[QI::point(BigRational::zero()), u.clone()], t)
    }
}

/// Checks the tree of the line W = 0 and its root intervals (c = 0); returns the number of roots.
fn verify_line(ck: &mut Checker, tree: &[&str], sols: &[crate::cert::LineSolution]) -> Result<usize, VerifyError> {
    if sols.len() > MAX_REDUCED_SOLUTIONS {
        return Err(malformed(format!("{} line roots: above the limit of {MAX_REDUCED_SOLUTIONS}", sols.len())));
    }
    if tree.len() > MAX_REDUCED_TOKENS {
        return Err(malformed(format!("a line tree of {} tokens: above the limit of {MAX_REDUCED_TOKENS}", tree.len())));
    }
    let mut ivs: Vec<QI> = Vec::new();
    for (j, s) in sols.iter().enumerate() {
        let u = parse_pair(&s.interval, "line root interval")?;
        let m = parse_q(&s.center).map_err(malformed)?;
        let y = parse_q(&s.precond).map_err(malformed)?;
        if !(u.lo <= m && m <= u.hi) {
            return Err(invalid(format!("line root {j}: the Krawczyk center is not in the interval")));
        }
        if !ck.decide_line(&u, &Test::LineRoot(m, y))? {
            return Err(invalid(format!("line root {j}: the interval is not inside 0 < U < 1, Zsq > 0, or the Krawczyk test fails")));
        }
        if ivs.iter().any(|o| o.lo < u.hi && u.lo < o.hi) {
            return Err(invalid(format!("line root {j} overlaps another")));
        }
        ivs.push(u);
    }
    let mut stack = vec![(QI::new(BigRational::zero(), BigRational::one()), 0usize)];
    let mut p = 0usize;
    while let Some((u, depth)) = stack.pop() {
        let tok = *tree.get(p).ok_or_else(|| invalid("the line tree ends before [0, 1] is covered"))?;
        p += 1;
        let test = if tok == "s" || tok.starts_with("s:") {
            let at = match tok.strip_prefix("s:") {
                Some(at) => parse_q(at).map_err(malformed)?,
                None => u.midpoint(),
            };
            if !(u.lo < at && at < u.hi) {
                return Err(invalid(format!("line split point {at} outside the interval")));
            }
            if depth >= MAX_REDUCED_DEPTH {
                return Err(malformed(format!("the line tree is deeper than the limit of {MAX_REDUCED_DEPTH} splits")));
            }
            stack.push((QI::new(at.clone(), u.hi.clone()), depth + 1));
            stack.push((QI::new(u.lo.clone(), at), depth + 1));
            continue;
        } else if tok == "z" {
            Test::ZsqNegative
        } else if tok == "t" {
            Test::LineStructured
        } else if tok == "e" {
            Test::LineNatural
        } else if tok == "c" || tok.starts_with("c:") {
            let m = match tok.strip_prefix("c:") {
                Some(m) => parse_q(m).map_err(malformed)?,
                None => u.midpoint(),
            };
            if !(u.lo <= m && m <= u.hi) {
                return Err(invalid(format!("line leaf {p}: the center is not in the interval")));
            }
            Test::LineCentred(m)
        } else if let Some(body) = tok.strip_prefix("n:") {
            let mut v = parse_list_of(body, &[2, 1], p)?;
            if v.len() == 1 {
                v.insert(0, u.midpoint());
            }
            if !(u.lo <= v[0] && v[0] <= u.hi) {
                return Err(invalid(format!("line leaf {p}: the center is not in the interval")));
            }
            let y = v.pop().expect("two numbers");
            Test::LineKrawczykMisses(v.pop().expect("two numbers"), y)
        } else if let Some(j) = tok.strip_prefix('l') {
            let j: usize = j.parse().map_err(|_| malformed(format!("bad line token {tok:?}")))?;
            let s = ivs.get(j).ok_or_else(|| malformed(format!("no line root {j}")))?;
            if !u.subset_of(s) {
                return Err(invalid(format!("line leaf {p}: the test {tok} does not hold on its interval")));
            }
            continue;
        } else {
            return Err(malformed(format!("bad line token {tok:?}")));
        };
        if !ck.decide_line(&u, &test)? {
            return Err(invalid(format!("line leaf {p}: the test {tok} does not hold on its interval")));
        }
    }
    if p != tree.len() {
        return Err(invalid("the line tree has tokens left after [0, 1] is covered"));
    }
    Ok(ivs.len())
}

fn parse_pair(p: &[String; 2], what: &str) -> Result<QI, VerifyError> {
    let lo = parse_q(&p[0]).map_err(malformed)?;
    let hi = parse_q(&p[1]).map_err(malformed)?;
    if lo >= hi {
        return Err(invalid(format!("{what}: empty or degenerate interval [{}, {}]", p[0], p[1])));
    }
    Ok(QI::new(lo, hi))
}

/// `<d>` or `<d>:<body>`: without a body, the point is the box's midpoint.
fn split_point(rest: &str) -> (&str, Option<&str>) {
    match rest.split_once(':') {
        Some((d, body)) => (d, Some(body)),
        None => (rest, None),
    }
}

/// A comma-separated list with one of the lengths `ns`.
fn parse_list_of(body: &str, ns: &[usize], pos: usize) -> Result<Vec<BigRational>, VerifyError> {
    // the count first: a long list is refused before any of it is parsed
    if !ns.contains(&body.split(',').count()) {
        let want = ns.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" or ");
        return Err(malformed(format!("leaf {pos}: expected {want} numbers")));
    }
    body.split(',').map(|t| parse_q(t).map_err(malformed)).collect()
}

/// The forms with a center m (centred, Taylor, Krawczyk) bound f over X only when m lies in X
/// (the mean value and Taylor theorems run along the segment from m).
fn center_inside(b: &[QI; 2], m: &[BigRational], p: usize) -> Result<(), VerifyError> {
    if (0..2).all(|d| b[d].lo <= m[d] && m[d] <= b[d].hi) {
        Ok(())
    } else {
        Err(invalid(format!("leaf {p}: the center is not in the box")))
    }
}

fn interiors_meet(a: &[QI; 2], b: &[QI; 2]) -> bool {
    (0..2).all(|d| a[d].lo < b[d].hi && b[d].lo < a[d].hi)
}

fn pair(v: &[BigRational]) -> [BigRational; 2] {
    [v[0].clone(), v[1].clone()]
}

/// Checks a reduced DKP certificate (JSON value).
pub fn verify(v: &serde_json::Value) -> Result<String, VerifyError> {
    expect_schema(v.get("schema").and_then(|s| s.as_str()), DKP_SCHEMA_V5)?;
    read_mode(v)?;
    let cert: ReducedDkpCertificate =
        serde_json::from_value(v.clone()).map_err(|e| malformed(format!("not a reduced DKP certificate: {e}")))?;
    verify_certificate(&cert)
}

/// Checks a parsed reduced DKP certificate.
pub fn verify_certificate(cert: &ReducedDkpCertificate) -> Result<String, VerifyError> {
    expect_schema(Some(&cert.schema), DKP_SCHEMA_V5)?;
    let subject = Subject::read(&cert.g, &cert.h, &cert.rho, cert.om, &cert.unknowns)?;
    let om = subject.om;
    if cert.solutions.len() > MAX_REDUCED_SOLUTIONS {
        return Err(malformed(format!("{} solution boxes: above the limit of {MAX_REDUCED_SOLUTIONS}", cert.solutions.len())));
    }
    if cert.tree.len() > MAX_REDUCED_TOKENS {
        return Err(malformed(format!("a tree of {} tokens: above the limit of {MAX_REDUCED_TOKENS}", cert.tree.len())));
    }
    let mut roles = [0usize; 3];
    for (k, name) in cert.roles.iter().enumerate() {
        roles[k] = unknown_index(om, name).ok_or_else(|| invalid(format!("role {name:?} is not a quaternion unknown of OM{}", om.number())))?;
    }
    if roles[0] == roles[1] || roles[0] == roles[2] || roles[1] == roles[2] {
        return Err(invalid("the roles u, v, w must be three different unknowns"));
    }
    let red = build(&subject.design, om, &subject.rho, roles)?;
    let prec = mpfr_precision(&serde_json::to_value(cert).map_err(|e| malformed(e.to_string()))?);
    let mut ck = Checker::new(&red, prec);

    // 1. The domain: every real solution has W = w^2 and U = u^2 in [0, 1].
    let dom = [parse_pair(&cert.domain[0], "domain")?, parse_pair(&cert.domain[1], "domain")?];
    for d in &dom {
        if d.lo.is_positive() || d.hi < BigRational::one() {
            return Err(invalid("the domain does not contain [0, 1]^2"));
        }
    }

    // 2. Solution boxes: Krawczyk in the open region, pairwise disjoint.
    let mut sols: Vec<[QI; 2]> = Vec::new();
    for (j, s) in cert.solutions.iter().enumerate() {
        let b = [parse_pair(&s.bx[0], "solution box")?, parse_pair(&s.bx[1], "solution box")?];
        let m = [parse_q(&s.center[0]).map_err(malformed)?, parse_q(&s.center[1]).map_err(malformed)?];
        if !(0..2).all(|d| b[d].lo <= m[d] && m[d] <= b[d].hi) {
            return Err(invalid(format!("solution {j}: the Krawczyk center is not in the box")));
        }
        let y: [[BigRational; 2]; 2] = [
            [parse_q(&s.precond[0][0]).map_err(malformed)?, parse_q(&s.precond[0][1]).map_err(malformed)?],
            [parse_q(&s.precond[1][0]).map_err(malformed)?, parse_q(&s.precond[1][1]).map_err(malformed)?],
        ];
        if !ck.decide(&b, &Test::InOpenRegion)? {
            return Err(invalid(format!("solution {j}: the box is not inside the open region W, U, 1 - U - W, Zsq > 0")));
        }
        if !ck.decide(&b, &Test::KrawczykInside(m, y))? {
            return Err(invalid(format!("solution {j}: the Krawczyk test fails")));
        }
        if let Some(i) = sols.iter().position(|o| interiors_meet(o, &b)) {
            return Err(invalid(format!("solution boxes {i} and {j} overlap")));
        }
        sols.push(b);
    }

    // 3. The tree tiles the domain; every leaf is outside the region, excluded, or covered.
    let tree = cert.tree.tokens();
    let mut stack: Vec<([QI; 2], usize)> = vec![(dom, 0)];
    let mut p = 0usize;
    let mut leaves = 0usize;
    while let Some((b, depth)) = stack.pop() {
        let tok = *tree.get(p).ok_or_else(|| invalid("the tree ends before the domain is covered"))?;
        p += 1;
        let (tag, rest) = tok.split_at(tok.char_indices().nth(1).map(|(i, _)| i).unwrap_or(tok.len()));
        let eq_of = |r: &str| match r {
            "0" => Ok(0usize),
            "1" => Ok(1usize),
            _ => Err(malformed(format!("leaf {p}: bad equation in {tok:?}"))),
        };
        let test = match tag {
            "s" => {
                let (d, at) = split_point(rest);
                let d: usize = match d {
                    "0" => 0,
                    "1" => 1,
                    _ => return Err(malformed(format!("split on unknown {d}"))),
                };
                let at = match at {
                    Some(at) => parse_q(at).map_err(malformed)?,
                    None => b[d].midpoint(),
                };
                if !(b[d].lo < at && at < b[d].hi) {
                    return Err(invalid(format!("split point {at} outside the box")));
                }
                if depth >= MAX_REDUCED_DEPTH {
                    return Err(malformed(format!("the tree is deeper than the limit of {MAX_REDUCED_DEPTH} splits")));
                }
                let (mut lo, mut hi) = (b.clone(), b.clone());
                lo[d] = QI::new(b[d].lo.clone(), at.clone());
                hi[d] = QI::new(at, b[d].hi.clone());
                stack.push((hi, depth + 1));
                stack.push((lo, depth + 1));
                continue;
            }
            "v" if rest.is_empty() => Test::VNegative,
            "z" if rest.is_empty() => Test::ZsqNegative,
            "e" => Test::Natural(eq_of(rest)?),
            "t" => Test::Structured(eq_of(rest)?),
            "c" | "h" => {
                let (k, body) = split_point(rest);
                let m = match body {
                    Some(body) => parse_list_of(body, &[2], p)?,
                    None => vec![b[0].midpoint(), b[1].midpoint()],
                };
                center_inside(&b, &m, p)?;
                if tag == "c" { Test::Centred(eq_of(k)?, pair(&m)) } else { Test::Taylor(eq_of(k)?, pair(&m)) }
            }
            "n" => {
                let body = rest.strip_prefix(':').ok_or_else(|| malformed(format!("bad token {tok:?}")))?;
                let mut v = parse_list_of(body, &[6, 4], p)?;
                if v.len() == 4 {
                    v.splice(0..0, [b[0].midpoint(), b[1].midpoint()]);
                }
                center_inside(&b, &v[..2], p)?;
                Test::KrawczykMisses(pair(&v[..2]), [pair(&v[2..4]), pair(&v[4..6])])
            }
            "l" => {
                let j: usize = rest.parse().map_err(|_| malformed(format!("bad token {tok:?}")))?;
                let s = sols.get(j).ok_or_else(|| malformed(format!("no solution box {j}")))?;
                if !(0..2).all(|d| b[d].subset_of(&s[d])) {
                    return Err(invalid(format!("leaf {p}: the test {tok} does not hold on its box")));
                }
                leaves += 1;
                continue;
            }
            _ => return Err(malformed(format!("bad tree token {tok:?}"))),
        };
        if !ck.decide(&b, &test)? {
            return Err(invalid(format!("leaf {p}: the test {tok} does not hold on its box")));
        }
        leaves += 1;
    }
    if p != tree.len() {
        return Err(invalid("the tree has tokens left after the domain is covered"));
    }

    // 4. c = 0: the line W = 0 (its roots carry 4 real solutions each, the boxes 8).
    let n = sols.len();
    let real = match (red.c_zero, &cert.line_tree, &cert.line_solutions) {
        (false, None, None) => 4 * n,
        (true, Some(t), Some(l)) => 8 * n + 4 * verify_line(&mut ck, &t.tokens(), l)?,
        (false, _, _) => return Err(invalid("rho2 != rho3: a line tree does not belong in this certificate")),
        (true, _, _) => return Err(invalid("rho2 = rho3 (c = 0): the certificate needs the line W = 0 (line_tree, line_solutions)")),
    };
    // 5. The claim.
    if cert.claim.real_solutions != real || cert.claim.poses.checked_mul(2) != Some(real) {
        return Err(invalid(format!(
            "the claim ({} real solutions, {} poses) is not what the boxes prove ({} real solutions, {} poses)",
            cert.claim.real_solutions,
            cert.claim.poses,
            real,
            real / 2
        )));
    }
    Ok(format!("{}: exactly {} real solutions = {} poses (reduced form, {} leaves checked)", subject.text(), real, real / 2, leaves))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A test that f64 and MPFR at 64 bits cannot decide and the exact arithmetic can:
    /// V = 1 - W - U < 0 on a box whose corner is 2^-80 past the line W + U = 1 (f64 rounds the
    /// corner to below the line).
    #[test]
    fn exact_tests_beyond_the_budget_are_refused() {
        let rho = [rug::Rational::from((39, 10)), rug::Rational::from((81, 25)), rug::Rational::from((81, 25))];
        let red = build(&Design::unit(), Om::One, &rho, [3, 1, 2]).unwrap();
        let mut ck = Checker::new(&red, 64);
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let past = q(2, 3) + BigRational::new(1.into(), num_bigint::BigInt::from(1) << 80);
        let b = [QI::new(q(1, 3), q(1, 2)), QI::new(past, q(1, 1))];
        let bf = b.each_ref().map(|x| F64I::of_interval(x, &()));
        assert!(!holds(&ck.fast, &bf, &b, &Test::VNegative), "f64 must not decide this test");
        assert!(!holds(&ck.mpfr, &b.each_ref().map(|x| MpfrI::of_interval(x, &64)), &b, &Test::VNegative), "nor MPFR at 64 bits");
        for _ in 0..MAX_REDUCED_EXACT_TESTS {
            assert_eq!(ck.decide(&b, &Test::VNegative), Ok(true));
        }
        match ck.decide(&b, &Test::VNegative) {
            Err(VerifyError::Malformed(m)) => assert!(m.contains(&format!("more than {MAX_REDUCED_EXACT_TESTS} tests need exact arithmetic")), "{m}"),
            other => panic!("{other:?}"),
        }
    }

    /// The f64 pass and the exact one agree wherever f64 decides (it never accepts more).
    #[test]
    fn f64_decisions_are_exact_decisions() {
        let rho = [rug::Rational::from((37, 10)), rug::Rational::from((31, 10)), rug::Rational::from((7, 2))];
        let red = build(&Design::unit(), Om::One, &rho, [3, 1, 2]).unwrap();
        let ck = Checker::new(&red, 128);
        let (mut decided, mut total) = (0, 0);
        for i in 0..8i64 {
            for j in 0..8i64 {
                let b = [QI::new(BigRational::new(i.into(), 8.into()), BigRational::new((i + 1).into(), 8.into())), QI::new(BigRational::new(j.into(), 8.into()), BigRational::new((j + 1).into(), 8.into()))];
                let bf = b.each_ref().map(|x| F64I::of_interval(x, &()));
                let bm = b.each_ref().map(|x| MpfrI::of_interval(x, &128));
                let m = [b[0].midpoint(), b[1].midpoint()];
                for t in [Test::VNegative, Test::ZsqNegative, Test::Natural(0), Test::Natural(1), Test::Structured(0), Test::Structured(1), Test::Centred(1, m.clone()), Test::Taylor(0, m.clone()), Test::InOpenRegion] {
                    let fast = holds(&ck.fast, &bf, &b, &t);
                    let mpfr = holds(&ck.mpfr, &bm, &b, &t);
                    let exact = holds(&ck.exact, &b, &b, &t);
                    assert!(!fast || mpfr, "box ({i}, {j}): f64 decides a test MPFR at 128 bits does not");
                    assert!(!mpfr || exact, "box ({i}, {j}): MPFR decides a test the exact arithmetic refutes");
                    decided += usize::from(fast);
                    total += 1;
                }
            }
        }
        assert!(decided > total / 10, "f64 decided only {decided} of {total}");
    }
}
