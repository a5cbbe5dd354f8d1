//! Exact rational interval arithmetic for the verifier, on `num-rational` big rationals: a
//! second big-number library, independent of the GMP that the producers use, so that a misuse of
//! one library cannot confirm itself. No rounding anywhere: every enclosure is exact. And
//! [`Enclosure`], the interval operations the DKP checkers' forms need, in three arithmetics.

use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use crate::interval::{MpfrI, F64I};
use std::str::FromStr;

/// A closed interval [lo, hi] with exact rational endpoints.
#[derive(Clone, Debug, PartialEq)]
pub struct QI {
    pub lo: BigRational,
    pub hi: BigRational,
}

/// Parses an exact rational written as "p", "-p" or "p/q".
pub fn parse_q(s: &str) -> Result<BigRational, String> {
    let t = s.trim();
    if t.is_empty() || t.len() > 4000 {
        return Err(format!("not a rational number: {s:?}"));
    }
    let r = BigRational::from_str(t).map_err(|_| format!("not a rational number: {s:?}"))?;
    Ok(r)
}

impl QI {
    pub fn point(x: BigRational) -> QI {
        QI { lo: x.clone(), hi: x }
    }
    pub fn new(lo: BigRational, hi: BigRational) -> QI {
        QI { lo, hi }
    }
    /// (lo + hi) / 2, exactly.
    pub fn midpoint(&self) -> BigRational {
        (&self.lo + &self.hi) / BigRational::from_integer(BigInt::from(2))
    }
    pub fn contains_zero(&self) -> bool {
        !self.lo.is_positive() && !self.hi.is_negative()
    }
    pub fn add(&self, o: &QI) -> QI {
        QI { lo: &self.lo + &o.lo, hi: &self.hi + &o.hi }
    }
    pub fn sub(&self, o: &QI) -> QI {
        QI { lo: &self.lo - &o.hi, hi: &self.hi - &o.lo }
    }
    pub fn mul(&self, o: &QI) -> QI {
        let c = [&self.lo * &o.lo, &self.lo * &o.hi, &self.hi * &o.lo, &self.hi * &o.hi];
        let mut lo = c[0].clone();
        let mut hi = c[0].clone();
        for v in &c[1..] {
            if *v < lo {
                lo = v.clone();
            }
            if *v > hi {
                hi = v.clone();
            }
        }
        QI { lo, hi }
    }
    pub fn scale(&self, k: &BigRational) -> QI {
        let a = &self.lo * k;
        let b = &self.hi * k;
        if a <= b { QI { lo: a, hi: b } } else { QI { lo: b, hi: a } }
    }
    /// x^n, tight: even powers of an interval around 0 start at 0.
    pub fn powi(&self, n: u32) -> QI {
        if n == 0 {
            return QI::point(BigRational::one());
        }
        let pl = num_traits::pow(self.lo.clone(), n as usize);
        let ph = num_traits::pow(self.hi.clone(), n as usize);
        if n % 2 == 1 {
            QI { lo: pl, hi: ph }
        } else if !self.lo.is_negative() {
            QI { lo: pl, hi: ph }
        } else if !self.hi.is_positive() {
            QI { lo: ph, hi: pl }
        } else {
            QI { lo: BigRational::zero(), hi: if pl > ph { pl } else { ph } }
        }
    }
    /// True when self lies in the open interior of `o`.
    pub fn interior_of(&self, o: &QI) -> bool {
        o.lo < self.lo && self.hi < o.hi
    }
    pub fn subset_of(&self, o: &QI) -> bool {
        o.lo <= self.lo && self.hi <= o.hi
    }
    pub fn mid(&self) -> BigRational {
        (&self.lo + &self.hi) / BigRational::from_integer(BigInt::from(2))
    }
}

