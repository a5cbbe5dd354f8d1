//! Real algebraic numbers: a rational, or a square-free primitive integer polynomial with an
//! isolating interval.
//!
//! All answers are exact. Equality with a root of another polynomial is decided by a gcd
//! (never by closeness); a nonzero sign is decided once the interval is small enough that the
//! other polynomial provably has no root in its closure (Descartes' rule on the interval,
//! nonzero values at both ends). Refinement may discover the number is a dyadic rational, and
//! a gcd may shrink the defining polynomial to a factor: both keep the value.

use crate::poly::upoly::UPoly;
use crate::roots::descartes::{descartes_proves_no_root, isolate_descartes, isolate_descartes_in, IsolatedRoot};
use crate::roots::fastsign::{ensure_prec, prec_for, IntervalPoly};
use crate::roots::refine::{midpoint, refine_qir};
use rug::float::Round;
use rug::{Float, Integer, Rational};
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// A real algebraic number, see the module doc.
///
/// # Examples
///
/// sqrt2 as the largest root of x^2 - 2: exact comparisons and exact signs.
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::real_roots;
/// use rug::Rational;
/// use std::cmp::Ordering;
///
/// let mut sqrt2 = real_roots(&UPoly::from_i64s(&[-2, 0, 1])).pop().unwrap();
/// assert!(!sqrt2.is_rational());
/// assert_eq!(sqrt2.cmp_rational(&Rational::from((7, 5))), Ordering::Greater);
/// assert_eq!(sqrt2.cmp_rational(&Rational::from((3, 2))), Ordering::Less);
/// // x^2 - 2 vanishes there; x^3 - 3 is negative (2 sqrt2 < 3).
/// assert_eq!(sqrt2.sign_of(&UPoly::from_i64s(&[-2, 0, 1])), Ordering::Equal);
/// assert_eq!(sqrt2.sign_of(&UPoly::from_i64s(&[-3, 0, 0, 1])), Ordering::Less);
/// // The same number defined by x^4 - 4 compares equal, exactly.
/// let mut other = real_roots(&UPoly::from_i64s(&[-4, 0, 0, 0, 1])).pop().unwrap();
/// assert_eq!(sqrt2.cmp_exact(&mut other), Ordering::Equal);
/// ```
#[derive(Clone, Debug)]
pub enum AlgebraicReal {
    Rational(Rational),
    Root(RealRoot),
}

/// The unique root of `poly` in the open interval `(lo, hi)`.
///
/// Invariants: `poly` is square-free, primitive, with positive leading coefficient and degree
/// at least 2; `poly(lo)` and `poly(hi)` are nonzero with opposite signs, `sign_lo` being the
/// first; `poly` has exactly one root in `(lo, hi)`.
#[derive(Clone, Debug)]
pub struct RealRoot {
    poly: UPoly,
    lo: Rational,
    hi: Rational,
    sign_lo: Ordering,
}

impl RealRoot {
    pub fn poly(&self) -> &UPoly {
        &self.poly
    }
    pub fn lo(&self) -> &Rational {
        &self.lo
    }
    pub fn hi(&self) -> &Rational {
        &self.hi
    }
    /// Exact sign of the defining polynomial at `x` (integer Horner; shifts for dyadics,
    /// measured faster than an MPFR interval filter at degree 300).
    fn poly_sign_at(&mut self, x: &Rational) -> Ordering {
        self.poly.sign_at(x)
    }
    /// One bisection step; `Some(mid)` when the midpoint is the root.
    fn bisect(&mut self) -> Option<Rational> {
        let mid = midpoint(&self.lo, &self.hi);
        let s = self.poly_sign_at(&mid);
        if s == Ordering::Equal {
            return Some(mid);
        }
        if s == self.sign_lo {
            self.lo = mid;
        } else {
            self.hi = mid;
        }
        None
    }
}

/// All real roots of a nonzero `f`, sorted, each once (multiplicities dropped).
///
/// # Panics
/// If `f` is zero.
pub fn real_roots(f: &UPoly) -> Vec<AlgebraicReal> {
    let g = f.square_free_part();
    let iso = isolate_descartes(&g);
    let h = without_rational_roots(&g, &iso);
    iso.into_iter().map(|r| AlgebraicReal::from_isolated(&h, r)).collect()
}

