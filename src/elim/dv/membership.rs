//! Exact proof that the DV vanishes on the critical variety V = {N = 0, D = 0}, and that no
//! smaller polynomial does. Independent re-check: `verify::dv`. Mathematics: docs/dv.md.
//!
//! **Dominant components** (those over a dense part of the sphere). For a factor f with
//! g = f_abc(F1, F2, F3^2) (f_abc: f in (a, b, C), see [`u_to_abc`]) and D = sum_j d_j z^j,
//! let e = deg_z g - 2 and define, by the recursion d3^(n-2) z^n = A_n z^2 + B_n z + C_n mod D,
//!   R = sum_m g_m d3^(e-m+2) (A_m z^2 + B_m z + C_m)   (so d3^e g - R is a multiple of D).
//! We show R = 0 modulo N, i.e. the explicit membership **d3^e g in (N, D)**:
//! 1. every coefficient of the normal form NF(R_i) mod N (N monic in the elimination variable
//!    x1) is an integer of absolute value <= B, a bound computed from L1 norms
//!    (|fg|_1 <= |f|_1 |g|_1; NF multiplies an L1 norm by at most 3^(deg/2));
//! 2. sign symmetries of F1, F2, F3^2 and D (checked exactly) make NF(R_i) a monomial times
//!    H_i(Y, W), Y, W the squares of the two other sphere variables, of total degree <= delta;
//! 3. modulo each prime p of a list with product > B, H_i vanishes on a triangular grid
//!    (delta + 1 rows, row j with delta + 1 - j points): at each grid point of the sphere over F_p
//!    with d3 != 0, g = 0 in F_p[z]/(D(z, q0)), and R(q0) = d3(q0)^e (g mod D(., q0)). A bivariate
//!    polynomial of total degree <= delta vanishing on such a grid is zero; so NF(R) = 0 mod p
//!    for every p, hence NF(R) = 0 over Z.
//!
//! Then g = 0 on V minus {d3 = 0}, which is dense in every dominant component.
//!
//! **Vertical components** (Gamma x z-line, Gamma a curve of the sphere where every d_j
//! vanishes). Candidate planes {y_k = 0}: D vanishes on (sphere cap {y_k = 0}) x C exactly. After
//! dividing each NF(d_j) by the plane variables, the resultants Res_x1(N, .) have gcd 1 over Q:
//! no other curve is common to all d_j. A factor vanishing on each plane component is found
//! exactly (g restricted to y_k = 0, reduced modulo N there, is 0).
//!
//! **Surfaces** (minimality): for each factor, an exact smooth point of V on a component it
//! covers where det[grad N; grad D; grad F_1; grad F_2] != 0, so F maps that component onto a
//! surface; with irreducible, distinct factors, their product is the least polynomial
//! vanishing on F(V).

pub use crate::cert::dv::{RemainderBounds, DominantProof, PlaneProof, VerticalProof, SurfaceWitness};
use crate::poly::modp::{is_prime_u64, Mont};
use crate::poly::MPoly;
use crate::robot::DkpSystem;
use rug::{Integer, Rational};
use serde::Serialize;

/// P(u1, u2, u3) -> P(a, b, C) through u1 = a, u2 = b + s, u3 = b - s, s^2 = 3C (that is
/// rho2^2 = b + sqrt3 c, rho3^2 = b - sqrt3 c), made primitive over Z. `None` if P is not even
/// in s (then it is not a polynomial in C).
pub fn u_to_abc(p: &MPoly) -> Option<MPoly> {
    let a = MPoly::var(4, 0);
    let b = MPoly::var(4, 1);
    let s = MPoly::var(4, 3);
    let q = p.compose(&[a, &b + &s, &b - &s]);
    let mut out = MPoly::zero(3);
    for (e, c) in q.terms() {
        if e[3] % 2 == 1 {
            return None;
        }
        let k = e[3] / 2;
        let three_k = Integer::from(3u32).pow(k);
        out.add_term(vec![e[0], e[1], e[2] + k], Rational::from(c * Rational::from(three_k)));
    }
    Some(out.primitive_part())
}

use rug::ops::Pow;

/// Degree and L1-norm bound of a polynomial in the sphere variables (None: zero).
type Bound = Option<(u32, Integer)>;