/// [floor(sqrt(3) 2^k) / 2^k, (floor(sqrt(3) 2^k) + 1) / 2^k], an exact enclosure of sqrt 3,
/// by an integer square root of 3 * 4^k.
pub fn sqrt3_enclosure(bits: u32) -> QI {
    let n: BigUint = BigUint::from(3u32) << (2 * bits as usize);
    let r = n.sqrt();
    let den = BigInt::one() << bits as usize;
    let lo = BigRational::new(BigInt::from(r.clone()), den.clone());
    let hi = BigRational::new(BigInt::from(r + 1u32), den);
    QI { lo, hi }
}

/// Exact rational bounds of sqrt(x) for x >= 0, with relative accuracy about 2^-64:
/// [isqrt(floor(x 4^m)) / 2^m, (isqrt(ceil(x 4^m)) + 1) / 2^m].
pub fn sqrt_bounds(x: &BigRational) -> (BigRational, BigRational) {
    sqrt_bounds_bits(x, 64)
}

/// `sqrt_bounds` with relative accuracy about 2^-bits.
pub fn sqrt_bounds_bits(x: &BigRational, bits: u64) -> (BigRational, BigRational) {
    if !x.is_positive() {
        return (BigRational::zero(), BigRational::zero());
    }
    let nb = x.numer().bits() as i64;
    let db = x.denom().bits() as i64;
    // sqrt(x) ~ 2^((nb - db) / 2): m such that sqrt(x) 2^m has at least 64 bits.
    let m = (bits as i64 - (nb - db) / 2 + 1).max(0) as usize;
    let scaled = x * BigRational::from_integer(BigInt::one() << (2 * m));
    let fl = scaled.floor().to_integer();
    let ce = scaled.ceil().to_integer();
    let den = BigInt::one() << m;
    let lo = BigRational::new(BigInt::from(fl.magnitude().sqrt()), den.clone());
    let hi = BigRational::new(BigInt::from(ce.magnitude().sqrt() + 1u32), den);
    (lo, hi)
}

/// Converts a rug rational (the robot model's coefficients) exactly.
pub fn from_rug(r: &rug::Rational) -> BigRational {
    let n = BigInt::from_str(&r.numer().to_string()).expect("integer text");
    let d = BigInt::from_str(&r.denom().to_string()).expect("integer text");
    BigRational::new(n, d)
}

/// Converts to a rug rational exactly (for the f64 fast path).
pub fn to_rug(r: &BigRational) -> rug::Rational {
    let n = rug::Integer::from_str_radix(&r.numer().to_string(), 10).expect("integer text");
    let d = rug::Integer::from_str_radix(&r.denom().to_string(), 10).expect("integer text");
    rug::Rational::from((n, d))
}

/// The smallest outward-rounded f64 interval that holds the exact rational `q`.
pub fn f64_of(q: &BigRational) -> F64I {
    F64I::from_rational(&to_rug(q))
}

/// An outward-rounded f64 interval that holds the exact interval `x`.
pub fn f64_outer(x: &QI) -> F64I {
    F64I::new(f64_of(&x.lo).lo, f64_of(&x.hi).hi)
}

/// An f64 interval inside the exact interval `x` (inward rounding), or None when no f64 interval
/// fits. A Krawczyk image in f64 that lies in its interior lies in the interior of `x`.
pub fn f64_inner(x: &QI) -> Option<F64I> {
    let (lo, hi) = (f64_of(&x.lo).hi, f64_of(&x.hi).lo);
    (lo <= hi).then(|| F64I::new(lo, hi))
}