/// `g` divided by the linear factors of the exact (rational) roots in `iso`: a smaller
/// defining polynomial for the irrational roots, with the same isolating intervals.
fn without_rational_roots(g: &UPoly, iso: &[IsolatedRoot]) -> UPoly {
    let mut h = g.clone();
    for r in iso {
        if let IsolatedRoot::Exact(x) = r {
            if let Some(q) = h.div_exact(&UPoly::linear_vanishing_at(x)) {
                h = q;
            }
        }
    }
    h
}

/// The real roots of a nonzero `f` in the closed interval `[lo, hi]`, sorted.
pub fn real_roots_in(f: &UPoly, lo: &Rational, hi: &Rational) -> Vec<AlgebraicReal> {
    let g = f.square_free_part();
    let iso = isolate_descartes_in(&g, lo, hi);
    let h = without_rational_roots(&g, &iso);
    iso.into_iter().map(|r| AlgebraicReal::from_isolated(&h, r)).collect()
}

impl From<Rational> for AlgebraicReal {
    fn from(r: Rational) -> Self {
        AlgebraicReal::Rational(r)
    }
}

impl AlgebraicReal {
    pub fn from_i64(n: i64) -> Self {
        AlgebraicReal::Rational(Rational::from(n))
    }
    /// The unique root of `f` in the open interval `(lo, hi)`, or `None` when `f` is zero, or
    /// has no root or more than one distinct root there.
    pub fn from_interval(f: &UPoly, lo: &Rational, hi: &Rational) -> Option<Self> {
        if f.is_zero() || lo >= hi {
            return None;
        }
        let g = f.square_free_part();
        let roots: Vec<IsolatedRoot> = isolate_descartes_in(&g, lo, hi)
            .into_iter()
            .filter(|r| !(r.is_exact() && (r.lo() == lo || r.lo() == hi)))
            .collect();
        if roots.len() != 1 {
            return None;
        }
        roots.into_iter().next().map(|r| Self::from_isolated(&g, r))
    }
    /// From an isolation result of the square-free primitive `g`.
    fn from_isolated(g: &UPoly, r: IsolatedRoot) -> Self {
        match r {
            IsolatedRoot::Exact(x) => AlgebraicReal::Rational(x),
            IsolatedRoot::Interval { lo, hi } => {
                let sign_lo = g.sign_at(&lo);
                let mut a =
                    AlgebraicReal::Root(RealRoot { poly: g.clone(), lo, hi, sign_lo });
                a.normalize();
                a
            }
        }
    }
    /// Restores the invariants after the defining polynomial changed: primitive with positive
    /// leading coefficient, linear polynomials turned into rationals.
    fn normalize(&mut self) {
        if let AlgebraicReal::Root(r) = self {
            r.poly = r.poly.primitive_part();
            if r.poly.degree() == Some(1) {
                let c = r.poly.coeffs();
                let x = Rational::from((Integer::from(-&c[0]), c[1].clone()));
                *self = AlgebraicReal::Rational(x);
                return;
            }
            r.sign_lo = r.poly.sign_at(&r.lo);
        }
    }
    pub fn is_rational(&self) -> bool {
        matches!(self, AlgebraicReal::Rational(_))
    }
    /// The value if it is known to be rational (dyadic roots found by bisection, linear
    /// defining polynomials).
    pub fn as_rational(&self) -> Option<&Rational> {
        match self {
            AlgebraicReal::Rational(r) => Some(r),
            AlgebraicReal::Root(_) => None,
        }
    }
    /// A square-free primitive integer polynomial vanishing at the number.
    pub fn defining_poly(&self) -> UPoly {
        match self {
            AlgebraicReal::Rational(r) => UPoly::linear_vanishing_at(r),
            AlgebraicReal::Root(r) => r.poly.clone(),
        }
    }
    /// Closed rational enclosure `[lo, hi]` (a point when rational).
    pub fn enclosure(&self) -> (Rational, Rational) {
        match self {
            AlgebraicReal::Rational(r) => (r.clone(), r.clone()),
            AlgebraicReal::Root(r) => (r.lo.clone(), r.hi.clone()),
        }
    }
    /// Width of the current enclosure.
    pub fn width(&self) -> Rational {
        let (lo, hi) = self.enclosure();
        hi - lo
    }
    /// One bisection step (no-op for rationals).
    pub fn refine(&mut self) {
        if let AlgebraicReal::Root(r) = self {
            if let Some(x) = r.bisect() {
                *self = AlgebraicReal::Rational(x);
            }
        }
    }
    /// Refines until the enclosure is at most `width` wide (`width > 0`).
    pub fn refine_to_width(&mut self, width: &Rational) {
        assert!(*width > 0, "refine_to_width: the width must be positive");
        if let AlgebraicReal::Root(r) = self {
            if let Some(x) = refine_qir(&r.poly, &mut r.lo, &mut r.hi, r.sign_lo, width) {
                *self = AlgebraicReal::Rational(x);
            }
        }
    }
    /// Refines until the enclosure is at most `2^-bits` wide.
    pub fn refine_bits(&mut self, bits: u32) {
        let w = Rational::from((Integer::from(1), Integer::from(1) << bits));
        self.refine_to_width(&w);
    }
    /// A closed enclosure of width at most `width`.
    pub fn enclosure_with_width(&self, width: &Rational) -> (Rational, Rational) {
        let mut a = self.clone();
        a.refine_to_width(width);
        a.enclosure()
    }
    /// The f64 nearest to the value (correctly rounded: refines until both ends of the
    /// enclosure round to the same f64; gives up refining at width 2^-1200 relative, which
    /// only an exact tie between two f64 could reach).
    pub fn to_f64(&self) -> f64 {
        let nearest = |x: &Rational| Float::with_val_round(53, x, Round::Nearest).0.to_f64();
        let mut a = self.clone();
        let tiny = Rational::from((Integer::from(1), Integer::from(1) << 1200u32));
        loop {
            match &a {
                AlgebraicReal::Rational(r) => return nearest(r),
                AlgebraicReal::Root(r) => {
                    let (l, h) = (nearest(&r.lo), nearest(&r.hi));
                    if l == h {
                        return l;
                    }
                    let w = Rational::from(&r.hi - &r.lo);
                    let mag = Rational::from(r.lo.abs_ref()).max(Rational::from(r.hi.abs_ref()));
                    if w <= Rational::from(&mag * &tiny) || w <= tiny {
                        return nearest(&midpoint(&r.lo, &r.hi));
                    }
                }
            }
            a.refine();
        }
    }
    /// f64 bounds `[lo, hi]` containing the value, rounded outward from the current enclosure.
    pub fn enclosure_f64(&self) -> (f64, f64) {
        let (lo, hi) = self.enclosure();
        let l = Float::with_val_round(53, &lo, Round::Down).0.to_f64_round(Round::Down);
        let h = Float::with_val_round(53, &hi, Round::Up).0.to_f64_round(Round::Up);
        (l, h)
    }

