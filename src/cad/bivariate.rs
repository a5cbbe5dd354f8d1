//! Resultants and discriminants of bivariate integer polynomials in dense form, Z[x][y] as a
//! vector of `UPoly` in x: the subresultant PRS of `crate::poly::resultant` (Cohen, Algorithm
//! 3.3.7) on contiguous GMP coefficient vectors instead of sparse rational maps.
//!
//! Why: the CAD projections (slice discriminants, singular-point resultants, the second level
//! of the 3D projection) are dominated by these resultants, and the sparse `MPoly` version
//! spends most of its time in map insertions and rational normalisation. The results are the
//! same polynomials as `MPoly::resultant` / `MPoly::discriminant` (same sign conventions);
//! `tests/cad/bivariate.rs` checks that on the DV slices and on random inputs.

use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use rug::Integer;

/// A polynomial in the main variable with coefficients in Z[x]: entry k is the coefficient of
/// main^k; no trailing zero.
pub type Dense = Vec<UPoly>;

fn trim(a: &mut Dense) {
    while a.last().is_some_and(|c| c.is_zero()) {
        a.pop();
    }
}

/// `p` (2 variables, integer coefficients) in main variable `main` with coefficients in the
/// other one; `None` if a coefficient is not an integer or `p` has other variables.
pub fn to_dense(p: &MPoly, main: usize) -> Option<Dense> {
    if p.nvars() != 2 || main > 1 {
        return None;
    }
    let other = 1 - main;
    let mut coeffs: Vec<Vec<Integer>> = Vec::new();
    for (e, c) in p.terms() {
        if *c.denom() != 1 {
            return None;
        }
        let (k, j) = (e[main] as usize, e[other] as usize);
        if coeffs.len() <= k {
            coeffs.resize(k + 1, Vec::new());
        }
        if coeffs[k].len() <= j {
            coeffs[k].resize(j + 1, Integer::new());
        }
        coeffs[k][j] = c.numer().clone();
    }
    let mut d: Dense = coeffs.into_iter().map(UPoly::from_coeffs).collect();
    trim(&mut d);
    Some(d)
}

fn exact(p: &UPoly, d: &UPoly) -> UPoly {
    p.div_exact(d).expect("subresultant PRS: a division that must be exact was not (bug)")
}

/// lc(b)^(deg a - deg b + 1) * a modulo b.
fn pseudo_remainder(a: &Dense, b: &Dense) -> Dense {
    let db = b.len() - 1;
    let lb = &b[db];
    let mut r = a.clone();
    let mut e = (a.len() - 1 - db + 1) as u32;
    while r.len() > db {
        let t = r.pop().unwrap_or_else(UPoly::zero);
        let s = r.len() - db;
        for c in r.iter_mut() {
            if !c.is_zero() {
                *c = &*c * lb;
            }
        }
        for j in 0..db {
            if !b[j].is_zero() {
                r[s + j] = &r[s + j] - &(&t * &b[j]);
            }
        }
        trim(&mut r);
        e -= 1;
    }
    if e > 0 && !r.is_empty() {
        let f = lb.pow(e);
        for c in r.iter_mut() {
            *c = &*c * &f;
        }
    }
    r
}

/// Res(a, b) in the main variable, as a polynomial in the other one (the convention of
/// `MPoly::resultant`: Res(p, q) = (-1)^(deg p deg q) Res(q, p), Res(p, c) = c^deg p).
pub fn resultant_dense(p: &Dense, q: &Dense) -> UPoly {
    if p.is_empty() || q.is_empty() {
        return UPoly::zero();
    }
    let (mut a, mut b) = (p.clone(), q.clone());
    let mut negative = false;
    if a.len() < b.len() {
        if (a.len() - 1) % 2 == 1 && (b.len() - 1) % 2 == 1 {
            negative = true;
        }
        std::mem::swap(&mut a, &mut b);
    }
    let sign = |x: UPoly, negative: bool| if negative { -x } else { x };
    if b.len() == 1 {
        return sign(b[0].pow((a.len() - 1) as u32), negative);
    }
    let mut g = UPoly::one();
    let mut h = UPoly::one();
    loop {
        let da = a.len() - 1;
        let db = b.len() - 1;
        let delta = (da - db) as u32;
        if da % 2 == 1 && db % 2 == 1 {
            negative = !negative;
        }
        let r = pseudo_remainder(&a, &b);
        a = b;
        if r.is_empty() {
            return UPoly::zero();
        }
        let divisor = &g * &h.pow(delta);
        b = r.iter().map(|c| exact(c, &divisor)).collect();
        g = a.last().cloned().unwrap_or_else(UPoly::one);
        h = match delta {
            0 => h,
            1 => g.clone(),
            _ => exact(&g.pow(delta), &h.pow(delta - 1)),
        };
        if b.len() == 1 {
            break;
        }
    }
    let da = (a.len() - 1) as u32;
    let lb = &b[0];
    let res = if da == 1 { lb.clone() } else { exact(&lb.pow(da), &h.pow(da - 1)) };
    sign(res, negative)
}

fn derivative(p: &Dense) -> Dense {
    let mut d: Dense = p.iter().enumerate().skip(1).map(|(k, c)| c.scale(&Integer::from(k))).collect();
    trim(&mut d);
    d
}

/// disc(p) = (-1)^(n(n-1)/2) Res(p, p') / lc(p) in the main variable (`MPoly::discriminant`).
pub fn discriminant_dense(p: &Dense) -> UPoly {
    if p.is_empty() {
        return UPoly::zero();
    }
    let deg = p.len() - 1;
    if deg == 0 {
        return UPoly::one();
    }
    let r = resultant_dense(p, &derivative(p));
    let d = exact(&r, &p[deg]);
    if (deg * (deg - 1) / 2) % 2 == 1 {
        -d
    } else {
        d
    }
}

/// Res_main(p, q) of bivariate polynomials as a polynomial in the other variable: dense when
/// both have integer coefficients, else by `MPoly::resultant`.
pub fn resultant(p: &MPoly, q: &MPoly, main: usize) -> UPoly {
    match (to_dense(p, main), to_dense(q, main)) {
        (Some(a), Some(b)) => resultant_dense(&a, &b),
        _ => UPoly::from_mpoly(&p.resultant(q, main), 1 - main).unwrap_or_else(|_| UPoly::zero()),
    }
}

/// disc_main(p) as a polynomial in the other variable (dense when possible).
pub fn discriminant(p: &MPoly, main: usize) -> UPoly {
    match to_dense(p, main) {
        Some(a) => discriminant_dense(&a),
        None => UPoly::from_mpoly(&p.discriminant(main), 1 - main).unwrap_or_else(|_| UPoly::zero()),
    }
}