fn b_mul(x: &Bound, y: &Bound) -> Bound {
    match (x, y) {
        (Some((d1, n1)), Some((d2, n2))) => Some((d1 + d2, Integer::from(n1 * n2))),
        _ => None,
    }
}
fn b_add(x: &Bound, y: &Bound) -> Bound {
    match (x, y) {
        (Some((d1, n1)), Some((d2, n2))) => Some(((*d1).max(*d2), Integer::from(n1 + n2))),
        (Some(v), None) | (None, Some(v)) => Some(v.clone()),
        (None, None) => None,
    }
}
fn b_pow(x: &Bound, k: u32) -> Bound {
    x.as_ref().map(|(d, n)| (d * k, Integer::from(n.pow(k))))
}

/// Bounds per power of z of a polynomial in (z, y1, y2, y3): degree in y and L1 norm.
fn profile(p: &MPoly) -> Vec<Bound> {
    let deg = p.degree_in(0).unwrap_or(0) as usize;
    let mut out: Vec<Bound> = vec![None; deg + 1];
    for (e, c) in p.terms() {
        let d = e[1] + e[2] + e[3];
        let n = Integer::from(c.numer().abs_ref());
        out[e[0] as usize] = b_add(&out[e[0] as usize], &Some((d, n)));
    }
    out
}
fn prof_mul(a: &[Bound], b: &[Bound]) -> Vec<Bound> {
    let mut out: Vec<Bound> = vec![None; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] = b_add(&out[i + j], &b_mul(x, y));
        }
    }
    out
}


/// Bounds for R built from g = P_abc(F1, F2, F3^2) and D (integer coefficients).
pub fn remainder_bounds(p_abc: &MPoly, f: &[MPoly; 3], d: &MPoly) -> Result<(RemainderBounds, Integer), String> {
    let pf: Vec<Vec<Bound>> = f.iter().map(profile).collect();
    let mut pw: Vec<Vec<Vec<Bound>>> = Vec::new();
    for (i, pr) in pf.iter().enumerate() {
        let maxe = p_abc.degree_in(i).unwrap_or(0) * if i == 2 { 2 } else { 1 };
        let base = pr.clone();
        let mut v = vec![vec![Some((0u32, Integer::from(1)))]];
        for k in 1..=maxe {
            let next = prof_mul(&v[(k - 1) as usize], &base);
            v.push(next);
        }
        pw.push(v);
    }
    let mut g: Vec<Bound> = Vec::new();
    for (e, c) in p_abc.terms() {
        let t = prof_mul(&prof_mul(&pw[0][e[0] as usize], &pw[1][e[1] as usize]), &pw[2][2 * e[2] as usize]);
        let cn = Integer::from(c.numer().abs_ref());
        if g.len() < t.len() {
            g.resize(t.len(), None);
        }
        for (m, x) in t.iter().enumerate() {
            g[m] = b_add(&g[m], &b_mul(x, &Some((0, cn.clone()))));
        }
    }
    while matches!(g.last(), Some(None)) {
        g.pop();
    }
    let dp = profile(d);
    if dp.len() != 4 || dp[3].is_none() {
        return Err("D is not of degree 3 in z".into());
    }
    let mz = g.len().saturating_sub(1) as u32;
    let e = mz.saturating_sub(2);
    let mut r: [Bound; 3] = [None, None, None];
    let (d0, d1, d2, d3) = (&dp[0], &dp[1], &dp[2], &dp[3]);
    // X_n = (A_n, B_n, C_n), n >= 2
    let mut x: [Bound; 3] = [Some((0, Integer::from(1))), None, None];
    for (m, gm) in g.iter().enumerate() {
        let m = m as u32;
        if m < 2 {
            r[m as usize] = b_add(&r[m as usize], &b_mul(gm, &b_pow(d3, e)));
            continue;
        }
        if m > 2 {
            let a = b_add(&b_mul(d3, &x[1]), &b_mul(d2, &x[0]));
            let b = b_add(&b_mul(d3, &x[2]), &b_mul(d1, &x[0]));
            let c = b_mul(d0, &x[0]);
            x = [a, b, c];
        }
        let k = b_mul(gm, &b_pow(d3, e + 2 - m));
        r[2] = b_add(&r[2], &b_mul(&k, &x[0]));
        r[1] = b_add(&r[1], &b_mul(&k, &x[1]));
        r[0] = b_add(&r[0], &b_mul(&k, &x[2]));
    }
    let mut degrees = [0u32; 3];
    let mut bound = Integer::new();
    for i in 0..3 {
        if let Some((dg, n)) = &r[i] {
            degrees[i] = *dg;
            let nf = Integer::from(3u32).pow(dg / 2) * n;
            if nf > bound {
                bound = nf;
            }
        }
    }
    let bits = bound.significant_bits();
    Ok((
        RemainderBounds { lc_exponent: e, degrees, coefficient_bound: bound.to_string(), coefficient_bound_bits: bits },
        bound,
    ))
}

