//! The `Interval` trait: what the solvers and the verifier need from an interval type, so that
//! the same generic code (`fn f<I: Interval>(..)`) runs on fast f64 intervals and on MPFR ones.
//!
//! Every arithmetic method returns an enclosure of the exact result of the same operation applied
//! to every pair of reals in the operands (see `interval/mod.rs` for the assumptions).
//! Conversions to rationals are exact: `lo_rational`/`hi_rational` return the endpoint's exact
//! value (None for an infinite endpoint), `mid_rational` the exact value of a representable point
//! of the interval, so `from_rational(&x.mid_rational(), &x.ctx())` is a degenerate interval.

use super::{F64I, MpfrI};
use rug::Rational;

/// The context an interval type needs to build intervals from numbers: nothing for f64, the
/// precision in bits for MPFR.
///
/// # Examples
///
/// One generic enclosure, run in both arithmetics: x^2 - 2 at x = 99/70 (exactly 1/4900).
///
/// ```
/// use rps3::interval::{F64I, Interval, MpfrI, Prec};
/// use rug::Rational;
///
/// fn residual<I: Interval>(ctx: &I::Ctx) -> I {
///     let x = I::from_rational(&Rational::from((99, 70)), ctx);
///     x.sqr().sub(&I::from_rational(&Rational::from(2), ctx))
/// }
/// let exact = Rational::from((1, 4900));
/// let f = residual::<F64I>(&());
/// let m = residual::<MpfrI>(&Prec(200));
/// assert!(f.contains_rational(&exact) && m.contains_rational(&exact));
/// assert!(f.is_positive() && m.is_positive() && m.width() < f.width());
/// ```
pub trait Interval: Clone + PartialEq + std::fmt::Debug + Send + Sync {
    type Ctx: Clone + std::fmt::Debug + Send + Sync;

    /// The context self was built with (for MPFR: its precision).
    fn ctx(&self) -> Self::Ctx;
    /// The tightest enclosure of `r` in this type.
    fn from_rational(r: &Rational, ctx: &Self::Ctx) -> Self;
    /// The tightest enclosure of [lo, hi]; requires lo <= hi.
    fn from_rational_bounds(lo: &Rational, hi: &Rational, ctx: &Self::Ctx) -> Self;
    /// An enclosure of an f64 interval (exact for F64I and for MPFR precisions >= 53).
    fn from_f64i(x: F64I, ctx: &Self::Ctx) -> Self;
    /// An f64 interval that holds self.
    fn to_f64i(&self) -> F64I;
    fn zero(ctx: &Self::Ctx) -> Self;
    fn one(ctx: &Self::Ctx) -> Self;
    /// The whole real line.
    fn entire(ctx: &Self::Ctx) -> Self;

    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    /// x^2 with the dependency used: never negative.
    fn sqr(&self) -> Self;
    /// x^n, n >= 0; even powers are never negative.
    fn powi(&self, n: u32) -> Self;
    /// Square root of the non-negative part; None when entirely negative.
    fn sqrt(&self) -> Option<Self>;
    /// Quotient; None when the divisor contains zero.
    fn div(&self, o: &Self) -> Option<Self>;

    fn contains_zero(&self) -> bool;
    /// lo > 0: every point is positive.
    fn is_positive(&self) -> bool;
    /// hi < 0: every point is negative.
    fn is_negative(&self) -> bool;
    /// +1 or -1 when the whole interval has that sign, None when it may contain 0 (the
    /// checkers' and producers' one sign test).
    fn certified_sign(&self) -> Option<i8> {
        if self.is_positive() {
            Some(1)
        } else if self.is_negative() {
            Some(-1)
        } else {
            None
        }
    }
    /// lo <= q <= hi, decided exactly.
    fn contains_rational(&self, q: &Rational) -> bool;
    /// The exact value of lo; None when lo = -inf.
    fn lo_rational(&self) -> Option<Rational>;
    /// The exact value of hi; None when hi = +inf.
    fn hi_rational(&self) -> Option<Rational>;
    /// The exact value of a representable point of the interval, near the midpoint (strictly
    /// inside when the interval is bounded and wider than two representable numbers).
    fn mid_rational(&self) -> Rational;
    /// The degenerate interval at `mid_rational()` (no rounding: the point is representable).
    fn mid_point(&self) -> Self;
    /// Upper bound of hi - lo.
    fn width(&self) -> f64;
    /// Upper bound of max |x| over the interval.
    fn mag(&self) -> f64;
    /// Lower bound of min |x| over the interval (0 when it contains 0).
    fn mig(&self) -> f64;
    fn hull(&self, o: &Self) -> Self;
    /// Intersection, or None when empty.
    fn intersect(&self, o: &Self) -> Option<Self>;
    /// self is contained in `outer` (closed).
    fn subset_of(&self, outer: &Self) -> bool;
    /// self lies in the open interior of `outer` (the Krawczyk / Brouwer test).
    fn interior_of(&self, outer: &Self) -> bool;
    /// The two halves at the representable midpoint. When no representable number lies strictly
    /// inside (a degenerate interval, or two adjacent representable endpoints) one half equals
    /// self: callers stop bisecting on `width()` first.
    fn bisect(&self) -> (Self, Self);
}