    /// Exact sign of `q` at this number. May refine the enclosure and replace the defining
    /// polynomial by a factor.
    pub fn sign_of(&mut self, q: &UPoly) -> Ordering {
        if q.is_zero() {
            return Ordering::Equal;
        }
        if let AlgebraicReal::Root(r) = self {
            // zero test: the gcd vanishes here iff it changes sign on the interval (it divides
            // the square-free poly, so it has at most this one root there, a simple one)
            let g = r.poly.gcd(q);
            if !g.is_constant() {
                let gl = g.sign_at(&r.lo);
                let gh = g.sign_at(&r.hi);
                if gl != gh {
                    if g.degree() < r.poly.degree() {
                        r.poly = g;
                        self.normalize();
                    }
                    return Ordering::Equal;
                }
                // the number is a root of poly / g, a smaller polynomial
                let h = r.poly.div_exact(&g).expect("the gcd divides the polynomial");
                r.poly = h;
                self.normalize();
            }
        }
        // now q does not vanish here: refine until q provably has no root on the closed
        // enclosure (interval centred form first, Descartes' rule as the exact backstop)
        let mut qa: Option<Arc<IntervalPoly>> = None;
        let mut iter = 0u32;
        loop {
            let r = match self {
                AlgebraicReal::Rational(x) => return q.sign_at(x),
                AlgebraicReal::Root(r) => r,
            };
            let bits = r.lo.denom().significant_bits().max(r.hi.denom().significant_bits());
            ensure_prec(q, &mut qa, prec_for(bits) + 8 * iter.min(64));
            if let Some(s) = qa.as_ref().and_then(|a| a.sign_on(&r.lo, &r.hi)) {
                return s;
            }
            // the exact test costs about as much as ~200 bisections at degree 300: run it at
            // iterations 16, 32, 64, ... so it never more than doubles the work
            if iter >= 16 && iter.is_power_of_two() {
                let sl = q.sign_at(&r.lo);
                if sl != Ordering::Equal
                    && q.sign_at(&r.hi) == sl
                    && descartes_proves_no_root(q, &r.lo, &r.hi)
                {
                    return sl;
                }
            }
            self.refine();
            iter += 1;
        }
    }
    /// Exact sign of `q` at this number, without keeping the refinement.
    pub fn sign_of_poly(&self, q: &UPoly) -> Ordering {
        self.clone().sign_of(q)
    }
    /// Exact sign of the number itself.
    pub fn signum(&self) -> Ordering {
        self.cmp_rational_ref(&Rational::new())
    }

