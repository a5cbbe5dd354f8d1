//! Resultants and discriminants of multivariate integer polynomials by evaluation/interpolation
//! modulo 62-bit primes and the CRT, exact by an a-priori coefficient bound.
//!
//! Why: the sparse subresultant PRS (`MPoly::resultant`) took 212 s for the u3-discriminant of
//! the OM1 DV (degree 8 in u3, result of degree 108 with 5436 terms); Singular does it in 0.01 s.
//!
//! Method, for res_v(p, q) with n = deg_v p, m = deg_v q >= 1: the other variables y_j are
//! evaluated on a tensor grid of D_j + 1 points, D_j = m deg_{y_j} p + n deg_{y_j} q (a bound on
//! the y_j-degree of the resultant: each Sylvester row of p contributes at most deg_{y_j} p); at
//! each point the univariate resultant mod p is the Sylvester determinant with the *formal*
//! degrees n, m (Euclid when both leading coefficients are nonzero there, Gaussian elimination
//! otherwise), so no point has to be skipped; Newton interpolation variable by variable gives the
//! resultant mod p exactly (degree bound). The CRT runs until the modulus exceeds twice
//! B = ||p||_1^m ||q||_1^n, a bound on every coefficient of the Sylvester determinant (sum over
//! permutations of products of one entry per row, each row's entries summing to ||p||_1 or
//! ||q||_1 in 1-norm). Then the symmetric residues are the coefficients: no probability.
//! The same polynomial and sign conventions as `MPoly::resultant` / `MPoly::discriminant`
//! (tests/cad/modgcd.rs compares them).

use crate::poly::modgcd::{divide_exact_modular, eval_var, interpolate_with, newton_inverses, reduce, Fp, Pp};
use crate::poly::primes::PrimeStream;
use crate::poly::MPoly;
use rug::ops::Pow;
use rug::{Integer, Rational};

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

/// Resultant of dense a, b (actual degrees = formal degrees, both nonzero) by Euclid.
fn res_euclid(mut a: Vec<u64>, mut b: Vec<u64>, f: Fp) -> u64 {
    let mut acc = 1u64;
    loop {
        let (n, m) = (a.len() - 1, b.len() - 1);
        if m == 0 {
            return f.mul(acc, f.pow(b[0], n as u64));
        }
        // r = a mod b
        let binv = f.inv(b[m]);
        while a.len() > m {
            let top = a.len() - 1;
            let q = f.mul(a[top], binv);
            if q != 0 {
                let shift = top - m;
                for (j, &bj) in b.iter().enumerate() {
                    a[j + shift] = f.sub(a[j + shift], f.mul(q, bj));
                }
            }
            a.pop();
        }
        trim(&mut a);
        if a.is_empty() {
            return 0;
        }
        let k = a.len() - 1;
        if n % 2 == 1 && m % 2 == 1 {
            acc = f.sub(0, acc);
        }
        acc = f.mul(acc, f.pow(b[m], (n - k) as u64));
        std::mem::swap(&mut a, &mut b);
    }
}

/// Determinant of the Sylvester matrix with formal degrees n = a.len() - 1, m = b.len() - 1
/// (rows of a first, highest coefficient first), by Gaussian elimination mod p.
fn res_sylvester(a: &[u64], b: &[u64], f: Fp) -> u64 {
    let (n, m) = (a.len() - 1, b.len() - 1);
    let s = n + m;
    let mut mat = vec![vec![0u64; s]; s];
    for i in 0..m {
        for (j, &c) in a.iter().rev().enumerate() {
            mat[i][i + j] = c;
        }
    }
    for i in 0..n {
        for (j, &c) in b.iter().rev().enumerate() {
            mat[m + i][i + j] = c;
        }
    }
    let mut det = 1u64;
    for col in 0..s {
        let Some(piv) = (col..s).find(|&r| mat[r][col] != 0) else {
            return 0;
        };
        if piv != col {
            mat.swap(piv, col);
            det = f.sub(0, det);
        }
        det = f.mul(det, mat[col][col]);
        let inv = f.inv(mat[col][col]);
        for r in col + 1..s {
            let t = f.mul(mat[r][col], inv);
            if t != 0 {
                for c in col..s {
                    let v = f.mul(t, mat[col][c]);
                    mat[r][c] = f.sub(mat[r][c], v);
                }
            }
        }
    }
    det
}

fn dense_in(a: &Pp, v: usize, formal: usize) -> Vec<u64> {
    let mut out = vec![0u64; formal + 1];
    for (e, &c) in a {
        out[e[v] as usize] = c;
    }
    out
}

/// res_v(a, b) mod p with formal degrees (n, m), as a polynomial in `ys`.
/// The grid of one variable: points 1..=d+1 and their Newton inverse table.
struct Grid {
    pts: Vec<u64>,
    invs: Vec<Vec<u64>>,
}