/// What the checkers' interval forms need from an interval type, so that one formula runs in
/// outward-rounded f64 (fast, may fail to decide), in outward-rounded MPFR at a precision chosen
/// from the input's numbers (slower, decides nearly everything the exact arithmetic does) and in
/// exact rationals (slowest, decides whenever the form itself does). Every operation encloses the
/// exact result, so each test is sound in all three: a test that holds on an enclosure holds on
/// the exact value.
pub trait Enclosure: Clone {
    /// What building an enclosure from a number needs: nothing for f64 and exact, the precision
    /// in bits for MPFR.
    type Ctx;
    /// An enclosure of the exact rational `q` (a point for QI, two neighbours for f64 and MPFR).
    fn of(q: &BigRational, ctx: &Self::Ctx) -> Self;
    /// An enclosure of the exact interval `x`.
    fn of_interval(x: &QI, ctx: &Self::Ctx) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    /// Product with a constant from [`Enclosure::of`] (exactly: two products instead of four).
    fn scale_by(&self, k: &Self) -> Self;
    fn powi(&self, n: u32) -> Self;
    /// An enclosure of {sqrt t : t in self, t >= 0}, None when every point is negative. `bits`:
    /// the relative accuracy of the exact type's rational bounds (the others round at their own
    /// precision).
    fn sqrt(&self, bits: u64) -> Option<Self>;
    fn hull(&self, o: &Self) -> Self;
    /// The intersection, None when empty.
    fn intersect(&self, o: &Self) -> Option<Self>;
    fn contains_zero(&self) -> bool;
    /// Every point is positive (lo > 0).
    fn is_positive(&self) -> bool;
    /// Every point is negative (hi < 0).
    fn is_negative(&self) -> bool;
    /// The two intervals are disjoint.
    fn misses(&self, o: &Self) -> bool;
    /// self is a subset of `o` (closed).
    fn within(&self, o: &Self) -> bool;
    /// self lies in the open interior of the exact interval `x` (decided without rounding `x`
    /// outward: exactly against its rational endpoints).
    fn interior_of_exact(&self, x: &QI) -> bool;
    /// self is a subset of the exact interval `x`, decided exactly.
    fn within_exact(&self, x: &QI) -> bool;
}

impl Enclosure for QI {
    type Ctx = ();
    fn of(q: &BigRational, _: &()) -> QI {
        QI::point(q.clone())
    }
    fn of_interval(x: &QI, _: &()) -> QI {
        x.clone()
    }
    fn add(&self, o: &QI) -> QI {
        QI::add(self, o)
    }
    fn sub(&self, o: &QI) -> QI {
        QI::sub(self, o)
    }
    fn mul(&self, o: &QI) -> QI {
        QI::mul(self, o)
    }
    fn neg(&self) -> QI {
        QI::new(-self.hi.clone(), -self.lo.clone())
    }
    fn scale_by(&self, k: &QI) -> QI {
        if k.lo == k.hi { self.scale(&k.lo) } else { QI::mul(self, k) }
    }
    fn powi(&self, n: u32) -> QI {
        QI::powi(self, n)
    }
    fn sqrt(&self, bits: u64) -> Option<QI> {
        if self.hi.is_negative() {
            return None;
        }
        let lo = if self.lo.is_positive() { sqrt_bounds_bits(&self.lo, bits).0 } else { BigRational::zero() };
        Some(QI::new(lo, sqrt_bounds_bits(&self.hi, bits).1))
    }
    fn hull(&self, o: &QI) -> QI {
        let lo = if self.lo <= o.lo { &self.lo } else { &o.lo };
        let hi = if self.hi >= o.hi { &self.hi } else { &o.hi };
        QI::new(lo.clone(), hi.clone())
    }
    fn intersect(&self, o: &QI) -> Option<QI> {
        let lo = if self.lo >= o.lo { &self.lo } else { &o.lo };
        let hi = if self.hi <= o.hi { &self.hi } else { &o.hi };
        (lo <= hi).then(|| QI::new(lo.clone(), hi.clone()))
    }
    fn contains_zero(&self) -> bool {
        QI::contains_zero(self)
    }
    fn is_positive(&self) -> bool {
        self.lo.is_positive()
    }
    fn is_negative(&self) -> bool {
        self.hi.is_negative()
    }
    fn misses(&self, o: &QI) -> bool {
        self.hi < o.lo || o.hi < self.lo
    }
    fn within(&self, o: &QI) -> bool {
        self.subset_of(o)
    }
    fn interior_of_exact(&self, x: &QI) -> bool {
        self.interior_of(x)
    }
    fn within_exact(&self, x: &QI) -> bool {
        self.subset_of(x)
    }
}