/// How a sphere variable enters: flipping its sign alone (`alone`) or together with z leaves
/// F1, F2, F3^2 unchanged and D up to sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Flip {
    Alone,
    WithZ,
}

fn flip(p: &MPoly, vars: &[usize]) -> MPoly {
    let terms = p.terms().map(|(e, c)| {
        let odd = vars.iter().map(|&v| e[v]).sum::<u32>() % 2 == 1;
        (e.clone(), if odd { Rational::from(-c) } else { c.clone() })
    });
    MPoly::from_terms(p.nvars(), terms)
}
fn same_up_to_sign(a: &MPoly, b: &MPoly) -> Option<i32> {
    if a == b {
        Some(1)
    } else if *a == -b.clone() {
        Some(-1)
    } else {
        None
    }
}

/// The sign symmetry of each sphere variable (1..=3) and the sign of d3 under it.
pub fn symmetries(f: &[MPoly; 3], d: &MPoly) -> Result<Vec<(Flip, i32)>, String> {
    let d3 = d.coeffs_in(0).pop().ok_or("D = 0")?;
    let mut out = Vec::new();
    for k in 1..4 {
        let ok = |vars: &[usize]| {
            flip(&f[0], vars) == f[0]
                && flip(&f[1], vars) == f[1]
                && same_up_to_sign(&flip(&f[2], vars), &f[2]).is_some()
                && same_up_to_sign(&flip(d, vars), d).is_some()
        };
        let kind = if ok(&[k]) {
            Flip::Alone
        } else if ok(&[0, k]) {
            Flip::WithZ
        } else {
            return Err(format!("variable {k}: no sign symmetry of F1, F2, F3^2, D"));
        };
        let eps = same_up_to_sign(&flip(&d3, &[k]), &d3).ok_or("d3 not even or odd")?;
        out.push((kind, eps));
    }
    Ok(out)
}

/// Parity (0 even, 1 odd) of R_i in sphere variable k, from the symmetries.
pub fn parity(sym: &[(Flip, i32)], e: u32, i: usize, k: usize) -> u32 {
    let (kind, eps) = sym[k];
    let s = if eps == -1 && e % 2 == 1 { -1 } else { 1 };
    let sign = match kind {
        Flip::Alone => s,
        Flip::WithZ => s * if i % 2 == 1 { -1 } else { 1 },
    };
    if sign == -1 {
        1
    } else {
        0
    }
}

// ------------------------------------------------------------------------------------------
// Evaluation mod p in the cubic algebra F_p[z]/(D(z, q0)), in Montgomery form.

/// Polynomial in (z, y1, y2, y3) mod p, grouped by power of z.
struct ZPolyMod {
    /// by_z[m] = terms (exponents of y1, y2, y3; Montgomery coefficient)
    by_z: Vec<Vec<([u32; 3], u64)>>,
}

struct Field {
    p: u64,
    mo: Mont,
    one: u64,
}

