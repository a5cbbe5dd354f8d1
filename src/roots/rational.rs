//! Rational roots, found exactly: roots modulo a small prime, Hensel lifting, reconstruction,
//! exact check.
//!
//! Why it is complete: let `g` be square-free with leading coefficient `a`, and `l` a prime
//! not dividing `a` with `g mod l` square-free of the same degree. A rational root `u/v` has
//! `v | a`, so it reduces to a simple root of `g mod l`, whose Hensel lift to `l^N` is unique;
//! `a * u / v` is an integer of absolute value below `|a| 2^k` (`2^k` a root bound), so it is
//! the symmetric residue of `a * lift` once `l^N > 2 |a| 2^k`. Every candidate is then checked
//! by exact evaluation, so nothing false is reported.

use crate::poly::upoly::{modp, UPoly};
use crate::roots::bounds::root_bound_pow2;
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// All rational roots of a nonzero polynomial, sorted, each once.
///
/// # Panics
/// If `f` is zero.
///
/// # Examples
///
/// ```
/// use rps3::poly::upoly::UPoly;
/// use rps3::roots::rational_roots;
/// use rug::Rational;
///
/// // (2x - 1)(x + 3)(x^2 + 1): the rational roots are 1/2 and -3, the others are not real.
/// let f = &(&UPoly::from_i64s(&[-1, 2]) * &UPoly::from_i64s(&[3, 1])) * &UPoly::from_i64s(&[1, 0, 1]);
/// assert_eq!(rational_roots(&f), vec![Rational::from(-3), Rational::from((1, 2))]);
/// assert!(rational_roots(&UPoly::from_i64s(&[-2, 0, 1])).is_empty()); // sqrt2 is irrational
/// ```
pub fn rational_roots(f: &UPoly) -> Vec<Rational> {
    assert!(!f.is_zero(), "rational_roots of the zero polynomial");
    let out = Vec::new();
    if f.is_constant() {
        return out;
    }
    rational_roots_of_square_free(&f.square_free_part())
}

/// `rational_roots` for a square-free primitive non-constant `g` (skips the square-free part).
pub(crate) fn rational_roots_of_square_free(g: &UPoly) -> Vec<Rational> {
    let mut out = Vec::new();
    let mut g = g.clone();
    if g.coeff(0) == 0 {
        out.push(Rational::new());
        g = g.remove_zero_roots();
    }
    if g.degree() == Some(1) {
        let c = g.coeffs();
        out.push(Rational::from((Integer::from(-&c[0]), c[1].clone())));
    } else if !g.is_constant() {
        out.extend(nonzero_rational_roots(&g));
    }
    out.sort();
    out
}

/// Rational roots of a square-free primitive `g` of degree >= 2 with `g(0) != 0`.
fn nonzero_rational_roots(g: &UPoly) -> Vec<Rational> {
    let n = g.degree().unwrap_or(0);
    let lc = g.coeffs()[n].clone();
    let dg = g.derivative();
    let mut ell: u32 = 2;
    let (ell, roots_mod) = loop {
        ell = next_prime_after(ell);
        if lc.mod_u(ell) == 0 {
            continue;
        }
        let fl = modp::Zp::new(ell as u64);
        let gp = modp::reduce(g, &fl);
        let dp = modp::reduce(&dg, &fl);
        if dp.is_empty() || gp.len() != n + 1 {
            continue;
        }
        if modp::upoly_gcd(&fl, &gp, &dp).len() != 1 {
            continue; // not square-free modulo ell
        }
        let roots: Vec<u64> = (0..ell as u64).filter(|&x| crate::poly::primes::upoly_eval(&fl, &gp, x) == 0).collect();
        break (ell, roots);
    };
    if roots_mod.is_empty() {
        return Vec::new();
    }
    // target modulus l^N > 2 |lc| 2^k
    let k = root_bound_pow2(g).max(0) as u32;
    let target = Integer::from(lc.abs_ref()) << (k + 1);
    let mut out = Vec::new();
    for r0 in roots_mod {
        let mut m = Integer::from(ell);
        let mut r = Integer::from(r0);
        while m <= target {
            // Newton step modulo m^2
            m = Integer::from(&m * &m);
            let fr = Integer::from(g.eval_integer(&r) % &m);
            let dr = Integer::from(dg.eval_integer(&r) % &m);
            let inv = match dr.invert(&m) {
                Ok(v) => v,
                Err(_) => break, // cannot happen for a simple root; candidate check guards anyway
            };
            r -= fr * inv;
            r %= &m;
            if r < 0 {
                r += &m;
            }
        }
        // w = lc * r mod m, symmetric
        let mut w = Integer::from(&lc * &r) % &m;
        if w < 0 {
            w += &m;
        }
        if w > Integer::from(&m >> 1) {
            w -= &m;
        }
        let cand = Rational::from((w, lc.clone()));
        if g.sign_at(&cand) == Ordering::Equal {
            out.push(cand);
        }
    }
    out
}

fn next_prime_after(n: u32) -> u32 {
    let mut m = n + 1;
    while !crate::poly::primes::is_prime_u64(m as u64) {
        m += 1;
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_rational_roots_exactly() {
        // (3x - 1)(7x + 22)(x - 5)^2 (x^2 - 2) x
        let f = [
            UPoly::from_i64s(&[-1, 3]),
            UPoly::from_i64s(&[22, 7]),
            UPoly::from_i64s(&[-5, 1]),
            UPoly::from_i64s(&[-5, 1]),
            UPoly::from_i64s(&[-2, 0, 1]),
            UPoly::x(),
        ]
        .iter()
        .fold(UPoly::one(), |a, b| &a * b);
        let r = rational_roots(&f);
        let want = vec![Rational::from((-22, 7)), Rational::new(), Rational::from((1, 3)), Rational::from(5)];
        assert_eq!(r, want);
        assert!(rational_roots(&UPoly::from_i64s(&[-2, 0, 1])).is_empty());
        // large coefficients: root 12345678901234567/98765432109876543
        let num: Integer = "12345678901234567".parse().unwrap();
        let den: Integer = "98765432109876543".parse().unwrap();
        let x0 = Rational::from((num, den));
        let g = &UPoly::linear_vanishing_at(&x0) * &UPoly::from_i64s(&[3, 1, 0, 1, 1]);
        assert_eq!(rational_roots(&g), vec![x0]);
    }
}
