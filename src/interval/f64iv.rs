//! f64 intervals with outward rounding.
//!
//! Why one ulp is enough: IEEE 754 round-to-nearest returns r with |r - x| <= ulp(x)/2, so
//! `r.next_down() <= x <= r.next_up()` (at a power of two the ulp below is half the one above,
//! which only makes the step larger than needed). Overflow to +-inf keeps the bound valid
//! (`MAX.next_up() = inf`, `(-inf).next_up() = -MAX`, both still bounds). A NaN can only arise
//! from inf - inf or 0 * inf; it is widened to the whole line, never silently dropped.
//!
//! Hand-written rather than taken from `inari` because inari needs nightly-only or x86-specific
//! rounding-mode control and we need the one-ulp scheme to be portable and auditable.

use rug::Rational;

/// A closed interval [lo, hi] of reals; lo <= hi (or the whole line).
///
/// # Examples
///
/// 1/10 is not a binary64 number: its interval is two neighbours wide, and a sum of ten of them
/// encloses the exact 1 where the plain f64 sum misses it.
///
/// ```
/// use rps3::interval::{F64I, Interval};
/// use rug::Rational;
///
/// let tenth = F64I::from_rational(&Rational::from((1, 10)));
/// assert!(tenth.contains_rational(&Rational::from((1, 10))) && tenth.lo < tenth.hi);
/// let mut sum = F64I::ZERO;
/// for _ in 0..10 {
///     sum = sum.add(tenth);
/// }
/// let plain: f64 = (0..10).map(|_| 0.1).sum();
/// assert!(plain != 1.0 && sum.contains(1.0) && sum.width() < 1e-14);
/// // Wide but never wrong: x - x over [0, 1] encloses [-1, 1] (the operands are independent).
/// let x = F64I::new(0.0, 1.0);
/// assert!(x.sub(x).contains(-1.0) && x.sub(x).contains(1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F64I {
    pub lo: f64,
    pub hi: f64,
}

#[inline(always)]
fn down(x: f64) -> f64 {
    if x.is_nan() { f64::NEG_INFINITY } else { x.next_down() }
}
#[inline(always)]
fn up(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x.next_up() }
}

impl F64I {
    pub const ZERO: F64I = F64I { lo: 0.0, hi: 0.0 };
    pub const ONE: F64I = F64I { lo: 1.0, hi: 1.0 };
    pub const ENTIRE: F64I = F64I { lo: f64::NEG_INFINITY, hi: f64::INFINITY };