impl Enclosure for F64I {
    type Ctx = ();
    fn of(q: &BigRational, _: &()) -> F64I {
        f64_of(q)
    }
    fn of_interval(x: &QI, _: &()) -> F64I {
        f64_outer(x)
    }
    fn add(&self, o: &F64I) -> F64I {
        F64I::add(*self, *o)
    }
    fn sub(&self, o: &F64I) -> F64I {
        F64I::sub(*self, *o)
    }
    fn mul(&self, o: &F64I) -> F64I {
        F64I::mul(*self, *o)
    }
    fn neg(&self) -> F64I {
        F64I::neg(*self)
    }
    fn scale_by(&self, k: &F64I) -> F64I {
        F64I::mul(*self, *k)
    }
    fn powi(&self, n: u32) -> F64I {
        F64I::powi(*self, n)
    }
    fn sqrt(&self, _: u64) -> Option<F64I> {
        F64I::sqrt(*self)
    }
    fn hull(&self, o: &F64I) -> F64I {
        F64I::hull(*self, *o)
    }
    fn intersect(&self, o: &F64I) -> Option<F64I> {
        F64I::intersect(*self, *o)
    }
    fn contains_zero(&self) -> bool {
        F64I::contains_zero(*self)
    }
    fn is_positive(&self) -> bool {
        self.lo > 0.0
    }
    fn is_negative(&self) -> bool {
        self.hi < 0.0
    }
    fn misses(&self, o: &F64I) -> bool {
        self.hi < o.lo || o.hi < self.lo
    }
    fn within(&self, o: &F64I) -> bool {
        o.lo <= self.lo && self.hi <= o.hi
    }
    fn interior_of_exact(&self, x: &QI) -> bool {
        f64_inner(x).is_some_and(|inner| self.interior_of(inner))
    }
    fn within_exact(&self, x: &QI) -> bool {
        f64_inner(x).is_some_and(|inner| self.within(&inner))
    }
}

/// The budget of the slower passes of a checker's tests: a test runs in f64; where that does not
/// decide, in MPFR (counted); where that does not decide either, exactly (counted). Beyond either
/// limit the certificate is refused as malformed: the limits bound the work a file can ask for.
pub struct Passes {
    max_mpfr: usize,
    max_exact: usize,
    mpfr_runs: usize,
    exact_runs: usize,
}

impl Passes {
    pub fn new(max_mpfr: usize, max_exact: usize) -> Passes {
        Passes { max_mpfr, max_exact, mpfr_runs: 0, exact_runs: 0 }
    }
    /// Whether the test holds, by the first pass that decides it (a pass that says "no" only
    /// hands it on; the exact pass has the last word).
    pub fn decide(&mut self, fast: impl FnOnce() -> bool, mpfr: impl FnOnce() -> bool, exact: impl FnOnce() -> bool) -> Result<bool, super::VerifyError> {
        if fast() {
            return Ok(true);
        }
        self.mpfr_runs += 1;
        if self.mpfr_runs > self.max_mpfr {
            return Err(super::VerifyError::Malformed(format!("more than {} tests need MPFR arithmetic (f64 does not decide them): above the limit", self.max_mpfr)));
        }
        if mpfr() {
            return Ok(true);
        }
        self.exact_runs += 1;
        if self.exact_runs > self.max_exact {
            return Err(super::VerifyError::Malformed(format!("more than {} tests need exact arithmetic (f64 and MPFR do not decide them): above the limit", self.max_exact)));
        }
        Ok(exact())
    }
    /// How many tests needed MPFR so far.
    pub fn mpfr_runs(&self) -> usize {
        self.mpfr_runs
    }
    /// How many tests needed the exact arithmetic so far.
    pub fn exact_runs(&self) -> usize {
        self.exact_runs
    }
}

