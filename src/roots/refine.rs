//! Refinement of isolating intervals by bisection with exact sign evaluation.
//!
//! Every step halves the interval: the sign of the square-free polynomial at the midpoint
//! (exact, integers only for dyadic midpoints) says which half keeps the root, or that the
//! midpoint is the root.

use crate::poly::upoly::UPoly;
use crate::roots::descartes::IsolatedRoot;
use rug::Rational;
use std::cmp::Ordering;

/// One bisection step on `(lo, hi)`, an isolating interval of the square-free `f` with
/// `sign_lo = sign f(lo) != 0`. Returns `Some(mid)` when the midpoint is the root (then
/// `lo`, `hi` are untouched), otherwise shrinks `lo` or `hi` to the midpoint.
pub fn bisect_step(f: &UPoly, lo: &mut Rational, hi: &mut Rational, sign_lo: Ordering) -> Option<Rational> {
    let mid = midpoint(lo, hi);
    let s = f.sign_at(&mid);
    if s == Ordering::Equal {
        return Some(mid);
    }
    if s == sign_lo {
        *lo = mid;
    } else {
        *hi = mid;
    }
    None
}

/// `(a + b) / 2`.
pub fn midpoint(a: &Rational, b: &Rational) -> Rational {
    let mut m = Rational::from(a + b);
    m /= 2;
    m
}

/// Refines an isolating interval of the square-free `f` until its width is at most `width`
/// (or the root is found exactly). `width` must be positive.
///
/// # Panics
/// If the interval does not have a sign change of `f` at its ends (not an isolating interval
/// of the square-free `f`), or `width <= 0`.
pub fn refine_to_width(f: &UPoly, root: &IsolatedRoot, width: &Rational) -> IsolatedRoot {
    assert!(*width > 0, "refine_to_width: the width must be positive");
    let (mut lo, mut hi) = match root {
        IsolatedRoot::Exact(r) => return IsolatedRoot::Exact(r.clone()),
        IsolatedRoot::Interval { lo, hi } => (lo.clone(), hi.clone()),
    };
    let sign_lo = f.sign_at(&lo);
    let sign_hi = f.sign_at(&hi);
    assert!(
        sign_lo != Ordering::Equal && sign_hi != Ordering::Equal && sign_lo != sign_hi,
        "refine_to_width: not an isolating interval with a sign change"
    );
    while Rational::from(&hi - &lo) > *width {
        if let Some(r) = bisect_step(f, &mut lo, &mut hi, sign_lo) {
            return IsolatedRoot::Exact(r);
        }
    }
    IsolatedRoot::Interval { lo, hi }
}
