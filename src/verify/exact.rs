//! Exact rational interval arithmetic for the verifier, on `num-rational` big rationals: a
//! second big-number library, independent of the GMP that the producers use, so that a misuse of
//! one library cannot confirm itself. No rounding anywhere: every enclosure is exact.

use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use crate::interval::F64I;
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
/// outward-rounded f64 (fast, may fail to decide) and in exact rationals (slow, decides whenever
/// the form itself does). Every operation encloses the exact result, so each test below is sound
/// in both: a test that holds on an enclosure holds on the exact value.
pub trait Enclosure: Clone {
    /// An enclosure of the exact rational `q` (a point for QI, two neighbours for f64).
    fn of(q: &BigRational) -> Self;
    /// An enclosure of the exact interval `x`.
    fn of_interval(x: &QI) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    /// Product with a constant from [`Enclosure::of`] (exactly: two products instead of four).
    fn scale_by(&self, k: &Self) -> Self;
    fn powi(&self, n: u32) -> Self;
    fn contains_zero(&self) -> bool;
    /// Every point is positive (lo > 0).
    fn is_positive(&self) -> bool;
    /// Every point is negative (hi < 0).
    fn is_negative(&self) -> bool;
    /// The two intervals are disjoint.
    fn misses(&self, o: &Self) -> bool;
    /// self lies in the open interior of the exact interval `x` (decided without rounding `x`
    /// outward: for f64, against its inward rounding).
    fn interior_of_exact(&self, x: &QI) -> bool;
}

impl Enclosure for QI {
    fn of(q: &BigRational) -> QI {
        QI::point(q.clone())
    }
    fn of_interval(x: &QI) -> QI {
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
    fn scale_by(&self, k: &QI) -> QI {
        if k.lo == k.hi { self.scale(&k.lo) } else { QI::mul(self, k) }
    }
    fn powi(&self, n: u32) -> QI {
        QI::powi(self, n)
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
    fn interior_of_exact(&self, x: &QI) -> bool {
        self.interior_of(x)
    }
}

impl Enclosure for F64I {
    fn of(q: &BigRational) -> F64I {
        f64_of(q)
    }
    fn of_interval(x: &QI) -> F64I {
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
    fn scale_by(&self, k: &F64I) -> F64I {
        F64I::mul(*self, *k)
    }
    fn powi(&self, n: u32) -> F64I {
        F64I::powi(*self, n)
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
    fn interior_of_exact(&self, x: &QI) -> bool {
        f64_inner(x).is_some_and(|inner| self.interior_of(inner))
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
    fn parse_rejects_junk() {
        assert!(parse_q("1/0").is_err() || parse_q("1/0").is_ok_and(|_| false));
        assert!(parse_q("abc").is_err());
        assert!(parse_q("").is_err());
    }
}