    /// Exact comparison with a rational (`Greater` when self > x). May refine.
    pub fn cmp_rational(&mut self, x: &Rational) -> Ordering {
        let r = match self {
            AlgebraicReal::Rational(y) => return (&*y).cmp(x),
            AlgebraicReal::Root(r) => r,
        };
        if *x <= r.lo {
            return Ordering::Greater;
        }
        if *x >= r.hi {
            return Ordering::Less;
        }
        let s = r.poly_sign_at(x);
        if s == Ordering::Equal {
            *self = AlgebraicReal::Rational(x.clone());
            return Ordering::Equal;
        }
        if s == r.sign_lo {
            r.lo = x.clone(); // the root is in (x, hi)
            Ordering::Greater
        } else {
            r.hi = x.clone();
            Ordering::Less
        }
    }
    /// Comparison with a rational, without keeping the refinement.
    pub fn cmp_rational_ref(&self, x: &Rational) -> Ordering {
        self.clone().cmp_rational(x)
    }

    /// Exact comparison of two algebraic numbers. May refine both.
    pub fn cmp_exact(&mut self, other: &mut AlgebraicReal) -> Ordering {
        if let AlgebraicReal::Rational(y) = other {
            let y = y.clone();
            return self.cmp_rational(&y);
        }
        if let AlgebraicReal::Rational(x) = self {
            let x = x.clone();
            return other.cmp_rational(&x).reverse();
        }
        // both roots: decide equality once, then separate the intervals
        if self.overlaps(other) && self.equals_root(other) {
            return Ordering::Equal;
        }
        loop {
            // one side may have become exact during refinement: compare against it directly
            if let Some(x) = self.as_rational().cloned() {
                return other.cmp_rational(&x).reverse();
            }
            if let Some(y) = other.as_rational().cloned() {
                return self.cmp_rational(&y);
            }
            let (al, ah) = self.enclosure();
            let (bl, bh) = other.enclosure();
            // open isolating intervals: self < ah <= bl < other
            if ah <= bl {
                return Ordering::Less;
            }
            if bh <= al {
                return Ordering::Greater;
            }
            if self.width() >= other.width() {
                self.refine();
            } else {
                other.refine();
            }
        }
    }
    fn overlaps(&self, other: &AlgebraicReal) -> bool {
        let (al, ah) = self.enclosure();
        let (bl, bh) = other.enclosure();
        al < bh && bl < ah
    }
    /// For two roots: self == other iff self is a root of other's polynomial and lies in
    /// other's isolating interval (where other is that polynomial's only root).
    fn equals_root(&mut self, other: &mut AlgebraicReal) -> bool {
        let (q, bl, bh) = match other {
            AlgebraicReal::Root(r) => (r.poly.clone(), r.lo.clone(), r.hi.clone()),
            AlgebraicReal::Rational(_) => unreachable!(),
        };
        if self.sign_of(&q) != Ordering::Equal {
            return false;
        }
        self.cmp_rational(&bl) == Ordering::Greater && self.cmp_rational(&bh) == Ordering::Less
    }
}

impl PartialEq for AlgebraicReal {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for AlgebraicReal {}
impl PartialOrd for AlgebraicReal {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for AlgebraicReal {
    /// Exact comparison on clones (refinements are not kept; use `cmp_exact` to keep them).
    fn cmp(&self, other: &Self) -> Ordering {
        let (mut a, mut b) = (self.clone(), other.clone());
        a.cmp_exact(&mut b)
    }
}

impl fmt::Display for AlgebraicReal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraicReal::Rational(r) => write!(f, "{r}"),
            AlgebraicReal::Root(r) => write!(
                f,
                "root of {} in ({}, {}) ~ {}",
                r.poly,
                r.lo,
                r.hi,
                self.to_f64()
            ),
        }
    }
}
