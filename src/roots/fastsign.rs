//! Certified signs by MPFR interval arithmetic (`crate::interval::MpfrI`, outward rounded), as
//! a fast filter in front of exact integer evaluation.
//!
//! An answer `Some(sign)` is proved by the enclosure; `None` means "undecided at this
//! precision", and the caller falls back to exact arithmetic (or refines and asks again).

use crate::interval::MpfrI;
use crate::poly::upoly::UPoly;
use rug::Rational;
use std::cmp::Ordering;
use std::sync::Arc;

/// A polynomial with coefficients as MPFR intervals at one precision.
///
/// # Examples
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::fastsign::IntervalPoly;
/// use rug::Rational;
/// use std::cmp::Ordering;
///
/// let q = IntervalPoly::new(&UPoly::from_i64s(&[-2, 0, 1]), 64); // x^2 - 2 at 64 bits
/// assert_eq!(q.sign_at(&Rational::from((141, 100))), Some(Ordering::Less));
/// assert_eq!(q.sign_at(&Rational::from((142, 100))), Some(Ordering::Greater));
/// assert_eq!(q.sign_on(&Rational::from((3, 2)), &Rational::from(2)), Some(Ordering::Greater));
/// // A root inside [1, 2]: no sign on the whole interval.
/// assert_eq!(q.sign_on(&Rational::from(1), &Rational::from(2)), None);
/// ```
#[derive(Clone, Debug)]
pub struct IntervalPoly {
    coeffs: Vec<MpfrI>,
    prec: u32,
}

/// Order of the Taylor form used by `sign_on`.
const TAYLOR_ORDER: usize = 6;

impl IntervalPoly {
    pub fn new(q: &UPoly, prec: u32) -> Self {
        let conv = |p: &UPoly| -> Vec<MpfrI> {
            p.coeffs().iter().map(|c| MpfrI::from_rational(&Rational::from(c), prec)).collect()
        };
        IntervalPoly { coeffs: conv(q), prec }
    }
    pub fn prec(&self) -> u32 {
        self.prec
    }
    fn horner(c: &[MpfrI], x: &MpfrI, prec: u32) -> MpfrI {
        let mut acc = match c.last() {
            None => return MpfrI::zero(prec),
            Some(a) => a.clone(),
        };
        for a in c.iter().rev().skip(1) {
            acc = acc.mul(x).add(a);
        }
        acc
    }
    fn sign_of_enclosure(v: &MpfrI) -> Option<Ordering> {
        if v.is_positive() {
            Some(Ordering::Greater)
        } else if v.is_negative() {
            Some(Ordering::Less)
        } else {
            None
        }
    }
    /// Certified nonzero sign of the polynomial at `x`, or `None` (zero or undecided).
    pub fn sign_at(&self, x: &Rational) -> Option<Ordering> {
        let xi = MpfrI::from_rational(x, self.prec);
        Self::sign_of_enclosure(&Self::horner(&self.coeffs, &xi, self.prec))
    }
    /// Certified sign of the polynomial on all of the closed interval `[lo, hi]` (so it has no
    /// root there), or `None` if undecided. Taylor form of order `J = 6` at the midpoint `m`:
    /// `q(x) = sum_{j<=J} c_j (x-m)^j + (x-m)^(J+1) Q(x)` by repeated synthetic division at the
    /// point `m` (tight enclosures of the `c_j`), with `Q` enclosed over `[lo, hi]` by Horner;
    /// `|x - m| <= r = (hi - lo)/2`. The overestimation of interval Horner is then multiplied
    /// by `r^(J+1)` instead of `r`.
    pub fn sign_on(&self, lo: &Rational, hi: &Rational) -> Option<Ordering> {
        let p = self.prec;
        let mut m = Rational::from(lo + hi);
        m /= 2;
        let mut r = Rational::from(hi - lo);
        r /= 2;
        let mi = MpfrI::from_rational(&m, p);
        let mut cur: Vec<MpfrI> = self.coeffs.clone();
        let mut v = MpfrI::zero(p);
        let mut rj = Rational::from(1); // r^j
        for j in 0..=TAYLOR_ORDER {
            if cur.is_empty() {
                break;
            }
            // synthetic division: cur = (x - m) quot + c_j
            let n = cur.len() - 1;
            let mut quot: Vec<MpfrI> = Vec::with_capacity(n);
            let mut acc = cur[n].clone();
            for k in (0..n).rev() {
                quot.push(acc.clone());
                acc = acc.mul(&mi).add(&cur[k]);
            }
            quot.reverse();
            let term = if j == 0 {
                acc
            } else {
                acc.mul(&MpfrI::from_rational_bounds(&Rational::from(-&rj), &rj, p))
            };
            v = v.add(&term);
            rj *= &r;
            cur = quot;
        }
        if !cur.is_empty() {
            // remainder (x - m)^(J+1) Q(x), |x - m|^(J+1) <= rj
            let x = MpfrI::from_rational_bounds(lo, hi, p);
            let qx = Self::horner(&cur, &x, p);
            let t = MpfrI::from_rational_bounds(&Rational::from(-&rj), &rj, p);
            v = v.add(&qx.mul(&t));
        }
        Self::sign_of_enclosure(&v)
    }
}

