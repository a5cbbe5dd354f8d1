//! Polynomials over a word-size prime field Z/pZ (p < 2^62): dense univariate arithmetic
//! (roots, gcds, resultants, interpolation), sparse multivariate evaluation, null spaces, and
//! the CRT with rational reconstruction. Used by the modular implicitization of the DV
//! (`elim::dv`), the user engine (`elim::user`) and the exact gcd of `poly::upoly`.
//!
//! Why our own and not `MPoly`: the discriminant variety is found by sampling thousands of points
//! of the critical variety over F_p and solving a linear system for the coefficients of the
//! implicit equation, once per prime. With `rug` rationals this would be ~100x slower; with u64
//! residues and u128 products it is a few milliseconds per prime. Nothing computed here is trusted
//! on its own: the exact result is rebuilt over Q (CRT + rational reconstruction) and then checked
//! exactly (see `proof`).

use crate::poly::MPoly;
/// The prime fields, the primality test and the prime supply live in `crate::poly::primes`.
pub use crate::poly::primes::{is_prime_u64, upoly_eval, upoly_gcd, upoly_rem, upoly_trim, Mont, PrimeStream, Zp};
use rug::{Integer, Rational};

/// SplitMix64: a tiny deterministic generator (the crate has no `rand` dependency; sampling
/// needs reproducibility, not cryptographic quality).
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform-ish in [0, n).
    pub fn below(&mut self, n: u64) -> u64 {
        ((self.next_u64() as u128 * n as u128) >> 64) as u64
    }
}

// ---------------------------------------------------------------------------------------------
// Sparse multivariate polynomials mod p: only evaluation is needed.

/// A multivariate polynomial reduced mod p, for fast evaluation at points of F_p^n.
#[derive(Clone, Debug)]
pub struct ModPoly {
    pub nvars: usize,
    pub terms: Vec<(Vec<u32>, u64)>,
}

impl ModPoly {
    /// `None` when p divides a denominator.
    pub fn from_mpoly(f: &Zp, p: &MPoly) -> Option<ModPoly> {
        let mut terms = Vec::with_capacity(p.num_terms());
        for (e, c) in p.terms() {
            let r = f.from_rational(c)?;
            if r != 0 {
                terms.push((e.clone(), r));
            }
        }
        Some(ModPoly { nvars: p.nvars(), terms })
    }
    /// Value at a point, with per-variable power tables computed on the fly.
    pub fn eval(&self, f: &Zp, x: &[u64]) -> u64 {
        let maxdeg = self.terms.iter().flat_map(|(e, _)| e.iter().copied()).max().unwrap_or(0) as usize;
        let pw: Vec<Vec<u64>> = x
            .iter()
            .map(|&v| {
                let mut t = Vec::with_capacity(maxdeg + 1);
                let mut acc = 1u64;
                for _ in 0..=maxdeg {
                    t.push(acc);
                    acc = f.mul(acc, v);
                }
                t
            })
            .collect();
        let mut s = 0u64;
        for (e, c) in &self.terms {
            let mut t = *c;
            for (i, &k) in e.iter().enumerate() {
                if k > 0 {
                    t = f.mul(t, pw[i][k as usize]);
                }
            }
            s = f.add(s, t);
        }
        s
    }
    /// Coefficients as a univariate polynomial in `var` after fixing all other variables to
    /// `x` (the entry `x[var]` is ignored).
    pub fn univariate_in(&self, f: &Zp, var: usize, x: &[u64]) -> Vec<u64> {
        let deg = self.terms.iter().map(|(e, _)| e[var]).max().unwrap_or(0) as usize;
        let mut out = vec![0u64; deg + 1];
        for (e, c) in &self.terms {
            let mut t = *c;
            for (i, &k) in e.iter().enumerate() {
                if i != var && k > 0 {
                    t = f.mul(t, f.pow(x[i], k as u64));
                }
            }
            let k = e[var] as usize;
            out[k] = f.add(out[k], t);
        }
        upoly_trim(&mut out);
        out
    }
}

// ---------------------------------------------------------------------------------------------
// Dense univariate polynomials mod p (coefficients low to high, no trailing zeros).