/// Highest precision of the MPFR pass (400-digit numbers, `input::MAX_DIGITS`, ask for 5,444).
pub const MAX_MPFR_PREC: u32 = 8_192;

/// The MPFR pass's precision for a certificate, from the numbers it writes: 4 x the bits of its
/// longest digit run + 128, so that the products the forms take of a box's endpoints (degree 4
/// per monomial and more) stay nearly exact; at least 128 bits (f64 has already failed), at
/// most [`MAX_MPFR_PREC`]. Only tightness depends on it: every precision rounds outward.
pub fn mpfr_precision(v: &serde_json::Value) -> u32 {
    fn longest_run(v: &serde_json::Value) -> usize {
        match v {
            serde_json::Value::String(s) => s.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0),
            serde_json::Value::Array(a) => a.iter().map(longest_run).max().unwrap_or(0),
            serde_json::Value::Object(o) => o.values().map(longest_run).max().unwrap_or(0),
            _ => 0,
        }
    }
    // log2(10) < 3.33
    let bits = (longest_run(v) as u64 * 333).div_ceil(100);
    (4 * bits + 128).clamp(128, MAX_MPFR_PREC as u64) as u32
}

/// MPFR endpoints compared with the exact rational endpoints of `x` (rug compares a Float with a
/// Rational exactly).
fn mpfr_vs_exact(m: &MpfrI, x: &QI, strict: bool) -> bool {
    let (lo, hi) = (to_rug(&x.lo), to_rug(&x.hi));
    if strict { m.lo > lo && m.hi < hi } else { m.lo >= lo && m.hi <= hi }
}

