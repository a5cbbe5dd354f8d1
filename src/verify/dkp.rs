//! Independent verification of DKP certificates in four unknowns (schema `rps3/dkp/3`, see
//! `crate::cert::dkp` and docs/certificates.md).
//!
//! The checker rebuilds the equations from (g, h, rho) with `crate::robot`, proves the leg-sum
//! identity it relies on by exact reduction modulo N, encloses c = d sqrt3 / 6 with its own
//! integer square root, and re-runs every test with its own evaluation code, one formula for
//! three arithmetics ([`Forms`] over `exact::Enclosure`): first in outward-rounded f64 intervals
//! (fast); where that does not decide, in outward-rounded MPFR intervals at a precision taken from
//! the certificate's own numbers (`exact::mpfr_precision`); and only where that does not decide
//! either, in exact rational interval arithmetic (`super::exact`, a second big-number library).
//! Nothing from `crate::solve` is used.
//!
//! Bounded work: the tree's depth and length, the number of solution boxes and the number of
//! tests that need MPFR or exact arithmetic are limited (the `MAX_*` constants below, refused as
//! malformed beyond them); every number is one the file writes (at most `input::MAX_DIGITS`
//! digits), so the stack of pending boxes is at most the depth times one box. [`Subject`] reads
//! what a DKP certificate is about (design, mode, joint lengths) strictly, for both DKP checkers.
//! The superseded schemas `rps3/dkp/1`, `/2` and `/4` are refused by name ([`superseded`]).

use super::exact::{from_rug, mpfr_precision, parse_q, sqrt3_enclosure, Enclosure, Passes, QI};
use super::input::{design_text, parse_rational};
use super::VerifyError;
use crate::cert::dkp::{DkpCertificate, TreeToken, DKP_SCHEMA};
use crate::cert::DKP_SCHEMA_V5;
use crate::interval::{MpfrI, F64I};
use crate::poly::MPoly;
use crate::robot::{dkp_system, Design, Om};
use num_rational::BigRational;
use num_traits::{One, Zero};

const NV: usize = 4;

/// The square system of the Krawczyk tests, as indices into the equations: (G1 - a, E, G3 - c,
/// N). It has the zeros of (F1 - a, F2 - b, F3 - c, N): on N = E = 0 the substitutions that make
/// G_k from F_k are identities, and E = F1 + 2 F2 - (a + 2b) mod N.
const KRAW: [usize; NV] = [5, 4, 7, 3];

/// Deepest split of the tree. Measured: 40 (certs/), 31 (`rps3 solve --four-unknowns` on the 402
/// points of tests/data/dkp_points.csv x 2 OMs), 58 (near-singular joint positions of the
/// rho1 = 3 slice).
pub const MAX_TREE_DEPTH: usize = 512;
/// Most tree tokens. Measured: 4,807 (certs/), 9,223 (the 402 points), 14,500 (next to the OM1
/// DV, tests/solve/highprec.rs).
pub const MAX_TREE_TOKENS: usize = 200_000;
/// Most solution boxes (the checks pair them: quadratic). At most 16 real solutions exist in a
/// mode (Table 1 has 16).
pub const MAX_SOLUTIONS: usize = 64;
/// Most tests that f64 does not decide and MPFR must: up to 2.2 ms each for a leaf at the
/// 8,192-bit cap, 8 ms for a solution box with 1,500-digit free data. The solver's certificate
/// next to the OM1 DV needs 378 (tests/solve/highprec.rs); f64 decides every test of the
/// committed ones and of the 804 written for tests/data/dkp_points.csv.
pub const MAX_MPFR_TESTS: usize = 1_000;
/// Most tests that neither f64 nor MPFR decides and the exact arithmetic must: 45 ms for a leaf
/// with 400-digit joint lengths and box endpoints, up to 0.47 s for a solution box with
/// 1,500-digit free data. No certificate the solver writes needs one.
pub const MAX_EXACT_TESTS: usize = 10;