pub fn upoly_mul(f: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return vec![];
    }
    let mut out = vec![0u64; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        if x == 0 {
            continue;
        }
        for (j, &y) in b.iter().enumerate() {
            out[i + j] = f.add(out[i + j], f.mul(x, y));
        }
    }
    upoly_trim(&mut out);
    out
}


/// base^e modulo m.
pub fn upoly_powmod(f: &Zp, base: &[u64], mut e: u64, m: &[u64]) -> Vec<u64> {
    // Make the modulus monic once: upoly_rem then needs no inversion (an inversion costs as
    // much as 60 products, and powmod calls rem 120 times).
    let mut m = m.to_vec();
    upoly_trim(&mut m);
    let lc = *m.last().expect("powmod modulo zero");
    if lc != 1 {
        let inv = f.inv(lc);
        for c in m.iter_mut() {
            *c = f.mul(*c, inv);
        }
    }
    let m = &m[..];
    let mut r = vec![1u64];
    let mut b = upoly_rem(f, base, m);
    while e > 0 {
        if e & 1 == 1 {
            r = upoly_rem(f, &upoly_mul(f, &r, &b), m);
        }
        b = upoly_rem(f, &upoly_mul(f, &b, &b), m);
        e >>= 1;
    }
    r
}

/// The distinct roots in F_p of a nonzero polynomial (Cantor-Zassenhaus equal-degree splitting
/// of gcd(a, x^p - x)).
pub fn upoly_roots(f: &Zp, a: &[u64], rng: &mut SplitMix) -> Vec<u64> {
    let mut a = a.to_vec();
    upoly_trim(&mut a);
    if a.len() <= 1 {
        return vec![];
    }
    let xp = upoly_powmod(f, &[0, 1], f.p, &a);
    let mut xp_minus_x = xp.clone();
    if xp_minus_x.len() < 2 {
        xp_minus_x.resize(2, 0);
    }
    xp_minus_x[1] = f.sub(xp_minus_x[1], 1);
    upoly_trim(&mut xp_minus_x);
    let g = upoly_gcd(f, &a, &xp_minus_x);
    let mut out = Vec::new();
    split_linear_factors(f, &g, rng, &mut out);
    out
}

fn split_linear_factors(f: &Zp, g: &[u64], rng: &mut SplitMix, out: &mut Vec<u64>) {
    let d = g.len().saturating_sub(1);
    if d == 0 {
        return;
    }
    if d == 1 {
        // g monic: x + g0
        out.push(f.neg(g[0]));
        return;
    }
    loop {
        let shift = rng.below(f.p);
        let h = upoly_powmod(f, &[shift, 1], (f.p - 1) / 2, g);
        let mut h1 = h.clone();
        if h1.is_empty() {
            h1.push(0);
        }
        h1[0] = f.sub(h1[0], 1);
        upoly_trim(&mut h1);
        let k = upoly_gcd(f, g, &h1);
        let dk = k.len().saturating_sub(1);
        if dk > 0 && dk < d {
            let other = upoly_div_exact(f, g, &k);
            split_linear_factors(f, &k, rng, out);
            split_linear_factors(f, &other, rng, out);
            return;
        }
    }
}

/// Exact quotient a / b (b divides a).
pub fn upoly_div_exact(f: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut r = a.to_vec();
    upoly_trim(&mut r);
    let db = b.len() - 1;
    let inv = f.inv(b[db]);
    if r.len() <= db {
        return vec![];
    }
    let mut q = vec![0u64; r.len() - db];
    while r.len() > db {
        let k = r.len() - 1;
        let c = f.mul(r[k], inv);
        let shift = k - db;
        q[shift] = c;
        for i in 0..=db {
            r[shift + i] = f.sub(r[shift + i], f.mul(c, b[i]));
        }
        upoly_trim(&mut r);
    }
    q
}

// ---------------------------------------------------------------------------------------------
// Linear algebra mod p.

