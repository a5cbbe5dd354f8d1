//! Polynomials in four unknowns compiled for fast evaluation over f64 boxes (the solver's hot
//! path). The evaluation form is the canonical monomial sum
//! `sum_t c_t * prod_i X_i^{e_ti}` with tight powers, the same form the verifier uses, so
//! whatever the solver proves with it the verifier's (tighter, exact) evaluation proves too.

use crate::interval::F64I;
use crate::poly::MPoly;

/// Number of unknowns of a DKP search (z and three quaternion coordinates).
pub const NV: usize = 4;
/// A box in the four unknowns.
pub type Box4 = [F64I; NV];

/// Highest exponent per variable supported by the power tables.
const MAXDEG: usize = 12;
/// Relative bound on the rounding errors of one evaluation (see `CompiledPoly::eval`): 2^-44.
const ROUNDING_GAMMA: f64 = 5.684341886080802e-14;
/// Relative bound on the rounding of a power chain (see `PowerTable::new`): 2^-48.
const POWER_GAMMA: f64 = 3.552713678800501e-15;
/// Absolute allowance for underflow in the products (each costs at most 2^-1074).
const UNDERFLOW_ALLOWANCE: f64 = 1e-300;
/// Most terms a compiled polynomial may have (keeps the rounding count per endpoint below 60).
const MAX_TERMS: usize = 48;

/// One term: an enclosure of the coefficient and the exponents.
#[derive(Clone, Debug)]
struct Term {
    coef: F64I,
    /// Midpoint of `coef` (plain f64 evaluation).
    coef_mid: f64,
    exps: [u8; NV],
    /// The nonzero exponents as (variable, exponent), `nf` of them: the hot loop skips the rest.
    factors: [(u8, u8); NV],
    nf: u8,
}

impl Term {
    fn new(coef: F64I, exps: [u8; NV]) -> Term {
        let mut factors = [(0u8, 0u8); NV];
        let mut nf = 0;
        for i in 0..NV {
            if exps[i] > 0 {
                factors[nf] = (i as u8, exps[i]);
                nf += 1;
            }
        }
        Term { coef, coef_mid: coef.mid(), exps, factors, nf: nf as u8 }
    }
}

/// A compiled polynomial: terms plus the constant subtracted from it as an interval
/// (the parameter, e.g. [c] for F3 - c).
#[derive(Clone, Debug)]
pub struct CompiledPoly {
    terms: Vec<Term>,
    maxdeg: [usize; NV],
}

/// Powers X_i^k for k = 0..=maxdeg, computed once per box and shared by all polynomials.
pub struct PowerTable {
    pw: [[F64I; MAXDEG + 1]; NV],
}

impl PowerTable {
    /// Tight powers (even powers of an interval around 0 start at 0), from chains of plain
    /// products of the endpoint magnitudes widened by a relative 2^-48 (k <= 12 roundings cost
    /// at most (1 + 2^-53)^12 - 1 < 2^-49) and an underflow allowance.
    pub fn new(bx: &Box4, maxdeg: &[usize; NV]) -> PowerTable {
        let mut pw = [[F64I::ONE; MAXDEG + 1]; NV];
        for i in 0..NV {
            let x = bx[i];
            pw[i][1] = x;
            let (a, b) = (x.lo.abs(), x.hi.abs());
            let (mut pa, mut pb) = (a, b);
            for k in 2..=maxdeg[i] {
                pa *= a;
                pb *= b;
                let (la, ua) = (down_rel(pa), up_rel(pa));
                let (lb, ub) = (down_rel(pb), up_rel(pb));
                let even = k % 2 == 0;
                pw[i][k] = if x.lo >= 0.0 {
                    F64I::new(la, ub)
                } else if x.hi <= 0.0 {
                    if even { F64I::new(lb, ua) } else { F64I::new(-ua, -lb) }
                } else if even {
                    F64I::new(0.0, ua.max(ub))
                } else {
                    F64I::new(-ua, ub)
                };
            }
        }
        PowerTable { pw }
    }
}