/// The DKP schemas no checker reads any more, each with the schema that replaced it.
const SUPERSEDED: [(&str, &str); 3] = [("rps3/dkp/1", DKP_SCHEMA), ("rps3/dkp/2", DKP_SCHEMA), ("rps3/dkp/4", DKP_SCHEMA_V5)];

/// The refusal of a superseded DKP schema (exit 2), None for any other schema.
pub fn superseded(schema: &str) -> Option<VerifyError> {
    SUPERSEDED.iter().find(|(old, _)| *old == schema).map(|(old, new)| malformed(format!("{old} is a superseded schema; re-solve to get {new}")))
}

/// The certificate's `schema` must be `want`: a superseded one is refused by name, any other as
/// not this kind.
pub(super) fn expect_schema(schema: Option<&str>, want: &str) -> Result<(), VerifyError> {
    match schema {
        Some(s) if s == want => Ok(()),
        Some(s) => Err(superseded(s).unwrap_or_else(|| malformed(format!("schema {s:?} is not {want:?}")))),
        None => Err(malformed("no \"schema\" field")),
    }
}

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

/// One equation, exact: polynomial terms minus an interval constant.
struct Equation {
    terms: Vec<([u32; NV], BigRational)>,
    minus: QI,
}

impl Equation {
    fn new(p: &MPoly, minus: QI) -> Equation {
        Equation { terms: p.terms().map(|(e, c)| ([e[0], e[1], e[2], e[3]], from_rug(c))).collect(), minus }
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
        Equation { terms, minus: QI::point(BigRational::zero()) }
    }
}

/// An equation enclosed in the arithmetic I.
struct Form<I> {
    terms: Vec<([u32; NV], I)>,
    minus: I,
}

impl<I: Enclosure> Form<I> {
    fn of(eq: &Equation, ctx: &I::Ctx) -> Form<I> {
        Form { terms: eq.terms.iter().map(|(e, c)| (*e, I::of(c, ctx))).collect(), minus: I::of_interval(&eq.minus, ctx) }
    }
    /// The natural interval extension over the box x.
    fn eval(&self, x: &[I; NV]) -> I {
        let mut acc: Option<I> = None;
        for (e, c) in &self.terms {
            let mut monomial: Option<I> = None;
            for i in (0..NV).filter(|&i| e[i] > 0) {
                let p = x[i].powi(e[i]);
                monomial = Some(match monomial {
                    None => p,
                    Some(m) => m.mul(&p),
                });
            }
            let t = monomial.map_or_else(|| c.clone(), |m| m.scale_by(c));
            acc = Some(match acc {
                None => t,
                Some(a) => a.add(&t),
            });
        }
        acc.map_or_else(|| self.minus.neg(), |a| a.sub(&self.minus))
    }
}

/// The rebuilt instance, exact: eight equations (docs: `DKP_EQUATIONS`), their gradients, and
/// Q(q) - (a + 2b) (E = 3 z^2 + qrest, so 3 z^2 = -qrest on solutions: the narrowing of z).
struct Instance {
    eqs: Vec<Equation>,
    grads: Vec<Vec<Equation>>,
    qrest: Equation,
}

fn build_instance(design: &Design, om: Om, rho: &[rug::Rational; 3]) -> Result<Instance, VerifyError> {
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
    // G_k = F_k reduced modulo N (q2^2 -> 1 - the other squares) and the leg-sum identity
    // (z^2 -> ((a + 2b) - Q) / 3): equal to F_k on every solution.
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
    let qrest = Equation::new(&sys.sum_q, QI::point(ab2));
    Ok(Instance { eqs, grads, qrest })
}

/// The instance enclosed in one arithmetic.
struct Forms<I: Enclosure> {
    ctx: I::Ctx,
    eqs: Vec<Form<I>>,
    grads: Vec<Vec<Form<I>>>,
    qrest: Form<I>,
    zero: I,
    one: I,
    third: I,
}