/// A basis of the right null space {v : M v = 0} of a matrix given by rows of length `ncols`
/// (Gauss-Jordan elimination in Montgomery form).
pub fn nullspace(f: &Zp, mut rows: Vec<Vec<u64>>, ncols: usize) -> Vec<Vec<u64>> {
    let mo = Mont::new(f.p);
    for row in rows.iter_mut() {
        for x in row.iter_mut() {
            *x = mo.to_mont(*x);
        }
    }
    let one_m = mo.to_mont(1);
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0usize;
    for col in 0..ncols {
        let Some(pr) = (r..rows.len()).find(|&i| rows[i][col] != 0) else { continue };
        rows.swap(r, pr);
        // inverse in Montgomery form: to_mont(inv(from_mont(x)))
        let inv = mo.to_mont(f.inv(mo.from_mont(rows[r][col])));
        for x in rows[r][col..].iter_mut() {
            *x = mo.mul(*x, inv);
        }
        debug_assert_eq!(rows[r][col], one_m);
        let pivot_row = rows[r].clone();
        let nz: Vec<usize> = (col..ncols).filter(|&j| pivot_row[j] != 0).collect();
        for (i, row) in rows.iter_mut().enumerate() {
            if i == r {
                continue;
            }
            let c = row[col];
            if c == 0 {
                continue;
            }
            for &j in &nz {
                row[j] = f.sub(row[j], mo.mul(c, pivot_row[j]));
            }
        }
        pivots.push(col);
        r += 1;
        if r == rows.len() {
            break;
        }
    }
    let mut is_pivot = vec![false; ncols];
    for &c in &pivots {
        is_pivot[c] = true;
    }
    let mut basis = Vec::new();
    for free in 0..ncols {
        if is_pivot[free] {
            continue;
        }
        let mut v = vec![0u64; ncols];
        v[free] = 1;
        for (i, &pc) in pivots.iter().enumerate() {
            v[pc] = f.neg(mo.from_mont(rows[i][free]));
        }
        basis.push(v);
    }
    basis
}

// ---------------------------------------------------------------------------------------------
// Chinese remaindering and rational reconstruction.

/// Combines x = r1 mod m1 and x = r2 mod p into x mod m1*p (symmetric range not applied).
pub fn crt_step(r1: &Integer, m1: &Integer, r2: u64, p: u64) -> Integer {
    // x = r1 + m1 * t, t = (r2 - r1) * m1^-1 mod p
    let f = Zp::new(p);
    let r1p = f.from_integer(r1);
    let m1p = f.from_integer(m1);
    let t = f.mul(f.sub(r2, r1p), f.inv(m1p));
    Integer::from(r1 + Integer::from(m1 * t))
}

