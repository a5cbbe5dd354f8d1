//! Bounds on the roots of a univariate integer polynomial, shared by Descartes isolation and
//! the rational-root search (its own module so that neither of them imports the other).

use crate::poly::upoly::UPoly;

/// Smallest `k` found by Fujiwara's bound with `|z| < 2^k` for every complex root `z` of `f`
/// (`f` nonzero, non-constant). Uses bit lengths only.
pub fn root_bound_pow2(f: &UPoly) -> i64 {
    let n = match f.degree() {
        Some(n) if n > 0 => n,
        _ => return 0,
    };
    let c = f.coeffs();
    let ln = c[n].significant_bits() as i64;
    // |a_{n-i} / a_n| < 2^(bits(a_{n-i}) - ln + 1); its i-th root is < 2^ceil(e/i).
    let mut best: Option<i64> = None;
    for i in 1..=n {
        let a = &c[n - i];
        if *a == 0 {
            continue;
        }
        let e = a.significant_bits() as i64 - ln + 1;
        let t = e.div_euclid(i as i64) + if e.rem_euclid(i as i64) != 0 { 1 } else { 0 };
        best = Some(best.map_or(t, |b: i64| b.max(t)));
    }
    // Fujiwara: |z| <= 2 * max_i |a_{n-i}/a_n|^(1/i) < 2^(1 + max t_i).
    best.map_or(0, |b| b + 1)
}