/// Exact sign of `q` at `x` through a cached interval polynomial (rebuilt at a higher
/// precision when `x` has a longer denominator than it was built for), exact evaluation when
/// the enclosure is undecided. At degree 300 exact dyadic evaluation is about as fast, so
/// the bisection uses `UPoly::sign_at` directly; this helps for long non-dyadic rationals.
pub fn sign_at_cached(q: &UPoly, cache: &mut Option<Arc<IntervalPoly>>, x: &Rational) -> Ordering {
    let need = prec_for(x.denom().significant_bits());
    ensure_prec(q, cache, need);
    match cache.as_ref().and_then(|a| a.sign_at(x)) {
        Some(s) => s,
        None => q.sign_at(x),
    }
}

/// Makes `cache` an interval image of `q` at precision at least `need`.
pub fn ensure_prec(q: &UPoly, cache: &mut Option<Arc<IntervalPoly>>, need: u32) {
    let ok = cache.as_ref().map_or(false, |a| a.prec() >= need);
    if !ok {
        // headroom so the image is rebuilt only every few dozen refinements
        let p = need + 64;
        *cache = Some(Arc::new(IntervalPoly::new(q, p)));
    }
}

/// A precision adequate for evaluating near a rational with a denominator of `den_bits` bits.
pub fn prec_for(den_bits: u32) -> u32 {
    128 + 2 * den_bits
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filter_agrees_with_exact_signs() {
        let q = UPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
        let ip = IntervalPoly::new(&q, 128);
        for (n, d) in [(1i64, 1i64), (3, 2), (99, 70), (-7, 5), (1393, 985)] {
            let x = Rational::from((n, d));
            if let Some(s) = ip.sign_at(&x) {
                assert_eq!(s, q.sign_at(&x));
            }
            let mut cache = None;
            assert_eq!(sign_at_cached(&q, &mut cache, &x), q.sign_at(&x));
        }
        assert_eq!(ip.sign_at(&Rational::from(2)), Some(Ordering::Greater));
        assert_eq!(ip.sign_on(&Rational::from((3, 2)), &Rational::from(2)), Some(Ordering::Greater));
        assert_eq!(ip.sign_on(&Rational::from(1), &Rational::from(2)), None);
        assert_eq!(ip.sign_on(&Rational::from(-1), &Rational::from(1)), Some(Ordering::Less));
        assert_eq!(ip.sign_on(&Rational::from((-141, 100)), &Rational::from((141, 100))), Some(Ordering::Less));
        assert_eq!(ip.sign_on(&Rational::from((-142, 100)), &Rational::from((141, 100))), None);
        assert_eq!(ip.sign_at(&Rational::from(0)), Some(Ordering::Less));
    }
}

#[cfg(test)]
mod sound {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// A decided sign on [lo, hi] matches the exact sign at the ends and at interior points,
        /// and Sturm finds no root inside.
        #[test]
        fn sign_on_is_sound(c in prop::collection::vec(-50i64..50, 1..14), a in -400i64..400, w in 1i64..400) {
            let q = UPoly::from_i64s(&c);
            prop_assume!(!q.is_zero());
            let lo = Rational::from((a, 100));
            let hi = Rational::from((a + w, 100));
            let ip = IntervalPoly::new(&q, 64);
            if let Some(s) = ip.sign_on(&lo, &hi) {
                prop_assert_eq!(q.sign_at(&lo), s);
                prop_assert_eq!(q.sign_at(&hi), s);
                prop_assert_eq!(crate::roots::sturm::count_roots_sturm(&q, &lo, &hi), 0);
            }
        }
    }
}