/// Precision in bits of an MPFR interval; must lie in `[rug::float::prec_min(),
/// rug::float::prec_max()]` (MPFR panics otherwise), see `Prec::checked` for user input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Prec(pub u32);

impl Prec {
    /// `Some(Prec(bits))` when MPFR accepts that precision.
    pub fn checked(bits: u32) -> Option<Prec> {
        if bits >= rug::float::prec_min() && bits <= rug::float::prec_max() { Some(Prec(bits)) } else { None }
    }
}

#[inline(always)]
fn f64_down(x: f64) -> f64 {
    if x.is_nan() { f64::NEG_INFINITY } else { x.next_down() }
}
#[inline(always)]
fn f64_up(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x.next_up() }
}

/// A representable point of an f64 interval (F64I::mid is NaN on unbounded intervals).
fn f64_mid(x: F64I) -> f64 {
    match (x.lo.is_finite(), x.hi.is_finite()) {
        (true, true) => {
            // 0.5 * v is exact unless v is subnormal; the clamp keeps the point inside anyway.
            let m = 0.5 * x.lo + 0.5 * x.hi;
            if m.is_nan() { x.lo } else { m.clamp(x.lo, x.hi) }
        }
        (false, false) => {
            if x.lo < 0.0 && x.hi > 0.0 { 0.0 } else { x.lo.clamp(f64::MIN, f64::MAX) }
        }
        (true, false) => {
            if x.lo < 0.0 { 0.0 } else if x.lo < 1.0 { 1.0 } else { x.lo.max(x.lo * 2.0).min(f64::MAX) }
        }
        (false, true) => {
            if x.hi > 0.0 { 0.0 } else if x.hi > -1.0 { -1.0 } else { x.hi.min(x.hi * 2.0).max(f64::MIN) }
        }
    }
}

fn f64_to_rational(x: f64) -> Option<Rational> {
    Rational::from_f64(x)
}

fn f64_cmp_rational(x: f64, q: &Rational) -> std::cmp::Ordering {
    use std::cmp::Ordering::*;
    if x == f64::INFINITY {
        Greater
    } else if x == f64::NEG_INFINITY {
        Less
    } else {
        Rational::from_f64(x).expect("finite f64").cmp(q)
    }
}

impl Interval for F64I {
    type Ctx = ();

