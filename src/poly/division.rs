//! Exact division and reduction modulo a polynomial monic in one variable.

use super::mpoly::MPoly;
use rug::Rational;

/// Exact division by multivariate division with lex leading terms (variable 0 most significant).
///
/// If d divides p, every partial remainder is a multiple of d, so its leading monomial is a
/// multiple of lm(d): the loop either ends with remainder zero or meets a leading monomial that
/// lm(d) does not divide (then d does not divide p). Since deg_i(q d) = deg_i(q) + deg_i(d), a
/// quotient term above deg_i(p) - deg_i(d) in some variable also proves non-divisibility and
/// keeps the loop short in that case.
pub fn div_exact_lex(p: &MPoly, d: &MPoly) -> Option<MPoly> {
    assert_eq!(p.nvars, d.nvars, "div_exact: nvars differ");
    let n = p.nvars;
    if d.is_zero() {
        return None;
    }
    if p.is_zero() {
        return Some(MPoly::zero(n));
    }
    let (ld, lc) = {
        let (e, c) = d.terms.iter().next_back().unwrap();
        (e.clone(), c.clone())
    };
    let mut bound = vec![0u32; n];
    for i in 0..n {
        let dp = p.degree_in(i).unwrap();
        let dd = d.degree_in(i).unwrap();
        if dd > dp {
            return None;
        }
        bound[i] = dp - dd;
    }
    if d.terms.len() == 1 {
        // Division by a monomial: term by term.
        let inv = lc.recip();
        let mut q = MPoly::zero(n);
        for (e, c) in &p.terms {
            if e.iter().zip(&ld).any(|(a, b)| a < b) {
                return None;
            }
            let f: Vec<u32> = e.iter().zip(&ld).map(|(a, b)| a - b).collect();
            q.terms.insert(f, Rational::from(c * &inv));
        }
        return Some(q);
    }
    let inv = lc.recip();
    let mut r = p.clone();
    let mut q = MPoly::zero(n);
    let mut shift = vec![0u32; n];
    while let Some((e, c)) = r.terms.pop_last() {
        for i in 0..n {
            if e[i] < ld[i] || e[i] - ld[i] > bound[i] {
                return None;
            }
            shift[i] = e[i] - ld[i];
        }
        let t = Rational::from(&c * &inv);
        // r -= t * x^shift * (d - lt(d)); the leading term has already been removed.
        for (f, a) in d.terms.iter().rev().skip(1) {
            let g: Vec<u32> = f.iter().zip(&shift).map(|(x, y)| x + y).collect();
            r.add_term(g, -Rational::from(a * &t));
        }
        q.terms.insert(shift.clone(), t);
    }
    Some(q)
}

/// Remainder of p modulo m, m monic in `var`: working on the coefficients in var from the top,
/// x^k with k >= deg m is replaced by -x^(k - deg m) * (m - x^deg m).
pub fn rem_monic_in(p: &MPoly, m: &MPoly, var: usize) -> MPoly {
    assert_eq!(p.nvars, m.nvars, "rem_monic: nvars differ");
    let n = p.nvars;
    let mc = m.coeffs_in(var);
    assert!(!mc.is_empty(), "rem_monic: modulus is zero");
    let dm = mc.len() - 1;
    assert!(mc[dm] == MPoly::one(n), "rem_monic: modulus is not monic in the variable");
    if dm == 0 {
        return MPoly::zero(n);
    }
    let mut c = p.coeffs_in(var);
    for k in (dm..c.len()).rev() {
        if c[k].is_zero() {
            continue;
        }
        let ck = std::mem::replace(&mut c[k], MPoly::zero(n));
        for (j, mj) in mc.iter().enumerate().take(dm) {
            if !mj.is_zero() {
                c[k - dm + j] -= &ck * mj;
            }
        }
    }
    c.truncate(dm);
    MPoly::from_coeffs_in(n, var, &c)
}
