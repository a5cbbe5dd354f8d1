//! MPFR intervals: endpoints are `rug::Float`s at a precision the caller chooses.
//!
//! Every endpoint is computed by one correctly rounded MPFR operation whose rounding direction is
//! written at the call site: `Round::Down` for `lo`, `Round::Up` for `hi`. Correct rounding
//! towards -inf (+inf) of the exact real result gives a lower (upper) bound of it, so each
//! operation encloses the exact result of the same operation on the exact endpoints. Overflow
//! rounds to the largest finite value or to an infinity on the correct side (still a bound);
//! underflow rounds to 0 or to the smallest positive value on the correct side. A NaN can only
//! come from `inf - inf` or `0 * inf`; it widens the result to the whole line.
//!
//! Results are computed at the larger of the operands' precisions.

use super::F64I;
use rug::float::{Round, Special};
use rug::ops::Pow;
use rug::{Float, Rational};
use std::cmp::Ordering;

/// A closed interval [lo, hi] with MPFR endpoints; lo <= hi (or the whole line).
///
/// # Examples
///
/// sqrt(2) at 128 bits, the enclosure checked exactly in rationals:
///
/// ```
/// use rps3::interval::{Interval, MpfrI};
/// use rug::Rational;
///
/// let r = MpfrI::from_rational(&Rational::from(2), 128).sqrt().unwrap();
/// let (lo, hi) = (r.lo_rational().unwrap(), r.hi_rational().unwrap());
/// assert!(Rational::from(&lo * &lo) < 2 && Rational::from(&hi * &hi) > 2);
/// assert!(r.width() < 1e-37);
/// // Its square encloses 2, so the sign of x^2 - 2 there is (rightly) undecided.
/// let d = r.sqr().sub(&MpfrI::from_rational(&Rational::from(2), 128));
/// assert!(d.contains_zero());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MpfrI {
    pub lo: Float,
    pub hi: Float,
}

/// Lower bound of `val` at `prec` (one correctly rounded MPFR operation, towards -inf).
#[inline]
fn down<T>(prec: u32, val: T) -> Float
where
    Float: rug::Assign<T> + rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    Float::with_val_round(prec, val, Round::Down).0
}

/// Upper bound of `val` at `prec` (one correctly rounded MPFR operation, towards +inf).
#[inline]
fn up<T>(prec: u32, val: T) -> Float
where
    Float: rug::Assign<T> + rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    Float::with_val_round(prec, val, Round::Up).0
}

/// Sign class of an interval, for the nine-case product table.
#[derive(Clone, Copy, PartialEq, Eq)]
enum SignClass {
    /// lo >= 0
    NonNeg,
    /// hi <= 0 (and lo < 0)
    NonPos,
    /// lo < 0 < hi
    Straddles,
}

impl MpfrI {
    /// [lo, hi] from endpoints the caller already trusts (no rounding happens here).
    pub fn new(lo: Float, hi: Float) -> MpfrI {
        debug_assert!(lo.partial_cmp(&hi) != Some(Ordering::Greater), "empty interval [{lo}, {hi}]");
        MpfrI { lo, hi }
    }
    /// The degenerate interval [x, x] of an exactly known Float.
    pub fn point(x: Float) -> MpfrI {
        MpfrI { lo: x.clone(), hi: x }
    }
    pub fn zero(prec: u32) -> MpfrI {
        MpfrI::point(Float::with_val(prec, 0))
    }
    pub fn one(prec: u32) -> MpfrI {
        MpfrI::point(Float::with_val(prec, 1))
    }
    /// The whole real line.
    pub fn entire(prec: u32) -> MpfrI {
        MpfrI {
            lo: Float::with_val(prec, Special::NegInfinity),
            hi: Float::with_val(prec, Special::Infinity),
        }
    }
    /// The tightest interval at `prec` that holds the rational `r` (MPFR's mpfr_set_q rounds
    /// correctly in each direction).
    pub fn from_rational(r: &Rational, prec: u32) -> MpfrI {
        MpfrI { lo: down(prec, r), hi: up(prec, r) }
    }
    /// The tightest interval at `prec` holding [lo, hi] (both rationals, lo <= hi).
    pub fn from_rational_bounds(lo: &Rational, hi: &Rational, prec: u32) -> MpfrI {
        debug_assert!(lo <= hi, "empty rational interval");
        MpfrI { lo: down(prec, lo), hi: up(prec, hi) }
    }
    /// An interval holding the f64 interval `x` (exact when prec >= 53, outward otherwise).
    pub fn from_f64i(x: F64I, prec: u32) -> MpfrI {
        MpfrI { lo: down(prec, x.lo), hi: up(prec, x.hi) }
    }
    /// An f64 interval holding self.
    pub fn to_f64i(&self) -> F64I {
        F64I::new(self.lo.to_f64_round(Round::Down), self.hi.to_f64_round(Round::Up))
    }
    /// The working precision (the larger of the endpoints' precisions).
    pub fn prec(&self) -> u32 {
        self.lo.prec().max(self.hi.prec())
    }
    fn is_nan(&self) -> bool {
        self.lo.is_nan() || self.hi.is_nan()
    }
    /// Replaces a NaN result (from inf - inf or 0 * inf) by the whole line.
    fn or_entire(self, prec: u32) -> MpfrI {
        if self.is_nan() { MpfrI::entire(prec) } else { self }
    }
    fn sign_class(&self) -> SignClass {
        if self.lo.cmp0() != Some(Ordering::Less) {
            SignClass::NonNeg
        } else if self.hi.cmp0() != Some(Ordering::Greater) {
            SignClass::NonPos
        } else {
            SignClass::Straddles
        }
    }