impl Field {
    fn new(p: u64) -> Field {
        let mo = Mont::new(p);
        Field { p, mo, one: mo.to_mont(1) }
    }
    #[inline]
    fn add(&self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    #[inline]
    fn sub(&self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    #[inline]
    fn mul(&self, a: u64, b: u64) -> u64 {
        self.mo.mul(a, b)
    }
    fn residue(&self, n: &Integer) -> u64 {
        let r = Integer::from(n % self.p);
        let r = if r < 0 { r + self.p } else { r };
        self.mo.to_mont(r.to_u64().unwrap_or(0))
    }
    fn pow(&self, mut a: u64, mut e: u64) -> u64 {
        let mut r = self.one;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }
    fn inv(&self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }
    fn is_square(&self, a: u64) -> bool {
        a == 0 || self.pow(a, (self.p - 1) / 2) == self.one
    }
    /// Square root (Montgomery in and out); a must be a nonzero square.
    fn sqrt(&self, a: u64) -> u64 {
        let plain = self.mo.from_mont(a);
        let r = crate::poly::modp::Zp::new(self.p).sqrt(plain).unwrap_or(0);
        self.mo.to_mont(r)
    }
}

impl ZPolyMod {
    fn new(fl: &Field, p: &MPoly) -> Result<ZPolyMod, String> {
        let deg = p.degree_in(0).unwrap_or(0) as usize;
        let mut by_z = vec![Vec::new(); deg + 1];
        for (e, c) in p.terms() {
            if *c.denom() != 1 {
                return Err("non-integer coefficient".into());
            }
            by_z[e[0] as usize].push(([e[1], e[2], e[3]], fl.residue(c.numer())));
        }
        Ok(ZPolyMod { by_z })
    }
    /// Coefficients in z at the point y (Montgomery), with power tables `pw[k][d] = y_k^d`.
    fn at(&self, fl: &Field, pw: &[Vec<u64>; 3]) -> Vec<u64> {
        self.by_z
            .iter()
            .map(|ts| {
                ts.iter().fold(0u64, |acc, (e, c)| {
                    let t = fl.mul(fl.mul(*c, pw[0][e[0] as usize]), fl.mul(pw[1][e[1] as usize], pw[2][e[2] as usize]));
                    fl.add(acc, t)
                })
            })
            .collect()
    }
}

/// F_p[z]/(z^3 + k2 z^2 + k1 z + k0).
struct Cubic<'a> {
    fl: &'a Field,
    k: [u64; 3],
}

impl Cubic<'_> {
    #[inline]
    fn mul(&self, a: &[u64; 3], b: &[u64; 3]) -> [u64; 3] {
        let fl = self.fl;
        let m = |x: u64, y: u64| x as u128 * y as u128;
        let t0 = fl.mo.redc(m(a[0], b[0]));
        let t1 = fl.mo.redc(m(a[0], b[1]) + m(a[1], b[0]));
        let t2 = fl.mo.redc(m(a[0], b[2]) + m(a[1], b[1]) + m(a[2], b[0]));
        let t3 = fl.mo.redc(m(a[1], b[2]) + m(a[2], b[1]));
        let t4 = fl.mo.redc(m(a[2], b[2]));
        // z^4 = z * z^3 -> subtract t4 * z * (k2 z^2 + k1 z + k0)
        let t3 = fl.sub(t3, fl.mul(t4, self.k[2]));
        let t2 = fl.sub(t2, fl.mul(t4, self.k[1]));
        let t1 = fl.sub(t1, fl.mul(t4, self.k[0]));
        let t2 = fl.sub(t2, fl.mul(t3, self.k[2]));
        let t1 = fl.sub(t1, fl.mul(t3, self.k[1]));
        let t0 = fl.sub(t0, fl.mul(t3, self.k[0]));
        [t0, t1, t2]
    }
    /// A polynomial in z (coefficients low to high) as an element.
    fn from_poly(&self, c: &[u64]) -> [u64; 3] {
        let mut v = [0u64; 3];
        let mut pw = [self.fl.one, 0, 0]; // z^0
        let z = [0, self.fl.one, 0];
        for (i, &ci) in c.iter().enumerate() {
            if i > 0 {
                pw = self.mul(&pw, &z);
            }
            for j in 0..3 {
                v[j] = self.fl.add(v[j], self.fl.mul(ci, pw[j]));
            }
        }
        v
    }
}

/// P(a, b, C) mod p as nested Horner data: for each k (power of C) and j (power of b) the
/// coefficients in a, low to high.
struct Horner {
    by_c: Vec<Vec<Vec<u64>>>,
}

impl Horner {
    fn new(fl: &Field, p: &MPoly) -> Horner {
        let dc = p.degree_in(2).unwrap_or(0) as usize;
        let db = p.degree_in(1).unwrap_or(0) as usize;
        let da = p.degree_in(0).unwrap_or(0) as usize;
        let mut by_c = vec![vec![vec![0u64; da + 1]; db + 1]; dc + 1];
        for (e, c) in p.terms() {
            by_c[e[2] as usize][e[1] as usize][e[0] as usize] = fl.residue(c.numer());
        }
        // trim
        for bj in by_c.iter_mut() {
            for ai in bj.iter_mut() {
                while ai.len() > 1 && ai.last() == Some(&0) {
                    ai.pop();
                }
            }
        }
        Horner { by_c }
    }
    fn eval(&self, k: &Cubic, a: &[u64; 3], b: &[u64; 3], cc: &[u64; 3]) -> [u64; 3] {
        let fl = k.fl;
        let horner = |coeffs: &[u64], x: &[u64; 3]| -> [u64; 3] {
            let mut acc = [0u64; 3];
            for (i, &c) in coeffs.iter().enumerate().rev() {
                if i + 1 < coeffs.len() {
                    acc = k.mul(&acc, x);
                }
                acc[0] = fl.add(acc[0], c);
            }
            acc
        };
        let mut out = [0u64; 3];
        for (kk, bj) in self.by_c.iter().enumerate().rev() {
            if kk + 1 < self.by_c.len() {
                out = k.mul(&out, cc);
            }
            let mut inner = [0u64; 3];
            for (jj, ai) in bj.iter().enumerate().rev() {
                if jj + 1 < bj.len() {
                    inner = k.mul(&inner, b);
                }
                let h = horner(ai, a);
                for t in 0..3 {
                    inner[t] = fl.add(inner[t], h[t]);
                }
            }
            for t in 0..3 {
                out[t] = fl.add(out[t], inner[t]);
            }
        }
        out
    }
}

