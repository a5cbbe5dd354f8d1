//! Refinement of isolating intervals by bisection with exact sign evaluation.
//!
//! Every step halves the interval: the sign of the square-free polynomial at the midpoint
//! (exact, integers only for dyadic midpoints) says which half keeps the root, or that the
//! midpoint is the root.

use crate::poly::upoly::UPoly;
use crate::roots::descartes::IsolatedRoot;
use rug::ops::Pow;
use rug::{Float, Integer, Rational};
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
///
/// # Examples
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::{isolate_descartes, refine_to_width};
/// use rug::Rational;
///
/// let f = UPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
/// let width = Rational::from((1, 1u64 << 40));
/// let r = refine_to_width(&f, &isolate_descartes(&f)[1], &width);
/// assert!(r.width() <= width);
/// assert!(Rational::from(r.lo() * r.lo()) < 2 && Rational::from(r.hi() * r.hi()) > 2);
/// assert!((r.lo().to_f64() - std::f64::consts::SQRT_2).abs() < 1e-11);
/// ```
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
    match refine_qir(f, &mut lo, &mut hi, sign_lo, width) {
        Some(r) => IsolatedRoot::Exact(r),
        None => IsolatedRoot::Interval { lo, hi },
    }
}

/// Exact sign and an approximation (`prec` bits) of `f(x)`.
fn value_at(f: &UPoly, x: &Rational, prec: u32) -> (Ordering, Float) {
    let n = f.degree().unwrap_or(0) as u32;
    let d = x.denom();
    if *d == 1 || d.is_power_of_two() {
        let k = d.significant_bits() - 1;
        let acc = f.eval_dyadic_scaled(x.numer(), k);
        let v = Float::with_val(prec, &acc) >> (k * n);
        (acc.cmp0(), v)
    } else {
        let acc = f.eval_homogeneous(x.numer(), d);
        let dn = Float::with_val(prec, d).pow(n);
        (acc.cmp0(), Float::with_val(prec, &acc) / dn)
    }
}

/// Quadratic interval refinement (Abbott): a secant guess picks one of `N` equal subintervals,
/// two exact signs confirm it, and `N` is squared after a success and square-rooted after a
/// miss (a miss still shrinks the interval). Converges quadratically near simple roots;
/// every step is decided by exact signs only, the floating-point secant merely guesses.
///
/// `(lo, hi)` is an isolating interval of the square-free `f` with `sign_lo = sign f(lo)`;
/// refined in place until `hi - lo <= width`. Returns `Some(x)` when the root `x` was hit
/// exactly (then `lo`, `hi` are left at an isolating interval around it).
pub fn refine_qir(
    f: &UPoly,
    lo: &mut Rational,
    hi: &mut Rational,
    sign_lo: Ordering,
    width: &Rational,
) -> Option<Rational> {
    let mut log_n: u32 = 2;
    let prec_for = |log_n: u32| 64 + 4 * log_n;
    let (_, mut vlo) = value_at(f, lo, prec_for(log_n));
    let (_, mut vhi) = value_at(f, hi, prec_for(log_n));
    loop {
        let w = Rational::from(&*hi - &*lo);
        if w <= *width {
            return None;
        }
        // do not overshoot the target by much: N <= 2 * w / width
        let need = {
            let ratio = Rational::from(&w / width);
            let c = Integer::from(ratio.ceil_ref());
            c.significant_bits().max(1)
        };
        let ln = log_n.min(need);
        let n_sub = Integer::from(1) << ln;
        let p = prec_for(ln);
        // secant guess t in (0, 1)
        let t = {
            let den = Float::with_val(p, &vlo - &vhi);
            let q = Float::with_val(p, &vlo / &den);
            if q.is_finite() && q > 0 && q < 1 { q } else { Float::with_val(p, 0.5) }
        };
        let j_f = Float::with_val(p, &t * &n_sub).round();
        let mut j = j_f.to_integer().unwrap_or_else(|| Integer::from(&n_sub >> 1));
        let top = Integer::from(&n_sub - 1);
        if j < 1 {
            j = Integer::from(1);
        }
        if j > top {
            j = top.clone();
        }
        let step = Rational::from((w.numer().clone(), Integer::from(w.denom() * &n_sub)));
        let m = Rational::from(&*lo + Rational::from(&step * &j));
        let (sm, vm) = value_at(f, &m, prec_for(2 * ln));
        if sm == Ordering::Equal {
            return Some(m);
        }
        let success;
        if sm == sign_lo {
            // root in (m, hi): try (m, m + step)
            if j == top {
                *lo = m;
                vlo = vm;
                success = true;
            } else {
                let m2 = Rational::from(&m + &step);
                let (s2, v2) = value_at(f, &m2, prec_for(2 * ln));
                if s2 == Ordering::Equal {
                    return Some(m2);
                }
                if s2 != sign_lo {
                    *lo = m;
                    *hi = m2;
                    vlo = vm;
                    vhi = v2;
                    success = true;
                } else {
                    *lo = m2;
                    vlo = v2;
                    success = false;
                }
            }
        } else {
            // root in (lo, m): try (m - step, m)
            if j == 1 {
                *hi = m;
                vhi = vm;
                success = true;
            } else {
                let m2 = Rational::from(&m - &step);
                let (s2, v2) = value_at(f, &m2, prec_for(2 * ln));
                if s2 == Ordering::Equal {
                    return Some(m2);
                }
                if s2 == sign_lo {
                    *lo = m2;
                    *hi = m;
                    vlo = v2;
                    vhi = vm;
                    success = true;
                } else {
                    *hi = m2;
                    vhi = v2;
                    success = false;
                }
            }
        }
        log_n = if success { (2 * ln).min(1 << 20) } else { (ln / 2).max(1) };
    }
}