#[allow(clippy::too_many_arguments)]
fn res_p(a: &Pp, b: &Pp, v: usize, n: usize, m: usize, ys: &[usize], grids: &[Grid], nvars: usize, f: Fp) -> Pp {
    let Some((&y, rest)) = ys.split_last() else {
        let (da, db) = (dense_in(a, v, n), dense_in(b, v, m));
        let r = if da[n] != 0 && db[m] != 0 { res_euclid(da, db, f) } else { res_sylvester(&da, &db, f) };
        let mut out = Pp::new();
        if r != 0 {
            out.insert(vec![0u32; nvars], r);
        }
        return out;
    };
    let (g, rest_grids) = grids.split_last().expect("one grid per variable");
    let imgs: Vec<Pp> = g
        .pts
        .iter()
        .map(|&t| res_p(&eval_var(a, y, t, f), &eval_var(b, y, t, f), v, n, m, rest, rest_grids, nvars, f))
        .collect();
    interpolate_with(&g.pts, &g.invs, &imgs, y, f)
}

fn norm1(p: &MPoly) -> Integer {
    p.terms().map(|(_, c)| Integer::from(c.numer().abs_ref())).sum()
}

/// Resultant with respect to `var`, the same polynomial as `MPoly::resultant` (Sylvester
/// determinant, rows of p first); modular for integer inputs of positive degree in var,
/// otherwise `MPoly::resultant`.
pub fn resultant_modular(p: &MPoly, q: &MPoly, var: usize) -> MPoly {
    assert_eq!(p.nvars(), q.nvars(), "resultant: nvars differ");
    let nv = p.nvars();
    let (n, m) = (p.degree_in(var).unwrap_or(0) as usize, q.degree_in(var).unwrap_or(0) as usize);
    if p.is_zero() || q.is_zero() || n == 0 || m == 0 || !p.has_integer_coeffs() || !q.has_integer_coeffs() {
        return p.resultant(q, var);
    }
    let mut ys: Vec<usize> = p.vars_used().into_iter().chain(q.vars_used()).filter(|&y| y != var).collect();
    ys.sort();
    ys.dedup();
    let bounds: Vec<usize> =
        ys.iter().map(|&y| m * p.degree_in(y).unwrap_or(0) as usize + n * q.degree_in(y).unwrap_or(0) as usize).collect();
    let bound = Integer::from(norm1(p).pow(m as u32)) * Integer::from(norm1(q).pow(n as u32));
    let need = bound * 2u32;
    let mut primes = PrimeStream::new();
    let mut vals: std::collections::BTreeMap<Vec<u32>, Integer> = Default::default();
    let mut modulus = Integer::from(1);
    while modulus <= need {
        let f = Fp::new(primes.next_prime());
        let grids: Vec<Grid> = bounds
            .iter()
            .map(|&d| {
                let pts: Vec<u64> = (1..=d as u64 + 1).collect();
                let invs = newton_inverses(&pts, f);
                Grid { pts, invs }
            })
            .collect();
        let img = res_p(&reduce(p, f), &reduce(q, f), var, n, m, &ys, &grids, nv, f);
        let minv = f.inv(f.of(&modulus));
        let m_new = Integer::from(&modulus * f.p);
        let half = Integer::from(&m_new >> 1);
        let mut keys: Vec<Vec<u32>> = vals.keys().cloned().collect();
        keys.extend(img.keys().filter(|e| !vals.contains_key(*e)).cloned());
        for e in keys {
            let r1 = vals.entry(e.clone()).or_default();
            let r2 = img.get(&e).copied().unwrap_or(0);
            let t = f.mul(f.sub(r2, f.of(r1)), minv);
            if t != 0 {
                *r1 += Integer::from(&modulus * t);
                if *r1 > half {
                    *r1 -= &m_new;
                }
            }
        }
        vals.retain(|_, c| *c != 0);
        modulus = m_new;
    }
    MPoly::from_terms(nv, vals.into_iter().map(|(e, c)| (e, Rational::from(c))))
}

/// Discriminant with respect to `var`, the same polynomial as `MPoly::discriminant`:
/// (-1)^(n(n-1)/2) res(p, p') / lc(p), the division exact (`divide_exact_modular`).
pub fn discriminant_modular(p: &MPoly, var: usize) -> MPoly {
    let n = p.degree_in(var).unwrap_or(0) as usize;
    if p.is_zero() || n == 0 || !p.has_integer_coeffs() {
        return p.discriminant(var);
    }
    let r = resultant_modular(p, &p.derivative(var), var);
    let lc = p.coeffs_in(var).pop().expect("nonzero");
    // r / lc = (r / c) / pp(lc) with c the signed content of lc
    let c = lc.content();
    let c = if lc.leading_coeff() < 0 { -c } else { c };
    let pp = lc.primitive_part();
    let q = if pp.is_constant() {
        r.clone()
    } else {
        divide_exact_modular(&r, &pp).expect("the leading coefficient divides res(p, p') (bug)")
    };
    let d = q.scale(&c.recip());
    if (n * (n - 1) / 2) % 2 == 1 {
        -d
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sylvester_and_euclid_agree() {
        let f = Fp::new(1_000_000_007);
        let a = vec![3, 0, 5, 2];
        let b = vec![7, 1, 4];
        assert_eq!(res_euclid(a.clone(), b.clone(), f), res_sylvester(&a, &b, f));
    }
}