impl<I: Enclosure> Forms<I> {
    fn of(inst: &Instance, ctx: I::Ctx) -> Forms<I> {
        let q = |n: i64, d: i64| I::of(&BigRational::new(n.into(), d.into()), &ctx);
        Forms {
            eqs: inst.eqs.iter().map(|e| Form::of(e, &ctx)).collect(),
            grads: inst.grads.iter().map(|g| g.iter().map(|e| Form::of(e, &ctx)).collect()).collect(),
            qrest: Form::of(&inst.qrest, &ctx),
            zero: q(0, 1),
            one: q(1, 1),
            third: q(1, 3),
            ctx,
        }
    }
    fn point(&self, y: &[BigRational; NV]) -> [I; NV] {
        std::array::from_fn(|d| I::of(&y[d], &self.ctx))
    }
    /// The centred form e(m) + sum_d de/dx_d(H) (X_d - m_d), H the hull of X and m (the mean
    /// value theorem holds on H, which holds every segment from m to a point of X).
    fn centred(&self, e: usize, x: &[I; NV], m: &[I; NV]) -> I {
        let h: [I; NV] = std::array::from_fn(|d| x[d].hull(&m[d]));
        let mut acc = self.eqs[e].eval(m);
        for d in 0..NV {
            acc = acc.add(&self.grads[e][d].eval(&h).mul(&x[d].sub(&m[d])));
        }
        acc
    }
    /// F(y) and J(X) of the Krawczyk system.
    fn krawczyk_parts(&self, x: &[I; NV], y: &[I; NV]) -> ([I; NV], [[I; NV]; NV]) {
        (KRAW.map(|k| self.eqs[k].eval(y)), KRAW.map(|k| std::array::from_fn(|j| self.grads[k][j].eval(x))))
    }
    /// Row i of the Krawczyk operator y - Y F(y) + (I - Y J(X)) (X - y), Y's row i = `row`.
    fn krawczyk_row(&self, x: &[I; NV], y: &[I; NV], (fy, jx): &([I; NV], [[I; NV]; NV]), row: &[I; NV], i: usize) -> I {
        let mut acc = y[i].clone();
        for k in 0..NV {
            acc = acc.sub(&fy[k].scale_by(&row[k]));
        }
        for j in 0..NV {
            let mut m = if i == j { self.one.clone() } else { self.zero.clone() };
            for k in 0..NV {
                m = m.sub(&jx[k][j].scale_by(&row[k]));
            }
            acc = acc.add(&m.mul(&x[j].sub(&y[j])));
        }
        acc
    }
    /// The Krawczyk image of X with center y and preconditioner Y.
    fn krawczyk(&self, x: &[I; NV], y: &[BigRational; NV], yy: &[[BigRational; NV]; NV]) -> [I; NV] {
        let y = self.point(y);
        let parts = self.krawczyk_parts(x, &y);
        std::array::from_fn(|i| self.krawczyk_row(x, &y, &parts, &self.point(&yy[i]), i))
    }
    /// The narrowing (docs/certificates.md): `NARROW_PASSES` passes, each narrowing z by E, then
    /// q_1, q_2, q_3 (the three quaternion unknowns, in order) by N, each with the others as
    /// narrowed so far. Every real solution in a box lies in its narrowing; None: no solution.
    fn narrow(&self, x: &[I; NV], bits: u64) -> Option<[I; NV]> {
        let mut b = x.clone();
        for _ in 0..NARROW_PASSES {
            let t = self.qrest.eval(&b).neg().scale_by(&self.third);
            b[0] = signed_sqrt_cut(&b[0], &t, bits)?;
            for i in 1..NV {
                let mut t = self.one.clone();
                for j in (1..NV).filter(|&j| j != i) {
                    t = t.sub(&b[j].powi(2));
                }
                b[i] = signed_sqrt_cut(&b[i], &t, bits)?;
            }
        }
        Some(b)
    }
}