impl Enclosure for MpfrI {
    /// The precision in bits.
    type Ctx = u32;
    fn of(q: &BigRational, prec: &u32) -> MpfrI {
        MpfrI::from_rational(&to_rug(q), *prec)
    }
    fn of_interval(x: &QI, prec: &u32) -> MpfrI {
        MpfrI::from_rational_bounds(&to_rug(&x.lo), &to_rug(&x.hi), *prec)
    }
    fn add(&self, o: &MpfrI) -> MpfrI {
        MpfrI::add(self, o)
    }
    fn sub(&self, o: &MpfrI) -> MpfrI {
        MpfrI::sub(self, o)
    }
    fn mul(&self, o: &MpfrI) -> MpfrI {
        MpfrI::mul(self, o)
    }
    fn neg(&self) -> MpfrI {
        MpfrI::neg(self)
    }
    fn scale_by(&self, k: &MpfrI) -> MpfrI {
        MpfrI::mul(self, k)
    }
    fn powi(&self, n: u32) -> MpfrI {
        MpfrI::powi(self, n)
    }
    fn sqrt(&self, _: u64) -> Option<MpfrI> {
        MpfrI::sqrt(self)
    }
    fn hull(&self, o: &MpfrI) -> MpfrI {
        MpfrI::hull(self, o)
    }
    fn intersect(&self, o: &MpfrI) -> Option<MpfrI> {
        MpfrI::intersect(self, o)
    }
    fn contains_zero(&self) -> bool {
        MpfrI::contains_zero(self)
    }
    fn is_positive(&self) -> bool {
        MpfrI::is_positive(self)
    }
    fn is_negative(&self) -> bool {
        MpfrI::is_negative(self)
    }
    fn misses(&self, o: &MpfrI) -> bool {
        self.hi < o.lo || o.hi < self.lo
    }
    fn within(&self, o: &MpfrI) -> bool {
        self.subset_of(o)
    }
    fn interior_of_exact(&self, x: &QI) -> bool {
        mpfr_vs_exact(self, x, true)
    }
    fn within_exact(&self, x: &QI) -> bool {
        mpfr_vs_exact(self, x, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn sqrt3_enclosure_brackets_sqrt3() {
        let s = sqrt3_enclosure(64);
        let three = BigRational::from_integer(BigInt::from(3));
        assert!(&s.lo * &s.lo < three && three < &s.hi * &s.hi);
    }
    #[test]
    fn sqrt_bounds_bracket_the_root() {
        for t in ["2", "1/3", "9/4", "1/1000000000000000000000", "123456789012345678901234567890", "0"] {
            let x = parse_q(t).unwrap();
            let (lo, hi) = sqrt_bounds(&x);
            assert!(&lo * &lo <= x && x <= &hi * &hi, "{t}");
            if x.is_positive() {
                // relative accuracy well below f64's
                let rel = (&hi - &lo) / &lo;
                assert!(rel < parse_q("1/1000000000000000000").unwrap(), "{t}");
            }
        }
        assert_eq!(sqrt_bounds(&parse_q("9/4").unwrap()).0, parse_q("3/2").unwrap());
    }
    #[test]
    fn even_power_of_straddling_interval() {
        let x = QI::new(parse_q("-2").unwrap(), parse_q("1").unwrap());
        let p = x.powi(2);
        assert_eq!(p.lo, BigRational::zero());
        assert_eq!(p.hi, parse_q("4").unwrap());
    }
    #[test]
    fn f64_outer_holds_and_f64_inner_is_held() {
        let exact = |x: f64| BigRational::from_float(x).unwrap();
        for (lo, hi) in [("1/3", "2/3"), ("-2/7", "5"), ("1/1024", "3/4"), ("-1/10", "-1/11")] {
            let x = QI::new(parse_q(lo).unwrap(), parse_q(hi).unwrap());
            let o = f64_outer(&x);
            assert!(exact(o.lo) <= x.lo && x.hi <= exact(o.hi), "{lo}, {hi}");
            let i = f64_inner(&x).unwrap();
            assert!(x.lo <= exact(i.lo) && exact(i.hi) <= x.hi, "{lo}, {hi}");
        }
        // dyadic endpoints are f64 numbers: both roundings are exact
        let x = QI::new(parse_q("1/1024").unwrap(), parse_q("3/4").unwrap());
        assert_eq!(f64_outer(&x), f64_inner(&x).unwrap());
        // no f64 interval lies inside a non-dyadic point
        assert!(f64_inner(&QI::point(parse_q("1/3").unwrap())).is_none());
        // interior in f64 is decided against the exact interval
        let x = QI::new(parse_q("1/3").unwrap(), parse_q("2/3").unwrap());
        assert!(F64I::new(0.34, 0.66).interior_of_exact(&x));
        assert!(!F64I::new(1.0 / 3.0 - 1e-17, 0.5).interior_of_exact(&x));
        // and in MPFR exactly against the rational endpoints
        let third = MpfrI::of(&parse_q("1/3").unwrap(), &200);
        assert!(!third.interior_of_exact(&x) && !third.within_exact(&x));
        assert!(MpfrI::of(&parse_q("1/2").unwrap(), &200).interior_of_exact(&x));
    }
    #[test]
    fn mpfr_precision_follows_the_longest_number() {
        assert_eq!(mpfr_precision(&serde_json::json!({"a": ["1/3", "7"]})), 4 * 4 + 128);
        let long = "9".repeat(400);
        assert_eq!(mpfr_precision(&serde_json::json!({"t": [format!("s0:{long}/2")]})), 4 * 1332 + 128);
        assert_eq!(mpfr_precision(&serde_json::json!({"t": "9".repeat(4000)})), MAX_MPFR_PREC);
    }
    #[test]
    fn parse_rejects_junk() {
        assert!(parse_q("1/0").is_err() || parse_q("1/0").is_ok_and(|_| false));
        assert!(parse_q("abc").is_err());
        assert!(parse_q("").is_err());
    }
}