/// The grid check mod one prime: `Ok(points)` when g = 0 in the cubic algebra at every grid
/// point; `Err` at the first failure.
/// `x1` is the elimination variable (1..=3), `yv`, `wv` the other two.
pub fn grid_check_mod_p(
    p: u64,
    p_abc: &MPoly,
    f: &[MPoly; 3],
    d: &MPoly,
    x1: usize,
    yv: usize,
    wv: usize,
    delta: u32,
) -> Result<usize, String> {
    let fl = Field::new(p);
    let fm: Vec<ZPolyMod> = f.iter().map(|q| ZPolyMod::new(&fl, q)).collect::<Result<_, _>>()?;
    let dm = ZPolyMod::new(&fl, d)?;
    let h = Horner::new(&fl, p_abc);
    let maxdeg = 12usize.max(f.iter().chain([d]).map(|q| q.degree().unwrap_or(0) as usize).max().unwrap_or(0));
    let mut points = 0usize;
    let mut yy = 1u64; // rows y = 2, 3, ...: y = 1 would give the empty row 1 - y^2 - w^2 = -w^2 (p = 3 mod 4)
    for row in 0..=delta {
        yy += 1;
        let y = fl.mo.to_mont(yy);
        let ysq = fl.mul(y, y);
        let need = (delta - row + 1) as usize;
        let mut found = 0usize;
        let mut ww = 0u64;
        while found < need {
            ww += 1;
            if ww > 100_000 {
                return Err("grid: not enough points in a row".into());
            }
            let w = fl.mo.to_mont(ww);
            let rho = fl.sub(fl.sub(fl.one, ysq), fl.mul(w, w));
            if rho == 0 || !fl.is_square(rho) {
                continue;
            }
            let x = fl.sqrt(rho);
            let mut q = [0u64; 3];
            q[x1 - 1] = x;
            q[yv - 1] = y;
            q[wv - 1] = w;
            let pw: [Vec<u64>; 3] = std::array::from_fn(|k| {
                let mut t = vec![fl.one; maxdeg + 1];
                for dd in 1..=maxdeg {
                    t[dd] = fl.mul(t[dd - 1], q[k]);
                }
                t
            });
            let dc = dm.at(&fl, &pw);
            if dc.len() != 4 || dc[3] == 0 {
                continue;
            }
            let inv = fl.inv(dc[3]);
            let cubic = Cubic { fl: &fl, k: [fl.mul(dc[0], inv), fl.mul(dc[1], inv), fl.mul(dc[2], inv)] };
            let fv: Vec<[u64; 3]> = fm.iter().map(|q| cubic.from_poly(&q.at(&fl, &pw))).collect();
            let cc = cubic.mul(&fv[2], &fv[2]);
            let v = h.eval(&cubic, &fv[0], &fv[1], &cc);
            if v != [0, 0, 0] {
                return Err(format!("mod {p}: the factor does not vanish at the grid point (row {row}, y = {yy}, w = {ww})"));
            }
            found += 1;
            points += 1;
        }
    }
    Ok(points)
}

/// The primes used: the largest primes below 2^62, descending, until the product exceeds `bound`.
pub fn primes_exceeding(bound: &Integer) -> Vec<u64> {
    let mut out = Vec::new();
    let mut prod = Integer::from(1);
    let mut c = (1u64 << 62) - 1;
    while prod <= *bound {
        if is_prime_u64(c) {
            out.push(c);
            prod *= c;
        }
        c -= 2;
    }
    out
}