/// Passes of the narrowing (docs/certificates.md).
const NARROW_PASSES: usize = 2;

/// x intersected with {v : v^2 in t} (the hull of the two signed pieces).
fn signed_sqrt_cut<I: Enclosure>(x: &I, t: &I, bits: u64) -> Option<I> {
    let s = t.sqrt(bits)?;
    match (x.intersect(&s), x.intersect(&s.neg())) {
        (Some(p), Some(n)) => Some(p.hull(&n)),
        (p, n) => p.or(n),
    }
}

/// What a leaf of the tree (or a solution box) claims of its box, with the exact data of its
/// token.
enum Test<'a> {
    /// `x<e>`: equation e's natural extension misses 0.
    Natural(usize),
    /// `c<e>`: its centred form at the box's midpoint m misses 0.
    Centred(usize, [BigRational; NV]),
    /// `n:..`: the Krawczyk operator with center the midpoint y misses the box in a coordinate.
    KrawczykMisses([BigRational; NV], [[BigRational; NV]; NV]),
    /// A solution box: the Krawczyk image with center y lies in the box's interior.
    KrawczykInside([BigRational; NV], [[BigRational; NV]; NV]),
    /// The narrowed leaves: the narrowing is empty or passes the test.
    Narrowed(AfterNarrowing<'a>),
}

enum AfterNarrowing<'a> {
    /// `me`: nothing of the box is left.
    Empty,
    /// `m<e>`: equation e's natural extension misses 0.
    Natural(usize),
    /// `l<j>`: the narrowed box lies in solution box j.
    Within(&'a [QI; NV]),
    /// `p<i>:..`: row i of the Krawczyk operator with center y (in the narrowed box) misses the
    /// narrowed box's coordinate i.
    KrawczykRow(usize, [BigRational; NV], [BigRational; NV]),
    /// `q<e>:..`: the centred form at m misses 0.
    Centred(usize, [BigRational; NV]),
}

