//! Real root isolation by Descartes' rule of signs with bisection (Vincent–Collins–Akritas).
//!
//! The search interval `[lo, hi]` is mapped onto `(0, 1)`; a node of the bisection tree is the
//! subinterval `(c/2^k, (c+1)/2^k)` together with the polynomial `P` whose roots in `(0, 1)` are
//! the roots of `f` in that subinterval (an integer multiple of `f(lo + (hi-lo)(c+x)/2^k)`).
//! The number of sign variations of `(x+1)^n P(1/(x+1))` bounds the number of roots in
//! `(0, 1)` and has the same parity: 0 means none, 1 means exactly one. Children are
//! `2^n P(x/2)` and its Taylor shift by one, so the inner loop is integer additions and shifts
//! only. A midpoint that is a root shows up as a zero constant term and is reported exactly.

use crate::poly::upoly::{sign_variations, UPoly};
use crate::roots::bounds::root_bound_pow2;
use crate::roots::rational::rational_roots_of_square_free;
use rug::{Integer, Rational};
use std::cmp::Ordering;
use std::fmt;

/// One real root of a polynomial: either known exactly, or in an open isolating interval
/// `(lo, hi)` whose closure contains no other root and at whose endpoints the (square-free)
/// polynomial does not vanish and has opposite signs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IsolatedRoot {
    Exact(Rational),
    Interval { lo: Rational, hi: Rational },
}

impl IsolatedRoot {
    /// Left end of the enclosure (the root itself when exact).
    pub fn lo(&self) -> &Rational {
        match self {
            IsolatedRoot::Exact(r) => r,
            IsolatedRoot::Interval { lo, .. } => lo,
        }
    }
    /// Right end of the enclosure (the root itself when exact).
    pub fn hi(&self) -> &Rational {
        match self {
            IsolatedRoot::Exact(r) => r,
            IsolatedRoot::Interval { hi, .. } => hi,
        }
    }
    pub fn is_exact(&self) -> bool {
        matches!(self, IsolatedRoot::Exact(_))
    }
    /// True when `x` lies in the enclosure (the open interval, or equals the exact root).
    pub fn contains(&self, x: &Rational) -> bool {
        match self {
            IsolatedRoot::Exact(r) => r == x,
            IsolatedRoot::Interval { lo, hi } => lo < x && x < hi,
        }
    }
    /// Width of the enclosure (zero when exact).
    pub fn width(&self) -> Rational {
        Rational::from(self.hi() - self.lo())
    }
}

impl fmt::Display for IsolatedRoot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IsolatedRoot::Exact(r) => write!(f, "{r}"),
            IsolatedRoot::Interval { lo, hi } => write!(f, "({lo}, {hi})"),
        }
    }
}

/// Result of the Descartes test on `(0, 1)`.
struct DescartesTest {
    /// Sign variations of `(x+1)^n P(1/(x+1))`, capped at 2 (early exit).
    variations: usize,
    /// `P(1) == 0`, known only when the transform was completed (variations < 2).
    root_at_one: bool,
}

/// Sign variations of `(x+1)^n p(1/(x+1))` (roots of `p` in `(0,1)`), stopping as soon as two
/// are seen: the Taylor shift fixes one coefficient per pass, lowest first.
fn descartes_test(p: &UPoly) -> DescartesTest {
    let mut a: Vec<Integer> = p.coeffs().iter().rev().cloned().collect();
    while a.last().map_or(false, |c| *c == 0) {
        a.pop(); // root of p at 0: not in the open interval
    }
    let n = a.len();
    if n <= 1 {
        return DescartesTest { variations: 0, root_at_one: false };
    }
    let mut last = Ordering::Equal;
    let mut var = 0;
    let mut root_at_one = false;
    for i in 0..n {
        if i < n - 1 {
            for j in (i..n - 1).rev() {
                let (lo, hi) = a.split_at_mut(j + 1);
                if hi[0] != 0 {
                    lo[j] += &hi[0];
                }
            }
        }
        let s = a[i].cmp0();
        if i == 0 && s == Ordering::Equal {
            root_at_one = true;
        }
        if s != Ordering::Equal {
            if last != Ordering::Equal && s != last {
                var += 1;
                if var >= 2 {
                    return DescartesTest { variations: 2, root_at_one: false };
                }
            }
            last = s;
        }
    }
    DescartesTest { variations: var, root_at_one }
}