/// The rational n/d with |n|, d <= sqrt(m/2) and n = d r mod m, if one exists (Wang).
pub fn rational_reconstruct(r: &Integer, m: &Integer) -> Option<Rational> {
    let bound = Integer::from(m >> 1).sqrt();
    let (mut r0, mut r1) = (m.clone(), Integer::from(r % m));
    if r1 < 0 {
        r1 += m;
    }
    let (mut t0, mut t1) = (Integer::from(0), Integer::from(1));
    while r1 > bound {
        let (q, rem) = r0.clone().div_rem_floor(r1.clone());
        r0 = std::mem::replace(&mut r1, rem);
        let t2 = Integer::from(&t0 - Integer::from(&q * &t1));
        t0 = std::mem::replace(&mut t1, t2);
    }
    if t1 == 0 || Integer::from(t1.abs_ref()) > bound {
        return None;
    }
    let q = Rational::from((r1, t1));
    Some(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_and_roots_agree_with_brute_force() {
        let f = Zp::new(1_000_003);
        for a in [2u64, 3, 5, 10, 12345, 999_999] {
            match f.sqrt(a) {
                Some(r) => assert_eq!(f.mul(r, r), a),
                None => assert_ne!(f.pow(a, (f.p - 1) / 2), 1),
            }
        }
        // (x-3)(x-7)(x^2+1) over F_13: roots 3, 7, 5, 8 (5^2 = 25 = -1 mod 13)
        let g = Zp::new(13);
        let mut rng = SplitMix(1);
        let poly = upoly_mul(&g, &upoly_mul(&g, &[g.neg(3), 1], &[g.neg(7), 1]), &[1, 0, 1]);
        let mut roots = upoly_roots(&g, &poly, &mut rng);
        roots.sort();
        let brute: Vec<u64> = (0..13).filter(|&x| {
            poly.iter().rev().fold(0, |acc, &c| g.add(g.mul(acc, x), c)) == 0
        }).collect();
        assert_eq!(roots, brute);
    }

    #[test]
    fn nullspace_of_a_rank_deficient_matrix() {
        let f = Zp::new(101);
        let rows = vec![vec![1, 2, 3], vec![2, 4, 6], vec![1, 0, 1]];
        let ns = nullspace(&f, rows.clone(), 3);
        assert_eq!(ns.len(), 1);
        for r in &rows {
            let s = r.iter().zip(&ns[0]).fold(0, |acc, (&a, &b)| f.add(acc, f.mul(a, b)));
            assert_eq!(s, 0);
        }
    }

    #[test]
    fn montgomery_matches_plain_products() {
        for p in PrimeStream::new().take(3).chain([1_000_003u64]) {
            let f = Zp::new(p);
            let mo = Mont::new(p);
            let mut rng = SplitMix(p);
            for _ in 0..1000 {
                let (a, b) = (rng.below(p), rng.below(p));
                assert_eq!(mo.from_mont(mo.mul(mo.to_mont(a), mo.to_mont(b))), f.mul(a, b));
            }
        }
    }

    #[test]
    fn rational_reconstruction_round_trip() {
        let q = Rational::from((-1234567, 890123));
        let mut m = Integer::from(1);
        let mut r = Integer::from(0);
        for p in PrimeStream::new().take(2) {
            let f = Zp::new(p);
            let rp = f.from_rational(&q).unwrap();
            r = crt_step(&r, &m, rp, p);
            m *= p;
        }
        assert_eq!(rational_reconstruct(&r, &m), Some(q));
    }

    #[test]
    fn miller_rabin_matches_trial_division() {
        for n in 0u64..2000 {
            let slow = n >= 2 && (2..n).take_while(|d| d * d <= n).all(|d| n % d != 0);
            assert_eq!(is_prime_u64(n), slow, "n = {n}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Resultants and interpolation of univariates mod p.

/// Resultant of two univariate polynomials over F_p (Euclid, with the usual sign and
/// leading-coefficient bookkeeping). Zero iff they have a common root in the closure.
pub fn upoly_resultant(f: &Zp, a: &[u64], b: &[u64]) -> u64 {
    let mut a = a.to_vec();
    let mut b = b.to_vec();
    upoly_trim(&mut a);
    upoly_trim(&mut b);
    if a.is_empty() || b.is_empty() {
        return 0;
    }
    let mut res = 1u64;
    loop {
        let da = a.len() - 1;
        let db = b.len() - 1;
        if db == 0 {
            return f.mul(res, f.pow(b[0], da as u64));
        }
        let r = upoly_rem(f, &a, &b);
        if r.is_empty() {
            return 0;
        }
        let dr = r.len() - 1;
        // res(a, b) = (-1)^(da db) lc(b)^(da - dr) res(b, r)
        if (da * db) % 2 == 1 {
            res = f.neg(res);
        }
        res = f.mul(res, f.pow(b[db], (da - dr) as u64));
        a = b;
        b = r;
    }
}

/// The polynomial of degree < xs.len() taking the values ys at the distinct points xs (Newton).
pub fn upoly_interpolate(f: &Zp, xs: &[u64], ys: &[u64]) -> Vec<u64> {
    let n = xs.len();
    let mut c = ys.to_vec();
    // Consecutive nodes (the usual case here): xs[i] - xs[i - j] = j, so n inversions suffice.
    let consecutive = xs.windows(2).all(|w| w[1] == f.add(w[0], 1));
    let inv_j: Vec<u64> = if consecutive { (0..n as u64).map(|j| if j == 0 { 0 } else { f.inv(j % f.p) }).collect() } else { Vec::new() };
    for j in 1..n {
        for i in (j..n).rev() {
            let num = f.sub(c[i], c[i - 1]);
            let inv = if consecutive { inv_j[j] } else { f.inv(f.sub(xs[i], xs[i - j])) };
            c[i] = f.mul(num, inv);
        }
    }
    // Horner back to monomial basis
    let mut out = vec![0u64; 1];
    for i in (0..n).rev() {
        // out = out * (x - xs[i]) + c[i]
        let mut nxt = vec![0u64; out.len() + 1];
        for (k, &o) in out.iter().enumerate() {
            nxt[k + 1] = f.add(nxt[k + 1], o);
            nxt[k] = f.sub(nxt[k], f.mul(o, xs[i]));
        }
        nxt[0] = f.add(nxt[0], c[i]);
        out = nxt;
    }
    upoly_trim(&mut out);
    out
}