/// Whether the test holds on `b`, an enclosure in I of the exact box `exact`.
fn holds<I: Enclosure>(f: &Forms<I>, b: &[I; NV], exact: &[QI; NV], t: &Test) -> bool {
    match t {
        Test::Natural(e) => !f.eqs[*e].eval(b).contains_zero(),
        Test::Centred(e, m) => !f.centred(*e, b, &f.point(m)).contains_zero(),
        Test::KrawczykMisses(y, yy) => f.krawczyk(b, y, yy).iter().zip(b).any(|(k, x)| k.misses(x)),
        Test::KrawczykInside(y, yy) => f.krawczyk(b, y, yy).iter().zip(exact).all(|(k, x)| k.interior_of_exact(x)),
        Test::Narrowed(after) => {
            // square roots to 128 bits beyond the box's own resolution (its endpoints'
            // denominators): at least as tight as the producer's high-precision stage
            let bits = 128 + exact.iter().map(|q| q.lo.denom().bits().max(q.hi.denom().bits())).max().unwrap_or(0);
            let Some(n) = f.narrow(b, bits) else { return true };
            match after {
                AfterNarrowing::Empty => false,
                AfterNarrowing::Natural(e) => !f.eqs[*e].eval(&n).contains_zero(),
                AfterNarrowing::Within(s) => n.iter().zip(s.iter()).all(|(x, s)| x.within_exact(s)),
                AfterNarrowing::KrawczykRow(i, y, row) => {
                    let y = f.point(y);
                    y.iter().zip(&n).all(|(y, x)| y.within(x)) && {
                        let parts = f.krawczyk_parts(&n, &y);
                        f.krawczyk_row(&n, &y, &parts, &f.point(row), *i).misses(&n[*i])
                    }
                }
                AfterNarrowing::Centred(e, m) => !f.centred(*e, &n, &f.point(m)).contains_zero(),
            }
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
    fn new(inst: &Instance, prec: u32) -> Checker {
        Checker { fast: Forms::of(inst, ()), mpfr: Forms::of(inst, prec), exact: Forms::of(inst, ()), passes: Passes::new(MAX_MPFR_TESTS, MAX_EXACT_TESTS) }
    }
    /// Whether the test holds on the box; Malformed beyond the MPFR or exact budget.
    fn decide(&mut self, b: &[QI; NV], t: &Test) -> Result<bool, VerifyError> {
        let (fast, mpfr, exact) = (&self.fast, &self.mpfr, &self.exact);
        self.passes.decide(
            || holds(fast, &b.each_ref().map(|x| F64I::of_interval(x, &())), b, t),
            || holds(mpfr, &b.each_ref().map(|x| MpfrI::of_interval(x, &mpfr.ctx)), b, t),
            || holds(exact, b, b, t),
        )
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

fn parse_numbers<const N: usize>(v: &[String]) -> Result<[BigRational; N], VerifyError> {
    let v: Vec<BigRational> = v.iter().map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
    v.try_into().map_err(|_| malformed(format!("expected {N} numbers")))
}

fn matrix(v: &[BigRational]) -> [[BigRational; NV]; NV] {
    std::array::from_fn(|i| std::array::from_fn(|j| v[NV * i + j].clone()))
}

fn inside(a: &[QI; NV], o: &[QI; NV]) -> bool {
    (0..NV).all(|i| a[i].subset_of(&o[i]))
}

fn interiors_meet(a: &[QI; NV], o: &[QI; NV]) -> bool {
    (0..NV).all(|i| a[i].lo < o[i].hi && o[i].lo < a[i].hi)
}

fn mirror(b: &[QI; NV]) -> [QI; NV] {
    std::array::from_fn(|i| if i == 0 { b[0].clone() } else { QI::new(-b[i].hi.clone(), -b[i].lo.clone()) })
}

/// Checks a DKP certificate; Ok carries a one-line summary of what it proves.
pub fn verify(v: &serde_json::Value) -> Result<String, VerifyError> {
    expect_schema(v.get("schema").and_then(|s| s.as_str()), DKP_SCHEMA)?;
    read_mode(v)?;
    let cert: DkpCertificate =
        serde_json::from_value(v.clone()).map_err(|e| malformed(format!("not a DKP certificate: {e}")))?;
    verify_certificate(&cert)
}

/// Checks a parsed DKP certificate.
pub fn verify_certificate(cert: &DkpCertificate) -> Result<String, VerifyError> {
    expect_schema(Some(&cert.schema), DKP_SCHEMA)?;
    let subject = Subject::read(&cert.g, &cert.h, &cert.rho, cert.om, &cert.unknowns)?;
    let (rho, h) = (&subject.rho, &subject.design.h);
    if cert.solutions.len() > MAX_SOLUTIONS {
        return Err(malformed(format!("{} solution boxes: above the limit of {MAX_SOLUTIONS}", cert.solutions.len())));
    }
    if cert.tree.len() > MAX_TREE_TOKENS {
        return Err(malformed(format!("a tree of {} tokens: above the limit of {MAX_TREE_TOKENS}", cert.tree.len())));
    }
    let inst = build_instance(&subject.design, subject.om, rho)?;
    let prec = mpfr_precision(&serde_json::to_value(cert).map_err(|e| malformed(e.to_string()))?);
    let mut ck = Checker::new(&inst, prec);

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
    let mut sols: Vec<[QI; NV]> = Vec::with_capacity(n);
    for (j, s) in cert.solutions.iter().enumerate() {
        let v: Vec<QI> = (0..NV).map(|i| parse_pair(&s.bx[i], "solution box")).collect::<Result<_, _>>()?;
        let b: [QI; NV] = std::array::from_fn(|i| v[i].clone());
        let y: [BigRational; NV] = parse_numbers(&s.center)?;
        if !(0..NV).all(|i| b[i].lo <= y[i] && y[i] <= b[i].hi) {
            return Err(invalid(format!("solution {j}: the Krawczyk center is not in the box")));
        }
        let yy = matrix(&parse_numbers::<16>(&s.precond.concat())?);
        if !ck.decide(&b, &Test::KrawczykInside(y, yy))? {
            return Err(invalid(format!("solution {j}: the Krawczyk test fails")));
        }
        sols.push(b);
    }
    for j in 0..n {
        for k in j + 1..n {
            if interiors_meet(&sols[j], &sols[k]) {
                return Err(invalid(format!("solution boxes {j} and {k} overlap")));
            }
        }
        let m = cert.solutions[j].mirror;
        if m >= n || m == j || cert.solutions[m].mirror != j || mirror(&sols[j]) != sols[m] {
            return Err(invalid(format!("solution {j}: its mirror (q -> -q) is not solution {m}")));
        }
    }

    // 3. The tree tiles the domain; every leaf is excluded or inside a solution box.
    let tokens: Vec<TreeToken> = cert.tree.iter().map(|t| TreeToken::decode(t).map_err(malformed)).collect::<Result<_, _>>()?;
    let root: [QI; NV] = std::array::from_fn(|i| domain[i].clone());
    let mut pos = 0usize;
    let mut leaves = 0usize;
    // explicit stack of boxes still to be covered, in preorder, with their depths
    let mut stack: Vec<([QI; NV], usize)> = vec![(root, 0)];
    let equation = |e: usize| if e < inst.eqs.len() { Ok(e) } else { Err(malformed(format!("no equation {e}"))) };
    let solution = |j: usize| sols.get(j).ok_or_else(|| malformed(format!("no solution box {j}")));
    while let Some((b, depth)) = stack.pop() {
        let tok = tokens.get(pos).ok_or_else(|| invalid("the tree ends before the domain is covered"))?;
        pos += 1;
        let mid = || -> [BigRational; NV] { std::array::from_fn(|i| b[i].mid()) };
        let test = match tok {
            TreeToken::Split(d, v) => {
                if *d >= NV {
                    return Err(malformed(format!("split on unknown {d}")));
                }
                let at = parse_q(v).map_err(malformed)?;
                if !(b[*d].lo < at && at < b[*d].hi) {
                    return Err(invalid(format!("split point {v} outside the box")));
                }
                if depth >= MAX_TREE_DEPTH {
                    return Err(malformed(format!("the tree is deeper than the limit of {MAX_TREE_DEPTH} splits")));
                }
                let (mut lo, mut hi) = (b.clone(), b.clone());
                lo[*d] = QI::new(b[*d].lo.clone(), at.clone());
                hi[*d] = QI::new(at, b[*d].hi.clone());
                stack.push((hi, depth + 1));
                stack.push((lo, depth + 1));
                continue;
            }
            TreeToken::Covered(j) => {
                if !inside(&b, solution(*j)?) {
                    return Err(invalid(format!("leaf {pos}: not inside solution box {j}")));
                }
                leaves += 1;
                continue;
            }
            TreeToken::Excluded(e) => Test::Natural(equation(*e)?),
            TreeToken::ExcludedCentred(e) => Test::Centred(equation(*e)?, mid()),
            TreeToken::ExcludedKrawczyk(entries) => Test::KrawczykMisses(mid(), matrix(&parse_numbers::<16>(entries)?)),
            TreeToken::NarrowEmpty => Test::Narrowed(AfterNarrowing::Empty),
            TreeToken::NarrowExcluded(e) => Test::Narrowed(AfterNarrowing::Natural(equation(*e)?)),
            TreeToken::NarrowCovered(j) => Test::Narrowed(AfterNarrowing::Within(solution(*j)?)),
            TreeToken::NarrowKrawczyk(i, v) => {
                if *i >= NV {
                    return Err(malformed(format!("leaf {pos}: Krawczyk row {i}")));
                }
                let v: [BigRational; 2 * NV] = parse_numbers(v)?;
                let (y, row) = v.split_at(NV);
                Test::Narrowed(AfterNarrowing::KrawczykRow(*i, std::array::from_fn(|d| y[d].clone()), std::array::from_fn(|d| row[d].clone())))
            }
            TreeToken::NarrowCentred(e, m) => Test::Narrowed(AfterNarrowing::Centred(equation(*e)?, parse_numbers(m)?)),
        };
        if !ck.decide(&b, &test)? {
            let kind = if matches!(test, Test::Narrowed(_)) { "narrowed test" } else { "test" };
            return Err(invalid(format!("leaf {pos}: the {kind} {} does not hold on its box", tok.encode())));
        }
        leaves += 1;
    }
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

    /// A box on which N = q2^2 + q3^2 + q4^2 - 1 > 0 and f64 cannot tell: q2 starts at
    /// 1 + 2^-80 (which rounds down to 1 in f64).
    fn just_outside_the_sphere() -> [QI; NV] {
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let above_one = BigRational::one() + BigRational::new(1.into(), num_bigint::BigInt::from(1) << 80);
        [QI::new(q(-1, 1), q(1, 1)), QI::new(above_one, q(2, 1)), QI::new(q(0, 1), q(1, 2)), QI::new(q(0, 1), q(1, 2))]
    }

    fn table1_instance() -> Instance {
        let rho = [rug::Rational::from((39, 10)), rug::Rational::from((81, 25)), rug::Rational::from((81, 25))];
        build_instance(&Design::unit(), Om::One, &rho).unwrap()
    }

    /// MPFR at 64 bits cannot tell either, the exact arithmetic can: each such test counts against
    /// both budgets, and the exact one runs out first.
    #[test]
    fn exact_tests_beyond_the_budget_are_refused() {
        let mut ck = Checker::new(&table1_instance(), 64);
        let b = just_outside_the_sphere();
        let t = Test::Natural(3);
        assert!(!holds(&ck.fast, &b.each_ref().map(|x| F64I::of_interval(x, &())), &b, &t), "f64 must not decide this test");
        assert!(!holds(&ck.mpfr, &b.each_ref().map(|x| MpfrI::of_interval(x, &64)), &b, &t), "MPFR at 64 bits must not decide it");
        for _ in 0..MAX_EXACT_TESTS {
            assert_eq!(ck.decide(&b, &t), Ok(true));
        }
        match ck.decide(&b, &t) {
            Err(VerifyError::Malformed(m)) => assert!(m.contains(&format!("more than {MAX_EXACT_TESTS} tests need exact arithmetic")), "{m}"),
            other => panic!("{other:?}"),
        }
    }

    /// At 128 bits MPFR decides it: no exact test, but the MPFR budget is finite too.
    #[test]
    fn mpfr_tests_beyond_the_budget_are_refused() {
        let mut ck = Checker::new(&table1_instance(), 128);
        let b = just_outside_the_sphere();
        for _ in 0..MAX_MPFR_TESTS {
            assert_eq!(ck.decide(&b, &Test::Natural(3)), Ok(true));
        }
        assert_eq!(ck.passes.exact_runs(), 0, "MPFR decided every test");
        match ck.decide(&b, &Test::Natural(3)) {
            Err(VerifyError::Malformed(m)) => assert!(m.contains(&format!("more than {MAX_MPFR_TESTS} tests need MPFR arithmetic")), "{m}"),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn superseded_schemas_are_refused_by_name() {
        for (old, new) in [("rps3/dkp/1", "rps3/dkp/3"), ("rps3/dkp/2", "rps3/dkp/3"), ("rps3/dkp/4", "rps3/dkp/5")] {
            assert_eq!(superseded(old), Some(VerifyError::Malformed(format!("{old} is a superseded schema; re-solve to get {new}"))));
        }
        assert_eq!(superseded("rps3/dkp/3"), None);
    }
}