/// Number of sign variations of the Descartes transform of `f` on the open interval
/// `(lo, hi)`: an upper bound on the number of roots there, of the same parity; 0 proves there
/// is none. `f` nonzero, `lo < hi`. Used by sign evaluation at algebraic numbers.
pub fn descartes_bound(f: &UPoly, lo: &Rational, hi: &Rational) -> usize {
    let p = to_unit_interval(f, lo, hi);
    let a: Vec<Integer> = {
        let mut r = p.reverse();
        r.taylor_shift_one_in_place();
        r.into_coeffs()
    };
    sign_variations(&a)
}

/// True when `f` has no root in the open interval `(lo, hi)` by Descartes' rule (a sufficient
/// test, exact when the interval is small enough). Stops at the first sign variation.
pub fn descartes_proves_no_root(f: &UPoly, lo: &Rational, hi: &Rational) -> bool {
    let p = to_unit_interval(f, lo, hi);
    let mut a: Vec<Integer> = p.coeffs().iter().rev().cloned().collect();
    while a.last().map_or(false, |c| *c == 0) {
        a.pop();
    }
    let n = a.len();
    let mut last = Ordering::Equal;
    for i in 0..n {
        if i + 1 < n {
            for j in (i..n - 1).rev() {
                let (l, h) = a.split_at_mut(j + 1);
                if h[0] != 0 {
                    l[j] += &h[0];
                }
            }
        }
        let s = a[i].cmp0();
        if s != Ordering::Equal {
            if last != Ordering::Equal && s != last {
                return false;
            }
            last = s;
        }
    }
    true
}

/// `gamma^n f(lo + (hi - lo) x)` cleared to integers, content removed: roots in `(0,1)` are
/// the roots of `f` in `(lo, hi)`.
fn to_unit_interval(f: &UPoly, lo: &Rational, hi: &Rational) -> UPoly {
    let gamma = Integer::from(lo.denom().lcm_ref(hi.denom()));
    let beta = Integer::from(lo.numer() * Integer::from(gamma.div_exact_ref(lo.denom())));
    let delta = Integer::from(hi.numer() * Integer::from(gamma.div_exact_ref(hi.denom())));
    let alpha = Integer::from(&delta - &beta);
    let mut p = f.compose_affine(&alpha, &beta, &gamma);
    let c = p.content();
    if c > 1 {
        p = p.primitive_part();
        // primitive_part may flip the sign; signs do not matter for root isolation.
    }
    p
}

/// A root found on the unit interval: exact at `num / 2^k`, or in `(c/2^k, (c+1)/2^k)`.
enum UnitRoot {
    Point(Integer, u32),
    Cell(Integer, u32),
}

/// VCA bisection of a polynomial whose roots in `(0,1)` are wanted; `p` has no repeated root.
/// Returns them in increasing order: a zero-polynomial sentinel pushed between the two halves
/// stands for "the left end of this node is a root" and is popped after the left half.
fn isolate_unit_ordered(p: UPoly) -> Vec<UnitRoot> {
    let mut out = Vec::new();
    let mut stack: Vec<(UPoly, Integer, u32)> = vec![(p, Integer::new(), 0)];
    while let Some((p, c, k)) = stack.pop() {
        if p.is_zero() {
            out.push(UnitRoot::Point(c, k));
            continue;
        }
        let t = descartes_test(&p);
        if t.variations == 0 {
            continue;
        }
        if t.variations == 1 && !t.root_at_one && p.coeff(0) != 0 {
            out.push(UnitRoot::Cell(c, k));
            continue;
        }
        let mut left = p;
        left.scale_var_pow2_in_place(-1);
        left.remove_pow2_content_in_place();
        let mut right = left.clone();
        right.taylor_shift_one_in_place();
        let c2 = Integer::from(&c << 1);
        let mid_is_root = right.coeff(0) == 0;
        stack.push((right, Integer::from(&c2 + 1), k + 1));
        if mid_is_root {
            stack.push((UPoly::zero(), Integer::from(&c2 + 1), k + 1));
        }
        stack.push((left, c2, k + 1));
    }
    out
}