    fn ctx(&self) {}
    fn from_rational(r: &Rational, _: &()) -> F64I {
        F64I::from_rational(r)
    }
    fn from_rational_bounds(lo: &Rational, hi: &Rational, _: &()) -> F64I {
        debug_assert!(lo <= hi, "empty rational interval");
        F64I::new(F64I::from_rational(lo).lo, F64I::from_rational(hi).hi)
    }
    fn from_f64i(x: F64I, _: &()) -> F64I {
        x
    }
    fn to_f64i(&self) -> F64I {
        *self
    }
    fn zero(_: &()) -> F64I {
        F64I::ZERO
    }
    fn one(_: &()) -> F64I {
        F64I::ONE
    }
    fn entire(_: &()) -> F64I {
        F64I::ENTIRE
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
    fn sqr(&self) -> F64I {
        F64I::sqr(*self)
    }
    fn powi(&self, n: u32) -> F64I {
        F64I::powi(*self, n)
    }
    fn sqrt(&self) -> Option<F64I> {
        F64I::sqrt(*self)
    }
    fn div(&self, o: &F64I) -> Option<F64I> {
        if o.contains_zero() {
            return None;
        }
        // IEEE division is correctly rounded, so one ulp outward encloses; the divisor has one
        // sign, so the extremes are among the four endpoint quotients.
        let q = [self.lo / o.lo, self.lo / o.hi, self.hi / o.lo, self.hi / o.hi];
        if q.iter().any(|v| v.is_nan()) {
            return Some(F64I::ENTIRE);
        }
        let lo = q.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = q.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        Some(F64I::new(f64_down(lo), f64_up(hi)))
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
    fn contains_rational(&self, q: &Rational) -> bool {
        f64_cmp_rational(self.lo, q) != std::cmp::Ordering::Greater && f64_cmp_rational(self.hi, q) != std::cmp::Ordering::Less
    }
    fn lo_rational(&self) -> Option<Rational> {
        f64_to_rational(self.lo)
    }
    fn hi_rational(&self) -> Option<Rational> {
        f64_to_rational(self.hi)
    }
    fn mid_rational(&self) -> Rational {
        Rational::from_f64(f64_mid(*self)).expect("mid is finite")
    }
    fn mid_point(&self) -> F64I {
        F64I::point(f64_mid(*self))
    }
    fn width(&self) -> f64 {
        F64I::width(*self)
    }
    fn mag(&self) -> f64 {
        F64I::mag(*self)
    }
    fn mig(&self) -> f64 {
        if self.contains_zero() { 0.0 } else { self.lo.abs().min(self.hi.abs()) }
    }
    fn hull(&self, o: &F64I) -> F64I {
        F64I::hull(*self, *o)
    }
    fn intersect(&self, o: &F64I) -> Option<F64I> {
        F64I::intersect(*self, *o)
    }
    fn subset_of(&self, outer: &F64I) -> bool {
        outer.lo <= self.lo && self.hi <= outer.hi
    }
    fn interior_of(&self, outer: &F64I) -> bool {
        F64I::interior_of(*self, *outer)
    }
    fn bisect(&self) -> (F64I, F64I) {
        let m = f64_mid(*self);
        (F64I::new(self.lo, m), F64I::new(m, self.hi))
    }
}

impl Interval for MpfrI {
    type Ctx = Prec;

    fn ctx(&self) -> Prec {
        Prec(self.prec())
    }
    fn from_rational(r: &Rational, ctx: &Prec) -> MpfrI {
        MpfrI::from_rational(r, ctx.0)
    }
    fn from_rational_bounds(lo: &Rational, hi: &Rational, ctx: &Prec) -> MpfrI {
        MpfrI::from_rational_bounds(lo, hi, ctx.0)
    }
    fn from_f64i(x: F64I, ctx: &Prec) -> MpfrI {
        MpfrI::from_f64i(x, ctx.0)
    }
    fn to_f64i(&self) -> F64I {
        MpfrI::to_f64i(self)
    }
    fn zero(ctx: &Prec) -> MpfrI {
        MpfrI::zero(ctx.0)
    }
    fn one(ctx: &Prec) -> MpfrI {
        MpfrI::one(ctx.0)
    }
    fn entire(ctx: &Prec) -> MpfrI {
        MpfrI::entire(ctx.0)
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
    fn sqr(&self) -> MpfrI {
        MpfrI::sqr(self)
    }
    fn powi(&self, n: u32) -> MpfrI {
        MpfrI::powi(self, n)
    }
    fn sqrt(&self) -> Option<MpfrI> {
        MpfrI::sqrt(self)
    }
    fn div(&self, o: &MpfrI) -> Option<MpfrI> {
        MpfrI::div(self, o)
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
    fn contains_rational(&self, q: &Rational) -> bool {
        MpfrI::contains_rational(self, q)
    }
    fn lo_rational(&self) -> Option<Rational> {
        MpfrI::lo_rational(self)
    }
    fn hi_rational(&self) -> Option<Rational> {
        MpfrI::hi_rational(self)
    }
    fn mid_rational(&self) -> Rational {
        MpfrI::mid_rational(self)
    }
    fn mid_point(&self) -> MpfrI {
        MpfrI::point(self.mid())
    }
    fn width(&self) -> f64 {
        MpfrI::width(self)
    }
    fn mag(&self) -> f64 {
        MpfrI::mag(self)
    }
    fn mig(&self) -> f64 {
        MpfrI::mig(self)
    }
    fn hull(&self, o: &MpfrI) -> MpfrI {
        MpfrI::hull(self, o)
    }
    fn intersect(&self, o: &MpfrI) -> Option<MpfrI> {
        MpfrI::intersect(self, o)
    }
    fn subset_of(&self, outer: &MpfrI) -> bool {
        MpfrI::subset_of(self, outer)
    }
    fn interior_of(&self, outer: &MpfrI) -> bool {
        MpfrI::interior_of(self, outer)
    }
    fn bisect(&self) -> (MpfrI, MpfrI) {
        MpfrI::bisect(self)
    }
}