/// Proves d3^e f_abc(F) in (N, D) for the factor `f_u` (in u1, u2, u3); `names` are the
/// unknowns' names.
pub fn prove_dominant(sys: &DkpSystem, f_u: &MPoly, index: usize, names: &[&str; 4]) -> Result<DominantProof, String> {
    let p_abc = u_to_abc(f_u).ok_or("factor is not even in c")?;
    let d = &sys.jac_det;
    let (bounds, b) = remainder_bounds(&p_abc, &sys.f, d)?;
    let sym = symmetries(&sys.f, d)?;
    let e = bounds.lc_exponent;
    // elimination variable: prefer one in which R_1 is odd (the same grid then serves all i)
    let x1 = 1;
    let (yv, wv) = (2, 3);
    let mut delta = 0u32;
    for i in 0..3 {
        let par: u32 = (1..4).map(|k| parity(&sym, e, i, k - 1)).sum();
        let di = bounds.degrees[i].saturating_sub(par) / 2;
        delta = delta.max(di);
    }
    let primes = primes_exceeding(&b);
    // One independent grid per prime: in parallel.
    use rayon::prelude::*;
    let counts: Vec<usize> =
        primes.par_iter().map(|&p| grid_check_mod_p(p, &p_abc, &sys.f, d, x1, yv, wv, delta)).collect::<Result<_, _>>()?;
    let pts = counts.first().copied().unwrap_or(0);
    let symmetries = sym
        .iter()
        .enumerate()
        .map(|(k, (kind, eps))| {
            let n = names[k + 1];
            match kind {
                Flip::Alone => format!("{n} -> -{n}: F1, F2, F3^2 invariant, D -> +-D, d3 -> {}d3", if *eps < 0 { "-" } else { "" }),
                Flip::WithZ => format!("(z, {n}) -> (-z, -{n}): F1, F2, F3^2 invariant, D -> +-D, d3 -> {}d3", if *eps < 0 { "-" } else { "" }),
            }
        })
        .collect();
    Ok(DominantProof {
        factor: index,
        statement: format!(
            "d3^{e} * f(F1, F2 + sqrt3 F3, F2 - sqrt3 F3) lies in the ideal (N, D) of Q[{}], d3 = lc_z(D); hence f(F) = 0 on every component of V that is not vertical",
            names.join(", ")
        ),
        elimination_variable: names[x1].to_string(),
        symmetries,
        bounds,
        grid_degree: delta,
        grid_points_per_prime: pts,
        primes,
        ok: true,
    })
}

// ------------------------------------------------------------------------------------------
// Vertical components.



/// Divides by var as long as the polynomial vanishes at var = 0.
fn strip_var(mut p: MPoly, var: usize) -> MPoly {
    while !p.is_zero() && p.eval_var(var, &Rational::new()).is_zero() {
        let terms: Vec<_> = p
            .terms()
            .map(|(e, c)| {
                let mut f = e.clone();
                f[var] -= 1;
                (f, c.clone())
            })
            .collect();
        p = MPoly::from_terms(p.nvars(), terms);
    }
    p
}

/// The sphere cap {y_k = 0}: N there, monic in the first other sphere variable.
fn cap(n: &MPoly, k: usize) -> (MPoly, usize) {
    let j = (1..4).find(|&j| j != k).unwrap_or(1);
    (n.eval_var(k, &Rational::new()), j)
}

/// Whether D vanishes on (sphere cap {y_k = 0}) x C.
pub fn is_vertical_plane(sys: &DkpSystem, k: usize) -> bool {
    let (nk, j) = cap(&sys.n, k);
    sys.jac_det.eval_var(k, &Rational::new()).rem_monic(&nk, j).is_zero()
}

/// Whether g = f_abc(F1, F2, F3^2) vanishes on (cap {y_k = 0}) x C, exactly.
pub fn vanishes_on_plane(sys: &DkpSystem, f_u: &MPoly, k: usize) -> Result<bool, String> {
    let p_abc = u_to_abc(f_u).ok_or("factor is not even in c")?;
    let (nk, j) = cap(&sys.n, k);
    let red = |p: &MPoly| p.eval_var(k, &Rational::new()).rem_monic(&nk, j);
    let f1 = red(&sys.f[0]);
    let f2 = red(&sys.f[1]);
    let f3 = red(&sys.f[2]);
    let cc = (&f3 * &f3).rem_monic(&nk, j);
    // Horner in C, b, a with reduction after each product.
    let by = |p: &MPoly, v: usize| p.coeffs_in(v);
    let mut acc = MPoly::zero(4);
    for ck in by(&p_abc, 2).iter().rev() {
        acc = (&acc * &cc).rem_monic(&nk, j);
        let mut inner = MPoly::zero(4);
        for bj in by(ck, 1).iter().rev() {
            inner = (&inner * &f2).rem_monic(&nk, j);
            let mut ai = MPoly::zero(4);
            for c in by(bj, 0).iter().rev() {
                ai = (&ai * &f1).rem_monic(&nk, j);
                ai = &ai + &MPoly::constant(4, c.as_constant().unwrap_or_default());
            }
            inner = &inner + &ai;
        }
        acc = &acc + &inner;
    }
    Ok(acc.is_zero())
}