/// Lower bound of a nonnegative product chain of at most 12 roundings (see `PowerTable::new`).
#[inline(always)]
fn down_rel(p: f64) -> f64 {
    (p - p * POWER_GAMMA - UNDERFLOW_ALLOWANCE).max(0.0)
}

/// Upper bound of the same.
#[inline(always)]
fn up_rel(p: f64) -> f64 {
    p + p * POWER_GAMMA + UNDERFLOW_ALLOWANCE
}

impl CompiledPoly {
    /// Compiles `p` (4 variables) minus the interval constant `minus` (rational enclosure already
    /// converted outward).
    pub fn new(p: &MPoly, minus: F64I) -> CompiledPoly {
        assert_eq!(p.nvars(), NV);
        let mut terms = Vec::new();
        let mut constant = F64I::ZERO;
        let mut maxdeg = [0usize; NV];
        for (e, c) in p.terms() {
            let coef = F64I::from_rational(c);
            if e.iter().all(|&k| k == 0) {
                constant = constant.add(coef);
                continue;
            }
            let mut exps = [0u8; NV];
            for i in 0..NV {
                assert!((e[i] as usize) <= MAXDEG, "degree too high for the compiled form");
                exps[i] = e[i] as u8;
                maxdeg[i] = maxdeg[i].max(e[i] as usize);
            }
            terms.push(Term::new(coef, exps));
        }
        let constant = constant.sub(minus);
        terms.push(Term::new(constant, [0; NV]));
        assert!(terms.len() <= MAX_TERMS, "too many terms for the compiled form's rounding bound");
        CompiledPoly { terms, maxdeg }
    }
    pub fn maxdeg(&self) -> [usize; NV] {
        self.maxdeg
    }
    /// The same polynomial minus a further interval constant (the constant term is the last).
    pub fn minus_constant(&self, minus: F64I) -> CompiledPoly {
        let mut c = self.clone();
        if let Some(t) = c.terms.last_mut() {
            debug_assert!(t.nf == 0);
            *t = Term::new(t.coef.sub(minus), [0; NV]);
        }
        c
    }
    /// Natural interval extension over the box whose powers are in `pt`.
    ///
    /// Hand-written because no interval crate does this cheaply: the endpoint products and sums
    /// run in plain round-to-nearest, and the result is widened once by a bound on all their
    /// rounding errors, gamma * sum_t |term_t| with gamma = 2^-44 (far above the (k + 1) u,
    /// u = 2^-53, that k <= 60 roundings per endpoint can cost; `new` keeps k small), plus an
    /// underflow allowance. That encloses the exact value of the canonical form over the
    /// enclosures in `pt` (the coefficients and powers are themselves outward enclosures), at a
    /// third of the cost of rounding every operation outward. Non-finite results widen to the
    /// whole line.
    #[inline]
    pub fn eval(&self, pt: &PowerTable) -> F64I {
        let (mut lo, mut hi, mut mag) = (0.0f64, 0.0f64, 0.0f64);
        for t in &self.terms {
            let (mut a, mut b) = (t.coef.lo, t.coef.hi);
            for &(i, k) in &t.factors[..t.nf as usize] {
                let p = pt.pw[i as usize][k as usize];
                let (w, x, y, z) = (a * p.lo, a * p.hi, b * p.lo, b * p.hi);
                a = w.min(x).min(y.min(z));
                b = w.max(x).max(y.max(z));
            }
            lo += a;
            hi += b;
            mag += a.abs().max(b.abs());
        }
        let err = mag * ROUNDING_GAMMA + UNDERFLOW_ALLOWANCE;
        let (lo, hi) = (lo - err, hi + err);
        if lo.is_finite() && hi.is_finite() { F64I::new(lo, hi) } else { F64I::ENTIRE }
    }
    /// Natural interval extension computing each power on the fly: cheaper than a power table
    /// for polynomials with few terms (the leg-sum remainder used by the narrowing).
    pub fn eval_box(&self, bx: &Box4) -> F64I {
        let mut acc = F64I::ZERO;
        for t in &self.terms {
            let mut v = t.coef;
            for i in 0..NV {
                let k = t.exps[i] as u32;
                if k > 0 {
                    v = v.mul(bx[i].powi(k));
                }
            }
            acc = acc.add(v);
        }
        acc
    }
    /// Plain f64 value at a point (no rounding control: only guides Newton, never decides).
    pub fn eval_f64(&self, x: &[f64; NV]) -> f64 {
        self.eval_f64_with(&PointPowers::new(x))
    }
    /// Plain f64 value with the point's powers precomputed (several polynomials, one point).
    #[inline]
    pub fn eval_f64_with(&self, pp: &PointPowers) -> f64 {
        let mut acc = 0.0;
        for t in &self.terms {
            let mut v = t.coef_mid;
            for &(i, k) in &t.factors[..t.nf as usize] {
                v *= pp.pw[i as usize][k as usize];
            }
            acc += v;
        }
        acc
    }
}