/// Isolates all real roots of a nonzero polynomial `f` (multiple roots are reported once).
/// Sorted, disjoint; every rational root is reported exactly (see `rational_roots`), every
/// irrational one in an open interval with dyadic endpoints (see `IsolatedRoot`). The intervals isolate the
/// roots of `f.square_free_part()`, which has the same real roots as `f`.
///
/// # Panics
/// If `f` is the zero polynomial (every real is a root).
///
/// # Examples
///
/// x^3 - 2x = x (x^2 - 2): 0 exactly, -sqrt2 and sqrt2 in open intervals with rational ends.
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::{count_real_roots_sturm, isolate_descartes, IsolatedRoot};
/// use rug::Rational;
///
/// let f = UPoly::from_i64s(&[0, -2, 0, 1]);
/// let roots = isolate_descartes(&f);
/// assert_eq!(roots.len(), 3);
/// assert_eq!(roots[1], IsolatedRoot::Exact(Rational::from(0)));
/// let (lo, hi) = (roots[2].lo().clone(), roots[2].hi().clone());
/// assert!(lo > 0 && Rational::from(&lo * &lo) < 2 && Rational::from(&hi * &hi) > 2);
/// // Against the slow obvious method:
/// assert_eq!(count_real_roots_sturm(&f), 3);
/// ```
pub fn isolate_descartes(f: &UPoly) -> Vec<IsolatedRoot> {
    assert!(!f.is_zero(), "isolate_descartes: the zero polynomial has every real as a root");
    let g = f.square_free_part();
    if g.is_constant() {
        return Vec::new();
    }
    let k = root_bound_pow2(&g);
    let b = pow2_rational(k);
    let lo = Rational::from(-&b);
    let mut out = isolate_open(&g, &lo, &b);
    mark_rational_roots(&g, &mut out);
    out
}

/// Replaces each isolating interval that contains a rational root of `g` by that root (the
/// interval holds exactly one root of `g`, so it is that one).
fn mark_rational_roots(g: &UPoly, roots: &mut [IsolatedRoot]) {
    if roots.iter().all(|r| r.is_exact()) {
        return;
    }
    for x in rational_roots_of_square_free(g) {
        for r in roots.iter_mut() {
            if !r.is_exact() && r.contains(&x) {
                *r = IsolatedRoot::Exact(x);
                break;
            }
        }
    }
}

/// Isolates the real roots of a nonzero `f` in the closed interval `[lo, hi]` (`lo <= hi`);
/// rational roots (those at `lo` or `hi` included) are reported exactly. Interval endpoints are rational (dyadic
/// combinations of `lo` and `hi`), sorted, disjoint, inside `[lo, hi]`.
///
/// # Panics
/// If `f` is zero or `lo > hi`.
pub fn isolate_descartes_in(f: &UPoly, lo: &Rational, hi: &Rational) -> Vec<IsolatedRoot> {
    assert!(!f.is_zero(), "isolate_descartes_in: the zero polynomial has every real as a root");
    assert!(lo <= hi, "isolate_descartes_in: empty interval");
    let g = f.square_free_part();
    if g.is_constant() {
        return Vec::new();
    }
    let mut out = Vec::new();
    if g.sign_at(lo) == Ordering::Equal {
        out.push(IsolatedRoot::Exact(lo.clone()));
    }
    if lo == hi {
        return out;
    }
    // clip to the root bound so the dyadic grid stays small
    let k = root_bound_pow2(&g);
    let b = pow2_rational(k);
    let mb = Rational::from(-&b);
    let (l2, h2) = (lo.clone().max(mb), hi.clone().min(b));
    if l2 < h2 {
        out.extend(isolate_open(&g, &l2, &h2));
    }
    // the clipped ends are not roots when they differ from lo/hi (|root| < 2^k)
    if g.sign_at(hi) == Ordering::Equal {
        out.push(IsolatedRoot::Exact(hi.clone()));
    }
    mark_rational_roots(&g, &mut out);
    out
}

/// Roots of the square-free `g` in the open interval `(lo, hi)`, plus exact roots found at
/// bisection points.
fn isolate_open(g: &UPoly, lo: &Rational, hi: &Rational) -> Vec<IsolatedRoot> {
    let p = to_unit_interval(g, lo, hi);
    let w = Rational::from(hi - lo);
    let at = |num: &Integer, k: u32| -> Rational {
        // lo + w * num / 2^k
        let t = Rational::from((num.clone(), Integer::from(1) << k));
        Rational::from(lo + Rational::from(&w * &t))
    };
    isolate_unit_ordered(p)
        .into_iter()
        .map(|u| match u {
            UnitRoot::Point(num, k) => IsolatedRoot::Exact(at(&num, k)),
            UnitRoot::Cell(c, k) => {
                let c1 = Integer::from(&c + 1);
                IsolatedRoot::Interval { lo: at(&c, k), hi: at(&c1, k) }
            }
        })
        .collect()
}

/// `2^k` as a rational (k may be negative).
pub(crate) fn pow2_rational(k: i64) -> Rational {
    if k >= 0 {
        Rational::from(Integer::from(1) << k as u32)
    } else {
        Rational::from((Integer::from(1), Integer::from(1) << (-k) as u32))
    }
}