/// gcd over Q of Res_x1(N, NF(d_j) / planes), j = 0..3; constant means no curve other than the
/// planes' circles carries a vertical component.
pub fn other_curves_gcd(sys: &DkpSystem, planes: &[usize], x1: usize) -> MPoly {
    let others: Vec<usize> = (1..4).filter(|&k| k != x1).collect();
    let mut rho = MPoly::one(4);
    for &k in &others {
        rho = &rho - &(&MPoly::var(4, k) * &MPoly::var(4, k));
    }
    let mut g = MPoly::zero(4);
    for dj in sys.jac_det.coeffs_in(0) {
        let mut c = dj.rem_monic(&sys.n, x1);
        for &t in planes {
            c = strip_var(c, t);
        }
        if c.is_zero() {
            continue;
        }
        let cs = c.coeffs_in(x1);
        let alpha = cs.first().cloned().unwrap_or_else(|| MPoly::zero(4));
        let beta = cs.get(1).cloned().unwrap_or_else(|| MPoly::zero(4));
        let r = &(&alpha * &alpha) - &(&rho * &(&beta * &beta));
        g = if g.is_zero() { r } else { g.gcd(&r) };
    }
    g
}

pub fn prove_vertical(sys: &DkpSystem, factors: &[MPoly], names: &[&str; 4]) -> Result<VerticalProof, String> {
    let planes: Vec<usize> = (1..4).filter(|&k| is_vertical_plane(sys, k)).collect();
    let x1 = (1..4).find(|k| !planes.contains(k)).ok_or("every sphere variable is a vertical plane")?;
    let g = other_curves_gcd(sys, &planes, x1);
    if g.is_zero() || !g.is_constant() {
        return Err(format!("the d_j may share a curve outside the planes: gcd of resultants {}", g.to_string_with(names)));
    }
    let mut out = Vec::new();
    for &k in &planes {
        let mut found = None;
        for (i, f) in factors.iter().enumerate().rev() {
            if vanishes_on_plane(sys, f, k)? {
                found = Some(i);
                break;
            }
        }
        let i = found.ok_or_else(|| format!("no factor vanishes on the vertical component over {} = 0", names[k]))?;
        out.push(PlaneProof { variable: names[k].to_string(), factor: i });
    }
    let plist: Vec<String> = planes.iter().map(|&k| format!("{} = 0", names[k])).collect();
    Ok(VerticalProof {
        elimination_variable: names[x1].to_string(),
        statement: format!(
            "the d_j (coefficients of D in z) vanish together on the sphere exactly along the circles {{{}}} and finitely many points: after dividing NF(d_j) by the plane variables, gcd_j Res_{}(N, d_j) is a nonzero constant; on each plane component the listed factor vanishes exactly",
            plist.join(", "),
            names[x1]
        ),
        planes: out,
        ok: true,
    })
}

// ------------------------------------------------------------------------------------------
// Surfaces: rank witnesses.

/// Univariate polynomials over Q (low to high).
type UQ = Vec<Rational>;

fn uq_mul(a: &UQ, b: &UQ) -> UQ {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Rational::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += Rational::from(x * y);
        }
    }
    out
}
fn uq_add(a: &UQ, b: &UQ, sign: i32) -> UQ {
    let n = a.len().max(b.len());
    (0..n)
        .map(|i| {
            let x = a.get(i).cloned().unwrap_or_default();
            let y = b.get(i).cloned().unwrap_or_default();
            if sign > 0 {
                x + y
            } else {
                x - y
            }
        })
        .collect()
}
fn uq_rem(a: &UQ, m: &UQ) -> UQ {
    let mut r = a.clone();
    let n = m.len() - 1;
    let lc = m[n].clone();
    while r.len() > n {
        let top = r.pop().unwrap_or_default();
        if top == 0 {
            continue;
        }
        let q = Rational::from(&top / &lc);
        let shift = r.len() - n;
        for i in 0..n {
            r[shift + i] -= Rational::from(&q * &m[i]);
        }
    }
    r
}
fn uq_det(m: &[Vec<UQ>]) -> UQ {
    let n = m.len();
    if n == 1 {
        return m[0][0].clone();
    }
    let mut acc: UQ = Vec::new();
    for c in 0..n {
        let minor: Vec<Vec<UQ>> = m[1..].iter().map(|row| row.iter().enumerate().filter(|(j, _)| *j != c).map(|(_, v)| v.clone()).collect()).collect();
        let t = uq_mul(&m[0][c], &uq_det(&minor));
        acc = uq_add(&acc, &t, if c % 2 == 0 { 1 } else { -1 });
    }
    acc
}
/// p(z, q0) as a polynomial in z.
fn in_z(p: &MPoly, q0: &[Rational; 3]) -> UQ {
    let mut out: UQ = vec![Rational::new(); p.degree_in(0).unwrap_or(0) as usize + 1];
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for k in 0..3 {
            if e[k + 1] > 0 {
                t *= Rational::from(q0[k].clone().pow(e[k + 1]));
            }
        }
        out[e[0] as usize] += t;
    }
    out
}