    pub fn contains_zero(&self) -> bool {
        self.lo.cmp0() != Some(Ordering::Greater) && self.hi.cmp0() != Some(Ordering::Less)
    }
    /// Certainly positive: lo > 0.
    pub fn is_positive(&self) -> bool {
        self.lo.cmp0() == Some(Ordering::Greater)
    }
    /// Certainly negative: hi < 0.
    pub fn is_negative(&self) -> bool {
        self.hi.cmp0() == Some(Ordering::Less)
    }
    /// True when lo <= q <= hi (exact comparison).
    pub fn contains_rational(&self, q: &Rational) -> bool {
        self.lo <= *q && self.hi >= *q
    }
    /// The exact rational value of lo; None when lo = -inf.
    pub fn lo_rational(&self) -> Option<Rational> {
        self.lo.to_rational()
    }
    /// The exact rational value of hi; None when hi = +inf.
    pub fn hi_rational(&self) -> Option<Rational> {
        self.hi.to_rational()
    }
    /// A representable point of the interval: (lo + hi) / 2 rounded to nearest at the working
    /// precision. Rounding is monotone and lo, hi are representable, so lo <= mid <= hi.
    /// Unbounded intervals: 0 for the whole line, otherwise a finite point beyond the finite end.
    pub fn mid(&self) -> Float {
        let p = self.prec();
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, true) => {
                // lo/2 and hi/2 are exact (halving only moves the exponent); the sum of the
                // halves lies in [lo, hi] and rounding to nearest is monotone with lo, hi
                // representable, so the result stays in [lo, hi]. The clamp is a second guard.
                let a = Float::with_val(p, &self.lo / 2u32);
                let b = Float::with_val(p, &self.hi / 2u32);
                let (m, _) = Float::with_val_round(p, &a + &b, Round::Nearest);
                if m < self.lo {
                    Float::with_val(p, &self.lo)
                } else if m > self.hi {
                    Float::with_val(p, &self.hi)
                } else {
                    m
                }
            }
            (false, false) => Float::with_val(p, 0),
            (true, false) => {
                // [lo, +inf): a point strictly inside.
                if self.lo.cmp0() == Some(Ordering::Less) { Float::with_val(p, 0) } else { up(p, &self.lo * 2u32) + 1u32 }
            }
            (false, true) => {
                if self.hi.cmp0() == Some(Ordering::Greater) { Float::with_val(p, 0) } else { down(p, &self.hi * 2u32) - 1u32 }
            }
        }
    }
    /// The exact rational value of `mid()`.
    pub fn mid_rational(&self) -> Rational {
        self.mid().to_rational().expect("mid is finite")
    }
    /// Upper bound of hi - lo, as an f64 (+inf when unbounded or beyond the f64 range).
    pub fn width(&self) -> f64 {
        up(self.prec(), &self.hi - &self.lo).to_f64_round(Round::Up)
    }
    /// Upper bound of max(|lo|, |hi|) as an f64.
    pub fn mag(&self) -> f64 {
        let a = self.lo.to_f64_round(Round::Down).abs();
        let b = self.hi.to_f64_round(Round::Up).abs();
        a.max(b)
    }
    /// Lower bound of min |x| as an f64 (0 when the interval contains 0).
    pub fn mig(&self) -> f64 {
        if self.contains_zero() {
            0.0
        } else if self.is_positive() {
            self.lo.to_f64_round(Round::Down)
        } else {
            -self.hi.to_f64_round(Round::Up)
        }
    }
    pub fn hull(&self, o: &MpfrI) -> MpfrI {
        let p = self.prec().max(o.prec());
        let lo = if self.lo <= o.lo { &self.lo } else { &o.lo };
        let hi = if self.hi >= o.hi { &self.hi } else { &o.hi };
        MpfrI { lo: down(p, lo), hi: up(p, hi) }
    }
    /// Intersection, or None when empty.
    pub fn intersect(&self, o: &MpfrI) -> Option<MpfrI> {
        let p = self.prec().max(o.prec());
        let lo = if self.lo >= o.lo { &self.lo } else { &o.lo };
        let hi = if self.hi <= o.hi { &self.hi } else { &o.hi };
        if lo <= hi { Some(MpfrI { lo: down(p, lo), hi: up(p, hi) }) } else { None }
    }
    /// self is a subset of `outer` (closed).
    pub fn subset_of(&self, outer: &MpfrI) -> bool {
        outer.lo <= self.lo && self.hi <= outer.hi
    }
    /// self lies in the open interior of `outer`.
    pub fn interior_of(&self, outer: &MpfrI) -> bool {
        outer.lo < self.lo && self.hi < outer.hi
    }
    /// The two halves at `mid()`.
    pub fn bisect(&self) -> (MpfrI, MpfrI) {
        let m = self.mid();
        (MpfrI { lo: self.lo.clone(), hi: m.clone() }, MpfrI { lo: m, hi: self.hi.clone() })
    }

    pub fn add(&self, o: &MpfrI) -> MpfrI {
        let p = self.prec().max(o.prec());
        MpfrI { lo: down(p, &self.lo + &o.lo), hi: up(p, &self.hi + &o.hi) }.or_entire(p)
    }
    pub fn sub(&self, o: &MpfrI) -> MpfrI {
        let p = self.prec().max(o.prec());
        MpfrI { lo: down(p, &self.lo - &o.hi), hi: up(p, &self.hi - &o.lo) }.or_entire(p)
    }
    pub fn neg(&self) -> MpfrI {
        // Negation is exact.
        MpfrI { lo: Float::with_val(self.hi.prec(), -&self.hi), hi: Float::with_val(self.lo.prec(), -&self.lo) }
    }
    /// The product by the sign-class table (two MPFR products instead of eight, except when
    /// both factors straddle zero).
    pub fn mul(&self, o: &MpfrI) -> MpfrI {
        use SignClass::*;
        let p = self.prec().max(o.prec());
        let (a1, a2, b1, b2) = (&self.lo, &self.hi, &o.lo, &o.hi);
        let r = match (self.sign_class(), o.sign_class()) {
            (NonNeg, NonNeg) => MpfrI { lo: down(p, a1 * b1), hi: up(p, a2 * b2) },
            (NonNeg, NonPos) => MpfrI { lo: down(p, a2 * b1), hi: up(p, a1 * b2) },
            (NonNeg, Straddles) => MpfrI { lo: down(p, a2 * b1), hi: up(p, a2 * b2) },
            (NonPos, NonNeg) => MpfrI { lo: down(p, a1 * b2), hi: up(p, a2 * b1) },
            (NonPos, NonPos) => MpfrI { lo: down(p, a2 * b2), hi: up(p, a1 * b1) },
            (NonPos, Straddles) => MpfrI { lo: down(p, a1 * b2), hi: up(p, a1 * b1) },
            (Straddles, NonNeg) => MpfrI { lo: down(p, a1 * b2), hi: up(p, a2 * b2) },
            (Straddles, NonPos) => MpfrI { lo: down(p, a2 * b1), hi: up(p, a1 * b1) },
            (Straddles, Straddles) => {
                let l1 = down(p, a1 * b2);
                let l2 = down(p, a2 * b1);
                let h1 = up(p, a1 * b1);
                let h2 = up(p, a2 * b2);
                if l1.is_nan() || l2.is_nan() || h1.is_nan() || h2.is_nan() {
                    return MpfrI::entire(p);
                }
                MpfrI { lo: if l1 <= l2 { l1 } else { l2 }, hi: if h1 >= h2 { h1 } else { h2 } }
            }
        };
        r.or_entire(p)
    }
    /// x^2, never negative.
    pub fn sqr(&self) -> MpfrI {
        let p = self.prec();
        match self.sign_class() {
            SignClass::NonNeg => MpfrI { lo: down(p, self.lo.square_ref()), hi: up(p, self.hi.square_ref()) },
            SignClass::NonPos => MpfrI { lo: down(p, self.hi.square_ref()), hi: up(p, self.lo.square_ref()) },
            SignClass::Straddles => {
                let h = if self.lo.cmp_abs(&self.hi) == Some(Ordering::Greater) { &self.lo } else { &self.hi };
                MpfrI { lo: Float::with_val(p, 0), hi: up(p, h.square_ref()) }
            }
        }
    }
    /// x^n for n >= 0, one correctly rounded mpfr_pow_ui per endpoint; even powers are never
    /// negative and tight on straddling intervals.
    pub fn powi(&self, n: u32) -> MpfrI {
        let p = self.prec();
        match n {
            0 => return MpfrI::one(p),
            1 => return self.clone(),
            2 => return self.sqr(),
            _ => {}
        }
        let (a1, a2) = (&self.lo, &self.hi);
        if n % 2 == 1 {
            // Odd powers are increasing on the whole line.
            return MpfrI { lo: down(p, a1.pow(n)), hi: up(p, a2.pow(n)) };
        }
        match self.sign_class() {
            SignClass::NonNeg => MpfrI { lo: down(p, a1.pow(n)), hi: up(p, a2.pow(n)) },
            SignClass::NonPos => MpfrI { lo: down(p, a2.pow(n)), hi: up(p, a1.pow(n)) },
            SignClass::Straddles => {
                let h = if a1.cmp_abs(a2) == Some(Ordering::Greater) { a1 } else { a2 };
                MpfrI { lo: Float::with_val(p, 0), hi: up(p, h.pow(n)) }
            }
        }
    }
    /// Square root of the non-negative part; None when the interval is entirely negative.
    pub fn sqrt(&self) -> Option<MpfrI> {
        let p = self.prec();
        if self.is_negative() {
            return None;
        }
        let lo = if self.lo.cmp0() != Some(Ordering::Greater) { Float::with_val(p, 0) } else { down(p, self.lo.sqrt_ref()) };
        Some(MpfrI { lo, hi: up(p, self.hi.sqrt_ref()) })
    }
    /// self / o, or None when `o` contains zero.
    pub fn div(&self, o: &MpfrI) -> Option<MpfrI> {
        if o.contains_zero() {
            return None;
        }
        let p = self.prec().max(o.prec());
        let (a1, a2, b1, b2) = (&self.lo, &self.hi, &o.lo, &o.hi);
        // o is strictly positive or strictly negative; x / y is monotone in each argument there.
        let r = if o.is_positive() {
            match self.sign_class() {
                SignClass::NonNeg => MpfrI { lo: down(p, a1 / b2), hi: up(p, a2 / b1) },
                SignClass::NonPos => MpfrI { lo: down(p, a1 / b1), hi: up(p, a2 / b2) },
                SignClass::Straddles => MpfrI { lo: down(p, a1 / b1), hi: up(p, a2 / b1) },
            }
        } else {
            match self.sign_class() {
                SignClass::NonNeg => MpfrI { lo: down(p, a2 / b2), hi: up(p, a1 / b1) },
                SignClass::NonPos => MpfrI { lo: down(p, a2 / b1), hi: up(p, a1 / b2) },
                SignClass::Straddles => MpfrI { lo: down(p, a2 / b2), hi: up(p, a1 / b2) },
            }
        };
        Some(r.or_entire(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn tenths_sum_to_three_tenths_at_every_precision() {
        for prec in [2u32, 24, 53, 113, 256, 1000] {
            let t = MpfrI::from_rational(&q(1, 10), prec);
            let s = t.add(&t).add(&t);
            assert!(s.contains_rational(&q(3, 10)), "prec {prec}: {s:?}");
            assert!(s.lo < s.hi, "3/10 is not dyadic, so the enclosure cannot be a point");
        }
    }

    #[test]
    fn width_shrinks_with_precision() {
        let w53 = MpfrI::from_rational(&q(1, 3), 53).width();
        let w256 = MpfrI::from_rational(&q(1, 3), 256).width();
        assert!(w53 > 0.0 && w53 <= 2f64.powi(-53));
        assert!(w256 > 0.0 && w256 <= 2f64.powi(-255));
    }

    #[test]
    fn even_power_of_straddling_interval_is_tight_and_nonnegative() {
        let x = MpfrI::from_rational_bounds(&q(-2, 1), &q(1, 1), 64);
        let p = x.powi(4);
        assert_eq!(p.lo, 0);
        assert_eq!(p.hi, 16);
        let c = x.powi(3);
        assert_eq!(c.lo, -8);
        assert_eq!(c.hi, 1);
    }

    #[test]
    fn zero_times_infinite_is_the_whole_line() {
        let z = MpfrI::zero(53);
        let e = MpfrI::entire(53);
        let r = z.mul(&e);
        assert!(r.contains_rational(&q(0, 1)));
    }
}