    /// [lo, hi]; both must be exact endpoints the caller already trusts.
    #[inline(always)]
    pub fn new(lo: f64, hi: f64) -> F64I {
        debug_assert!(!(lo > hi), "empty interval [{lo}, {hi}]");
        F64I { lo, hi }
    }
    /// The degenerate interval [x, x] of an exactly known f64.
    #[inline(always)]
    pub fn point(x: f64) -> F64I {
        F64I { lo: x, hi: x }
    }
    /// The smallest f64 interval that holds the rational `r`.
    pub fn from_rational(r: &Rational) -> F64I {
        let f = r.to_f64();
        if !f.is_finite() {
            return if f > 0.0 { F64I::new(f64::MAX, f64::INFINITY) } else { F64I::new(f64::NEG_INFINITY, f64::MIN) };
        }
        let exact = Rational::from_f64(f).expect("finite f64");
        match exact.cmp(r) {
            std::cmp::Ordering::Equal => F64I::point(f),
            std::cmp::Ordering::Less => F64I::new(f, f.next_up()),
            std::cmp::Ordering::Greater => F64I::new(f.next_down(), f),
        }
    }
    #[inline(always)]
    pub fn contains_zero(self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0
    }
    #[inline(always)]
    pub fn contains(self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }
    /// A point inside (rounded midpoint; exact for dyadic endpoints that are not extreme).
    #[inline(always)]
    pub fn mid(self) -> f64 {
        let m = 0.5 * self.lo + 0.5 * self.hi;
        m.clamp(self.lo, self.hi)
    }
    /// Upper bound of hi - lo.
    #[inline(always)]
    pub fn width(self) -> f64 {
        up(self.hi - self.lo)
    }
    /// Upper bound of max(|lo|, |hi|).
    #[inline(always)]
    pub fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
    /// True when self lies in the open interior of `outer`.
    #[inline(always)]
    pub fn interior_of(self, outer: F64I) -> bool {
        outer.lo < self.lo && self.hi < outer.hi
    }
    #[inline(always)]
    pub fn hull(self, o: F64I) -> F64I {
        F64I { lo: self.lo.min(o.lo), hi: self.hi.max(o.hi) }
    }
    /// Intersection, or None when empty.
    #[inline(always)]
    pub fn intersect(self, o: F64I) -> Option<F64I> {
        let lo = self.lo.max(o.lo);
        let hi = self.hi.min(o.hi);
        if lo <= hi { Some(F64I { lo, hi }) } else { None }
    }
    #[inline(always)]
    pub fn add(self, o: F64I) -> F64I {
        F64I { lo: down(self.lo + o.lo), hi: up(self.hi + o.hi) }
    }
    #[inline(always)]
    pub fn sub(self, o: F64I) -> F64I {
        F64I { lo: down(self.lo - o.hi), hi: up(self.hi - o.lo) }
    }
    #[inline(always)]
    pub fn neg(self) -> F64I {
        F64I { lo: -self.hi, hi: -self.lo }
    }
    #[inline(always)]
    pub fn mul(self, o: F64I) -> F64I {
        let a = self.lo * o.lo;
        let b = self.lo * o.hi;
        let c = self.hi * o.lo;
        let d = self.hi * o.hi;
        if a.is_nan() || b.is_nan() || c.is_nan() || d.is_nan() {
            return F64I::ENTIRE;
        }
        F64I { lo: down(a.min(b).min(c.min(d))), hi: up(a.max(b).max(c.max(d))) }
    }
    /// Product with an exactly known f64 scalar.
    #[inline(always)]
    pub fn scale(self, k: f64) -> F64I {
        let a = self.lo * k;
        let b = self.hi * k;
        if a.is_nan() || b.is_nan() {
            return F64I::ENTIRE;
        }
        F64I { lo: down(a.min(b)), hi: up(a.max(b)) }
    }
    /// 1 / self, None when self may vanish (each endpoint one correctly rounded division, then
    /// one ulp outward).
    #[inline]
    pub fn recip(self) -> Option<F64I> {
        if self.contains_zero() {
            return None;
        }
        Some(F64I::new((1.0 / self.hi).next_down(), (1.0 / self.lo).next_up()))
    }
    /// self / other from the four endpoint quotients, one ulp outward; the whole line when
    /// `other` may vanish or a quotient is NaN.
    #[inline]
    pub fn div_or_entire(self, other: F64I) -> F64I {
        if other.contains_zero() {
            return F64I::ENTIRE;
        }
        let qs = [self.lo / other.lo, self.lo / other.hi, self.hi / other.lo, self.hi / other.hi];
        let lo = qs.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = qs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if lo.is_nan() || hi.is_nan() {
            return F64I::ENTIRE;
        }
        F64I::new(lo.next_down(), hi.next_up())
    }
    /// Quotient by an exactly known positive f64 (division is correctly rounded in IEEE 754).
    #[inline(always)]
    pub fn div_pos(self, k: f64) -> F64I {
        debug_assert!(k > 0.0);
        F64I { lo: down(self.lo / k), hi: up(self.hi / k) }
    }
    /// x^2 with the dependency taken into account (never negative).
    #[inline(always)]
    pub fn sqr(self) -> F64I {
        let a = self.lo * self.lo;
        let b = self.hi * self.hi;
        if self.lo >= 0.0 {
            F64I { lo: down(a).max(0.0), hi: up(b) }
        } else if self.hi <= 0.0 {
            F64I { lo: down(b).max(0.0), hi: up(a) }
        } else {
            F64I { lo: 0.0, hi: up(a.max(b)) }
        }
    }
    /// x^n for n >= 0, tight for the monotone pieces (even powers are never negative).
    pub fn powi(self, n: u32) -> F64I {
        match n {
            0 => F64I::ONE,
            1 => self,
            2 => self.sqr(),
            _ => {
                if n % 2 == 0 {
                    self.sqr().powi(n / 2)
                } else if self.lo >= 0.0 {
                    F64I { lo: pow_down(self.lo, n), hi: pow_up(self.hi, n) }
                } else if self.hi <= 0.0 {
                    F64I { lo: -pow_up(-self.lo, n), hi: -pow_down(-self.hi, n) }
                } else {
                    F64I { lo: -pow_up(-self.lo, n), hi: pow_up(self.hi, n) }
                }
            }
        }
    }
    /// Square root of the non-negative part; None when the interval is entirely negative.
    pub fn sqrt(self) -> Option<F64I> {
        if self.hi < 0.0 {
            return None;
        }
        // sqrt is correctly rounded in IEEE 754, so one ulp out is again enough.
        let lo = if self.lo <= 0.0 { 0.0 } else { down(self.lo.sqrt()).max(0.0) };
        Some(F64I { lo, hi: up(self.hi.sqrt()) })
    }
}

/// Lower bound of x^n for x >= 0.
fn pow_down(x: f64, n: u32) -> f64 {
    let mut r = 1.0f64;
    for _ in 0..n {
        r = down(r * x).max(0.0);
    }
    r
}
/// Upper bound of x^n for x >= 0.
fn pow_up(x: f64, n: u32) -> f64 {
    let mut r = 1.0f64;
    for _ in 0..n {
        r = up(r * x);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn from_rational_encloses_one_tenth() {
        let r = Rational::from((1, 10));
        let i = F64I::from_rational(&r);
        assert!(i.lo < i.hi);
        assert!(Rational::from_f64(i.lo).unwrap() < r && r < Rational::from_f64(i.hi).unwrap());
    }
    #[test]
    fn sum_of_tenths_encloses_three_tenths() {
        let t = F64I::from_rational(&Rational::from((1, 10)));
        let s = t.add(t).add(t);
        let r = Rational::from((3, 10));
        assert!(Rational::from_f64(s.lo).unwrap() <= r && r <= Rational::from_f64(s.hi).unwrap());
    }
    #[test]
    fn even_power_of_straddling_interval_is_nonnegative() {
        let x = F64I::new(-2.0, 1.0);
        let p = x.powi(4);
        assert_eq!(p.lo, 0.0);
        assert!(p.hi >= 16.0);
    }
}