fn grads(sys: &DkpSystem) -> Vec<Vec<MPoly>> {
    let polys = [sys.n.clone(), sys.jac_det.clone(), sys.f[0].clone(), sys.f[1].clone(), sys.f[2].clone()];
    polys.iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect()
}

/// Dominant witness above the stereographic point (s, t); the minor reduced mod D(z, q0).
pub fn dominant_witness(sys: &DkpSystem, factor: usize) -> Option<SurfaceWitness> {
    let gr = grads(sys);
    let d3 = sys.jac_det.coeffs_in(0).pop()?;
    for k in 1..40i64 {
        let s = Rational::from((k % 7 - 3, 1 + k % 5));
        let t = Rational::from((k % 11 - 5, 2 + k % 3));
        let den = Rational::from(1) + Rational::from(&s * &s) + Rational::from(&t * &t);
        let q0 = [
            Rational::from(2 * s.clone()) / &den,
            Rational::from(2 * t.clone()) / &den,
            (Rational::from(1) - Rational::from(&s * &s) - Rational::from(&t * &t)) / &den,
        ];
        let pt = [Rational::new(), q0[0].clone(), q0[1].clone(), q0[2].clone()];
        if d3.eval(&pt) == 0 {
            continue;
        }
        let d0 = in_z(&sys.jac_det, &q0);
        for rows in [[2usize, 3usize], [2, 4], [3, 4]] {
            let m: Vec<Vec<UQ>> = [0usize, 1, rows[0], rows[1]].iter().map(|&r| gr[r].iter().map(|p| in_z(p, &q0)).collect()).collect();
            let mut det = uq_rem(&uq_det(&m), &d0);
            while det.last().map(|c| *c == 0).unwrap_or(false) {
                det.pop();
            }
            if !det.is_empty() {
                return Some(SurfaceWitness {
                    factor,
                    kind: "dominant".into(),
                    q0: q0.clone().map(|c| c.to_string()),
                    z0: None,
                    minor_rows: [rows[0] - 2, rows[1] - 2],
                });
            }
        }
    }
    None
}

/// Witness on the plane component {y_k = 0}: q0 = (3/5, 4/5) in the other two variables.
pub fn plane_witness(sys: &DkpSystem, factor: usize, k: usize) -> Option<SurfaceWitness> {
    let gr = grads(sys);
    let others: Vec<usize> = (1..4).filter(|&j| j != k).collect();
    let mut q0 = [Rational::new(), Rational::new(), Rational::new()];
    q0[others[0] - 1] = Rational::from((3, 5));
    q0[others[1] - 1] = Rational::from((4, 5));
    for z in 1..20i64 {
        let pt = [Rational::from(z), q0[0].clone(), q0[1].clone(), q0[2].clone()];
        if sys.jac_det.eval(&pt) != 0 || sys.n.eval(&pt) != 0 {
            return None;
        }
        for rows in [[2usize, 3usize], [2, 4], [3, 4]] {
            let m: Vec<Vec<UQ>> = [0usize, 1, rows[0], rows[1]].iter().map(|&r| gr[r].iter().map(|p| vec![p.eval(&pt)]).collect()).collect();
            let det = uq_det(&m);
            if det.iter().any(|c| *c != 0) {
                return Some(SurfaceWitness {
                    factor,
                    kind: "plane".into(),
                    q0: q0.clone().map(|c| c.to_string()),
                    z0: Some(z.to_string()),
                    minor_rows: [rows[0] - 2, rows[1] - 2],
                });
            }
        }
    }
    None
}