/// Powers x_i^k (plain f64) of one point, for guiding computations (Newton, preconditioners).
pub struct PointPowers {
    pw: [[f64; MAXDEG + 1]; NV],
}

impl PointPowers {
    pub fn new(x: &[f64; NV]) -> PointPowers {
        let mut pw = [[1.0; MAXDEG + 1]; NV];
        for i in 0..NV {
            for k in 1..=MAXDEG {
                pw[i][k] = pw[i][k - 1] * x[i];
            }
        }
        PointPowers { pw }
    }
}

/// The maximum of the per-variable degrees of several polynomials.
pub fn max_degrees<'a, I: IntoIterator<Item = &'a CompiledPoly>>(ps: I) -> [usize; NV] {
    let mut m = [0usize; NV];
    for p in ps {
        for i in 0..NV {
            m[i] = m[i].max(p.maxdeg[i]);
        }
    }
    m
}

impl CompiledPoly {
    /// The partial derivative with respect to `var`, computed on the compiled terms (the
    /// constant subtracted by `new` drops out).
    pub fn derivative(&self, var: usize) -> CompiledPoly {
        let mut terms = Vec::new();
        let mut maxdeg = [0usize; NV];
        for t in &self.terms {
            let k = t.exps[var];
            if k == 0 {
                continue;
            }
            let mut exps = t.exps;
            exps[var] = k - 1;
            for i in 0..NV {
                maxdeg[i] = maxdeg[i].max(exps[i] as usize);
            }
            terms.push(Term::new(t.coef.scale(k as f64), exps));
        }
        if terms.is_empty() {
            terms.push(Term::new(F64I::ZERO, [0; NV]));
        }
        CompiledPoly { terms, maxdeg }
    }
}

/// The centred (mean-value) form of `f` over a box: f(m) + sum_i df/dx_i(X) (X_i - m_i), with m
/// the exact midpoint of the box (callers check exactness). `grads` are the compiled partial
/// derivatives of `f`.
pub fn eval_centred(f: &CompiledPoly, grads: &[CompiledPoly], bx: &Box4, m: &[f64; NV], maxdeg: &[usize; NV], pt: &PowerTable) -> F64I {
    let mbox: Box4 = [F64I::point(m[0]), F64I::point(m[1]), F64I::point(m[2]), F64I::point(m[3])];
    let ptm = PowerTable::new(&mbox, maxdeg);
    let mut acc = f.eval(&ptm);
    for i in 0..NV {
        let g = grads[i].eval(pt);
        acc = acc.add(g.mul(bx[i].sub(F64I::point(m[i]))));
    }
    acc
}

/// The midpoint of each coordinate, or None when some midpoint is not exactly (lo + hi) / 2.
pub fn exact_midpoint(bx: &Box4) -> Option<[f64; NV]> {
    let mut m = [0.0; NV];
    for i in 0..NV {
        let c = bx[i].mid();
        // exact iff both halves have the same width when computed exactly
        if (c - bx[i].lo) != (bx[i].hi - c) || !c.is_finite() {
            return None;
        }
        m[i] = c;
    }
    Some(m)
}
