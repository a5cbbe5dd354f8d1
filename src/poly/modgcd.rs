//! Modular gcd of multivariate integer polynomials (Brown 1971, dense evaluation/interpolation),
//! exact trial division by Kronecker substitution modulo primes, and square-free parts and
//! square-free decompositions built on them.
//!
//! Why here: `gcd.rs` (recursive subresultant PRS) is exact but its coefficients swell with the
//! degrees in the other variables; the OM1 projection (a bivariate discriminant of degree 108,
//! 5436 terms) did not finish its square-free part in 20 minutes. No well-kept Rust crate does
//! multivariate gcd over Z[x1..xn] on `rug` integers (the Rust computer-algebra crates are
//! univariate, floating-point or over finite fields only), so it is written here, on 62-bit
//! primes with `u128` products.
//!
//! **Algorithm** (`gcd_modular`). Contents first: a variable occurring in only one input is
//! removed by a content, then the main variable x (lowest degree) is chosen and the contents in
//! x split off (gcds in fewer variables, recursively). For the primitive parts A, B, with
//! gamma = gcd(lc_x A, lc_x B) (integer content included, so lc_x G | gamma for the true gcd G),
//! images modulo primes p not dividing lc_x A, lc_x B are computed by evaluating the other
//! variables one at a time at points where the leading coefficients do not vanish, down to
//! univariate gcds in F_p[x], each scaled to leading coefficient gamma(point); images of
//! minimal x-degree are kept (a lower degree discards the earlier ones), Newton-interpolated
//! variable by variable up to the degree bound deg_y gamma + min(deg_y A, deg_y B), and combined
//! over primes by the CRT until the image stops changing.
//!
//! **Exactness, not probability.** The candidate H = pp_x(CRT result) is accepted only if
//! (1) H divides A and B exactly over Z (`divide_exact_modular`, a proof, see there), and
//! (2) deg_x H = d, where d is the degree of a univariate image gcd(A(p, y = alpha), B(...))
//!     at a point where lc_x A and lc_x B do not vanish mod p.
//! The true gcd G specializes there to a divisor of that image of the same x-degree (lc_x G
//! divides lc_x A), so deg_x G <= d = deg_x H; H | G by (1), so G = H * Q with Q free of x, and
//! Q divides the x-primitive A: Q = +-1. Unlucky primes or points can only make the candidate
//! fail (1); then more primes are taken, then a restart, and after that the subresultant gcd of
//! `gcd.rs` is the fallback. The result is never probabilistic.
//!
//! `squarefree_part_modular` is p / gcd(p, dp/dx) on the x-primitive part times the square-free
//! part of the content (fewer variables); `squarefree_decomposition_modular` is Yun's algorithm
//! on the same split. Both are tested against `gcd.rs` (tests/poly_modgcd.rs).

use super::mpoly::{MPoly, Monomial};
use rug::{Integer, Rational};
use std::collections::BTreeMap;

// F_p for primes below 2^62: `crate::poly::primes::Fp` (re-exported here for `poly::modres`).
pub use super::primes::Fp;
use super::primes::PrimeStream;


// ------------------------------------------------------------------------------------------
// Sparse polynomials over F_p (exponent vectors of the full ring)
// ------------------------------------------------------------------------------------------

/// A sparse polynomial over F_p (exponent vectors of the full ring, no zero stored).
pub type Pp = BTreeMap<Monomial, u64>;

/// Integer coefficients (the numerators: callers pass primitive polynomials) modulo p.
pub fn reduce(a: &MPoly, f: Fp) -> Pp {
    let mut out = Pp::new();
    for (e, c) in a.terms() {
        let r = f.of(c.numer());
        if r != 0 {
            out.insert(e.clone(), r);
        }
    }
    out
}

pub fn deg_in(a: &Pp, v: usize) -> Option<u32> {
    a.keys().map(|e| e[v]).max()
}

/// Fixes variable v to alpha (the exponent becomes 0).
pub fn eval_var(a: &Pp, v: usize, alpha: u64, f: Fp) -> Pp {
    let d = deg_in(a, v).unwrap_or(0) as usize;
    let mut pw = vec![1u64; d + 1];
    for k in 1..=d {
        pw[k] = f.mul(pw[k - 1], alpha);
    }
    let mut out = Pp::new();
    for (e, &c) in a {
        let k = e[v] as usize;
        let mut g = e.clone();
        g[v] = 0;
        let t = f.mul(c, pw[k]);
        let slot = out.entry(g).or_insert(0);
        *slot = f.add(*slot, t);
    }
    out.retain(|_, c| *c != 0);
    out
}

/// Coefficient of the highest power of x (x-exponent set to 0).
fn lc_in(a: &Pp, x: usize) -> Pp {
    let d = match deg_in(a, x) {
        Some(d) => d,
        None => return Pp::new(),
    };
    a.iter()
        .filter(|(e, _)| e[x] == d)
        .map(|(e, &c)| {
            let mut g = e.clone();
            g[x] = 0;
            (g, c)
        })
        .collect()
}

fn to_dense_x(a: &Pp, x: usize) -> Vec<u64> {
    let d = deg_in(a, x).map_or(0, |d| d as usize + 1);
    let mut v = vec![0u64; d];
    for (e, &c) in a {
        v[e[x] as usize] = c;
    }
    v
}

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

/// Monic gcd in F_p[x] of two nonzero dense polynomials.
fn upoly_gcd(mut a: Vec<u64>, mut b: Vec<u64>, f: Fp) -> Vec<u64> {
    trim(&mut a);
    trim(&mut b);
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    while !b.is_empty() {
        let n = b.len() - 1;
        let binv = f.inv(b[n]);
        while a.len() > n {
            let top = a.len() - 1;
            let q = f.mul(a[top], binv);
            if q != 0 {
                let shift = top - n;
                for (j, &bj) in b.iter().enumerate() {
                    a[j + shift] = f.sub(a[j + shift], f.mul(q, bj));
                }
            }
            a.pop();
            trim(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    let li = f.inv(*a.last().expect("nonzero inputs"));
    a.iter().map(|&c| f.mul(c, li)).collect()
}

/// Image of the gcd in F_p[x, ys] scaled to lc_x = gamma, and its x-degree (the degree of the
/// univariate image gcds it was interpolated from). `None` when no usable points were found.
fn brown_p(a: &Pp, b: &Pp, gamma: &Pp, x: usize, ys: &[usize], f: Fp) -> Option<(Pp, u32)> {
    let Some((&y, rest)) = ys.split_last() else {
        let g = upoly_gcd(to_dense_x(a, x), to_dense_x(b, x), f);
        let gc = gamma.values().next().copied().unwrap_or(0);
        let n = a.keys().next().map_or(0, |e| e.len());
        let mut h = Pp::new();
        for (k, &c) in g.iter().enumerate() {
            let c = f.mul(c, gc);
            if c != 0 {
                let mut e = vec![0u32; n];
                e[x] = k as u32;
                h.insert(e, c);
            }
        }
        return Some((h, (g.len() - 1) as u32));
    };
    let bound = deg_in(gamma, y).unwrap_or(0) as usize + deg_in(a, y).unwrap_or(0).min(deg_in(b, y).unwrap_or(0)) as usize;
    let (lca, lcb) = (lc_in(a, x), lc_in(b, x));
    let mut pts: Vec<u64> = Vec::new();
    let mut imgs: Vec<Pp> = Vec::new();
    let mut dcur = u32::MAX;
    let mut alpha = 0u64;
    let max_tries = 4 * (bound + 1) + 64;
    let mut tries = 0;
    while pts.len() < bound + 1 {
        tries += 1;
        if tries > max_tries {
            return None;
        }
        // deterministic points spread over F_p (small points hit structure more often)
        alpha = f.add(alpha, 0x9E37_79B9_7F4A_7C15 % f.p);
        if eval_var(&lca, y, alpha, f).is_empty() || eval_var(&lcb, y, alpha, f).is_empty() {
            continue;
        }
        let Some((h, d)) = brown_p(&eval_var(a, y, alpha, f), &eval_var(b, y, alpha, f), &eval_var(gamma, y, alpha, f), x, rest, f)
        else {
            continue;
        };
        if d == 0 {
            // a constant image gcd at a good point: the gcd has x-degree 0 (scaled: gamma)
            return Some((gamma.clone(), 0));
        }
        if d < dcur {
            pts.clear();
            imgs.clear();
            dcur = d;
        } else if d > dcur {
            continue;
        }
        pts.push(alpha);
        imgs.push(h);
    }
    Some((interpolate(&pts, &imgs, y, f), dcur))
}

/// The inverses of pts[i] - pts[i - j] (row j = 1..k-1, entry i - j) used by Newton's divided
/// differences, by batch inversion (one field inversion in all).
pub fn newton_inverses(pts: &[u64], f: Fp) -> Vec<Vec<u64>> {
    let k = pts.len();
    let mut diffs: Vec<u64> = Vec::with_capacity(k * k / 2);
    for j in 1..k {
        diffs.extend((j..k).map(|i| f.sub(pts[i], pts[i - j])));
    }
    // prefix products, one inversion, then back
    let mut pre = Vec::with_capacity(diffs.len());
    let mut acc = 1u64;
    for &d in &diffs {
        pre.push(acc);
        acc = f.mul(acc, d);
    }
    let mut inv = if diffs.is_empty() { 1 } else { f.inv(acc) };
    let mut invs_flat = vec![0u64; diffs.len()];
    for t in (0..diffs.len()).rev() {
        invs_flat[t] = f.mul(inv, pre[t]);
        inv = f.mul(inv, diffs[t]);
    }
    let mut out = vec![Vec::new()];
    let mut at = 0;
    for j in 1..k {
        out.push(invs_flat[at..at + (k - j)].to_vec());
        at += k - j;
    }
    out
}

/// Newton interpolation in variable y: the polynomial of y-degree < pts.len() whose value at
/// y = pts[i] is imgs[i] (all free of y).
pub fn interpolate(pts: &[u64], imgs: &[Pp], y: usize, f: Fp) -> Pp {
    interpolate_with(pts, &newton_inverses(pts, f), imgs, y, f)
}

/// [`interpolate`] with the table of [`newton_inverses`] (reused when the points repeat).
pub fn interpolate_with(pts: &[u64], invs: &[Vec<u64>], imgs: &[Pp], y: usize, f: Fp) -> Pp {
    let k = pts.len();
    let mut monos: Vec<&Monomial> = imgs.iter().flat_map(|m| m.keys()).collect();
    monos.sort();
    monos.dedup();
    let mut out = Pp::new();
    let mut v = vec![0u64; k];
    let mut poly = vec![0u64; k];
    for m in monos {
        for (i, img) in imgs.iter().enumerate() {
            v[i] = img.get(m).copied().unwrap_or(0);
        }
        for j in 1..k {
            for i in (j..k).rev() {
                v[i] = f.mul(f.sub(v[i], v[i - 1]), invs[j][i - j]);
            }
        }
        // Newton form to monomial basis: poly = v[k-1]; poly = poly * (y - pts[i]) + v[i]
        poly.iter_mut().for_each(|c| *c = 0);
        poly[0] = v[k - 1];
        let mut len = 1;
        for i in (0..k - 1).rev() {
            // multiply by (y - pts[i])
            for t in (0..=len).rev() {
                let hi = if t >= 1 { poly[t - 1] } else { 0 };
                let lo = if t < len { f.mul(poly[t], pts[i]) } else { 0 };
                poly[t] = f.sub(hi, lo);
            }
            len += 1;
            poly[0] = f.add(poly[0], v[i]);
        }
        for (t, &c) in poly.iter().enumerate().take(len) {
            if c != 0 {
                let mut e = m.clone();
                e[y] = t as u32;
                out.insert(e, c);
            }
        }
    }
    out
}

// ------------------------------------------------------------------------------------------
// Chinese remaindering of sparse images
// ------------------------------------------------------------------------------------------

struct Crt {
    /// Symmetric residues modulo `m` (in (-m/2, m/2]): a fixed integer of absolute value below
    /// m/2 stops changing, which is the stability test.
    coeffs: BTreeMap<Monomial, Integer>,
    m: Integer,
}

impl Crt {
    fn new(img: &Pp, f: Fp) -> Crt {
        let half = f.p / 2;
        let sym = |c: u64| if c > half { Integer::from(c) - f.p } else { Integer::from(c) };
        Crt { coeffs: img.iter().map(|(e, &c)| (e.clone(), sym(c))).collect(), m: Integer::from(f.p) }
    }
    /// Adds an image modulo p; returns true when no coefficient changed (stable).
    fn add(&mut self, img: &Pp, f: Fp) -> bool {
        let minv = f.inv(f.of(&self.m));
        let mut stable = true;
        let mut keys: Vec<Monomial> = self.coeffs.keys().cloned().collect();
        keys.extend(img.keys().filter(|e| !self.coeffs.contains_key(*e)).cloned());
        let m_new = Integer::from(&self.m * f.p);
        let half = Integer::from(&m_new >> 1);
        for e in keys {
            let r1 = self.coeffs.entry(e.clone()).or_default();
            let r2 = img.get(&e).copied().unwrap_or(0);
            let t = f.mul(f.sub(r2, f.of(r1)), minv);
            if t != 0 {
                stable = false;
                *r1 += Integer::from(&self.m * t);
                if *r1 > half {
                    *r1 -= &m_new;
                }
            }
        }
        self.m = m_new;
        self.coeffs.retain(|_, c| *c != 0);
        stable
    }
    fn symmetric(&self, nvars: usize) -> MPoly {
        MPoly::from_terms(nvars, self.coeffs.iter().map(|(e, c)| (e.clone(), Rational::from(c.clone()))))
    }
}

// ------------------------------------------------------------------------------------------
// Exact division (Kronecker substitution, modular, with a proof of the identity over Z)
// ------------------------------------------------------------------------------------------

/// Largest Kronecker length for the modular division; above it `MPoly::div_exact` is used.
const KRONECKER_MAX: u128 = 4_000_000;

/// `Some(a / h)` when h divides a exactly, `None` otherwise; h should have integer coefficients
/// (other inputs go to `MPoly::div_exact`).
///
/// Proof of a `Some`: with strides from the degrees d_i of a, K(x_i) = X^(s_i) maps a and h to
/// Z[X]; T = K(a) / K(h) is computed modulo primes not dividing lc K(h) (a nonzero remainder
/// modulo such a prime proves h does not divide a) and combined by the CRT until the modulus M
/// exceeds ||K(h)||_1 ||T||_oo + ||K(a)||_oo: then K(h) T - K(a), which vanishes modulo M and has
/// smaller coefficients, is zero. Q = K^-1(T) (mixed radix) with deg_i h + deg_i Q <= d_i for
/// every i makes h Q a polynomial on which K is injective, so h Q = a. If h divides a, its
/// quotient passes every step (the division in Z[X] is unique), so `None` is never wrong either.
pub fn divide_exact_modular(a: &MPoly, h: &MPoly) -> Option<MPoly> {
    assert_eq!(a.nvars(), h.nvars(), "divide_exact_modular: nvars differ");
    let n = a.nvars();
    if h.is_zero() {
        return None;
    }
    if a.is_zero() {
        return Some(MPoly::zero(n));
    }
    if !a.has_integer_coeffs() || !h.has_integer_coeffs() || h.num_terms() == 1 || h.content() != 1 {
        return a.div_exact(h);
    }
    let da: Vec<u32> = (0..n).map(|i| a.degree_in(i).unwrap_or(0)).collect();
    let dh: Vec<u32> = (0..n).map(|i| h.degree_in(i).unwrap_or(0)).collect();
    if (0..n).any(|i| dh[i] > da[i]) {
        return None;
    }
    let mut strides = vec![0u64; n];
    let mut len: u128 = 1;
    for i in (0..n).rev() {
        strides[i] = len as u64;
        len *= da[i] as u128 + 1;
    }
    if len > KRONECKER_MAX {
        return a.div_exact(h);
    }
    let len = len as usize;
    let kidx = |e: &Monomial| e.iter().zip(&strides).map(|(&k, &s)| k as u64 * s).sum::<u64>() as usize;
    let ka: Vec<(usize, &Integer)> = a.terms().map(|(e, c)| (kidx(e), c.numer())).collect();
    let kh: Vec<(usize, &Integer)> = h.terms().map(|(e, c)| (kidx(e), c.numer())).collect();
    let th = kh.iter().map(|t| t.0).max().unwrap_or(0);
    let lch = kh.iter().find(|t| t.0 == th).map(|t| t.1.clone()).unwrap_or_default();
    let h1: Integer = kh.iter().map(|t| Integer::from(t.1.abs_ref())).sum();
    let ainf: Integer = ka.iter().map(|t| Integer::from(t.1.abs_ref())).max().unwrap_or_default();
    let qlen = len - th;
    let mut primes = PrimeStream::new();
    let mut crt: Option<(Vec<Integer>, Integer)> = None;
    for _ in 0..4000 {
        let p = primes.next_prime();
        let f = Fp::new(p);
        if f.of(&lch) == 0 {
            continue;
        }
        let mut r = vec![0u64; len];
        for &(i, c) in &ka {
            r[i] = f.of(c);
        }
        let hp: Vec<(usize, u64)> = kh.iter().map(|&(i, c)| (i, f.of(c))).filter(|t| t.1 != 0).collect();
        let linv = f.inv(f.of(&lch));
        let mut q = vec![0u64; qlen];
        for top in (th..len).rev() {
            let c = r[top];
            if c == 0 {
                continue;
            }
            let t = f.mul(c, linv);
            q[top - th] = t;
            for &(j, hc) in &hp {
                let k = top - th + j;
                r[k] = f.sub(r[k], f.mul(t, hc));
            }
        }
        if r[..th].iter().any(|&c| c != 0) {
            return None;
        }
        let (vals, m) = match crt.take() {
            None => (q.iter().map(|&c| Integer::from(c)).collect::<Vec<_>>(), Integer::from(p)),
            Some((mut vals, m)) => {
                let minv = f.inv(f.of(&m));
                for (v, &c) in vals.iter_mut().zip(&q) {
                    let t = f.mul(f.sub(c, f.of(v)), minv);
                    if t != 0 {
                        *v += Integer::from(&m * t);
                    }
                }
                (vals, m * p)
            }
        };
        // symmetric residues and the bound
        let half = Integer::from(&m >> 1);
        let sym: Vec<Integer> = vals.iter().map(|v| if *v > half { Integer::from(v - &m) } else { v.clone() }).collect();
        let tinf = sym.iter().map(|v| Integer::from(v.abs_ref())).max().unwrap_or_default();
        if Integer::from(&h1 * &tinf) + &ainf < m {
            // back to exponent vectors (mixed radix), degree check
            let mut out = MPoly::zero(n);
            for (i, c) in sym.into_iter().enumerate() {
                if c == 0 {
                    continue;
                }
                let mut e = vec![0u32; n];
                let mut rem = i as u64;
                for v in 0..n {
                    e[v] = (rem / strides[v]) as u32;
                    rem %= strides[v];
                }
                if (0..n).any(|v| e[v] + dh[v] > da[v]) {
                    return None;
                }
                out.add_term(e, Rational::from(c));
            }
            return Some(out);
        }
        crt = Some((vals, m));
    }
    a.div_exact(h)
}

// ------------------------------------------------------------------------------------------
// gcd
// ------------------------------------------------------------------------------------------

fn divide(a: &MPoly, h: &MPoly) -> MPoly {
    divide_exact_modular(a, h).expect("divisor divides (bug in modgcd)")
}

/// The gcd of the coefficients of p in x (free of x), normalized like `primitive_part`.
pub fn content_in_modular(p: &MPoly, x: usize) -> MPoly {
    let mut coeffs = p.coeffs_in(x);
    coeffs.retain(|c| !c.is_zero());
    coeffs.sort_by_key(|c| c.num_terms());
    let mut g = MPoly::zero(p.nvars());
    for c in &coeffs {
        g = gcd_modular(&g, c);
        if g.is_constant() {
            break;
        }
    }
    g
}

/// Multivariate gcd over Q by the modular algorithm, normalized like `MPoly::primitive_part`
/// (integer coefficients with gcd 1, positive lex-leading coefficient): the same result as
/// `MPoly::gcd`, exact (see the module doc).
pub fn gcd_modular(a: &MPoly, b: &MPoly) -> MPoly {
    assert_eq!(a.nvars(), b.nvars(), "gcd: nvars differ");
    let n = a.nvars();
    if a.is_zero() {
        return b.primitive_part();
    }
    if b.is_zero() {
        return a.primitive_part();
    }
    if a.is_constant() || b.is_constant() {
        return MPoly::one(n);
    }
    let (a, b) = (a.primitive_part(), b.primitive_part());
    if a == b {
        return a;
    }
    let (va, vb) = (a.vars_used(), b.vars_used());
    // a variable in only one of them: the gcd divides that one's content in it
    if let Some(&v) = va.iter().find(|v| !vb.contains(v)) {
        return gcd_modular(&content_in_modular(&a, v), &b);
    }
    if let Some(&v) = vb.iter().find(|v| !va.contains(v)) {
        return gcd_modular(&a, &content_in_modular(&b, v));
    }
    let deg = |v: usize| a.degree_in(v).unwrap_or(0).max(b.degree_in(v).unwrap_or(0));
    let x = *va.iter().min_by_key(|&&v| (deg(v), v)).expect("nonconstant");
    if va.len() == 1 {
        use super::upoly::UPoly;
        let (ua, ub) = (UPoly::from_mpoly(&a, x), UPoly::from_mpoly(&b, x));
        if let (Ok(ua), Ok(ub)) = (ua, ub) {
            return ua.gcd(&ub).to_mpoly(n, x).primitive_part();
        }
    }
    let ca = content_in_modular(&a, x);
    let cb = content_in_modular(&b, x);
    let c = gcd_modular(&ca, &cb);
    let pa = if ca.is_constant() { a.clone() } else { divide(&a, &ca) };
    let pb = if cb.is_constant() { b.clone() } else { divide(&b, &cb) };
    let g = gcd_primitive(&pa, &pb, x);
    (&c * &g).primitive_part()
}

/// The gcd of two polynomials primitive in x (over Z[others]) that both involve x.
fn gcd_primitive(pa: &MPoly, pb: &MPoly, x: usize) -> MPoly {
    let n = pa.nvars();
    let mut ys: Vec<usize> = pa.vars_used().into_iter().chain(pb.vars_used()).filter(|&v| v != x).collect();
    ys.sort();
    ys.dedup();
    let lca = pa.coeffs_in(x).pop().expect("nonzero");
    let lcb = pb.coeffs_in(x).pop().expect("nonzero");
    let int_gcd = Integer::from(lca.content().numer().gcd_ref(lcb.content().numer()));
    let gamma = gcd_modular(&lca, &lcb).scale(&Rational::from(int_gcd));
    let (dxa, dxb) = (pa.degree_in(x), pb.degree_in(x));
    let mut primes = PrimeStream::new();
    if trace() {
        eprintln!("modgcd: gcd_primitive x = {x} of {} and {}, gamma {}", pa.to_string_with(&["a", "b", "c"][..n.min(3)]), pb.to_string_with(&["a", "b", "c"][..n.min(3)]), gamma.to_string_with(&["a", "b", "c"][..n.min(3)]));
    }
    for _restart in 0..3 {
        let mut crt: Option<(Crt, u32)> = None;
        let mut failures = 0;
        for _ in 0..400 {
            let f = Fp::new(primes.next_prime());
            let (ap, bp) = (reduce(pa, f), reduce(pb, f));
            if deg_in(&ap, x) != dxa || deg_in(&bp, x) != dxb {
                continue;
            }
            let gp = reduce(&gamma, f);
            let Some((h, d)) = brown_p(&ap, &bp, &gp, x, &ys, f) else {
                if trace() { eprintln!("modgcd: brown_p failed"); }
                continue;
            };
            if trace() { eprintln!("modgcd: p = {} image d = {d}, {:?}", f.p, h); }
            if d == 0 {
                // certified: a univariate image at a good point is constant
                return MPoly::one(n);
            }
            let stable = match &mut crt {
                Some((c, dc)) if *dc == d => c.add(&h, f),
                Some((_, dc)) if *dc < d => continue,
                _ => {
                    crt = Some((Crt::new(&h, f), d));
                    false
                }
            };
            if !stable {
                continue;
            }
            let (c, d) = crt.as_ref().expect("set above");
            let raw = c.symmetric(n);
            let cont = content_in_modular(&raw, x);
            let cand = if cont.is_constant() {
                raw.primitive_part()
            } else {
                match divide_exact_modular(&raw, &cont) {
                    Some(q) => q.primitive_part(),
                    None => MPoly::zero(n),
                }
            };
            if cand.degree_in(x) == Some(*d) && divide_exact_modular(pa, &cand).is_some() && divide_exact_modular(pb, &cand).is_some() {
                return cand;
            }
            if trace() { eprintln!("modgcd: candidate refused ({} terms, deg {:?} vs {d})", cand.num_terms(), cand.degree_in(x)); }
            failures += 1;
            if failures >= 3 {
                break;
            }
        }
    }
    super::gcd::gcd_subresultant(pa, pb)
}

// ------------------------------------------------------------------------------------------
// Square-free parts
// ------------------------------------------------------------------------------------------

fn trace() -> bool {
    std::env::var_os("RPS3_MODGCD_TRACE").is_some()
}

fn main_var(p: &MPoly) -> Option<usize> {
    p.vars_used().into_iter().min_by_key(|&v| (p.degree_in(v).unwrap_or(0), v))
}

/// Square-free part over Q, normalized like `primitive_part` (the same result as
/// `MPoly::squarefree_part`): sqfree(content_x p) * pp / gcd(pp, d pp / dx) with pp the
/// x-primitive part (every irreducible factor of pp involves x, so the gcd with the derivative
/// is the product of the repeated factors to one power less).
pub fn squarefree_part_modular(p: &MPoly) -> MPoly {
    if p.is_zero() {
        return p.clone();
    }
    let n = p.nvars();
    let Some(x) = main_var(p) else {
        return MPoly::one(n);
    };
    let p = p.primitive_part();
    let c = content_in_modular(&p, x);
    let pp = if c.is_constant() { p.clone() } else { divide(&p, &c) };
    let g = gcd_modular(&pp, &pp.derivative(x));
    let s = if g.is_constant() { pp } else { divide(&pp, &g) };
    (&squarefree_part_modular(&c) * &s).primitive_part()
}

/// Square-free decomposition: pairwise coprime square-free nonconstant factors f_i with
/// multiplicities e_i (distinct per x-part; content parts listed separately), p = c * prod f_i^e_i
/// for a rational constant c. Yun's algorithm on the x-primitive part, recursion on the content.
pub fn squarefree_decomposition_modular(p: &MPoly) -> Vec<(MPoly, u32)> {
    let mut out = Vec::new();
    if p.is_zero() {
        return out;
    }
    let Some(x) = main_var(p) else {
        return out;
    };
    let p = p.primitive_part();
    let c = content_in_modular(&p, x);
    let pp = if c.is_constant() { p.clone() } else { divide(&p, &c) };
    out.extend(squarefree_decomposition_modular(&c));
    // Yun: a = pp, b = a', c = gcd(a, b), w = a / c, y = b / c, z = y - w'
    let b = pp.derivative(x);
    let g = gcd_modular(&pp, &b);
    let mut w = divide(&pp, &g);
    let mut y = divide_rational(&b, &g);
    let mut z = &y - &w.derivative(x);
    let mut i = 1u32;
    while !w.is_constant() {
        let h = gcd_modular(&w, &z);
        if !h.is_constant() {
            out.push((h.primitive_part(), i));
        }
        w = divide(&w, &h);
        y = divide_rational(&z, &h);
        z = &y - &w.derivative(x);
        i += 1;
    }
    out
}

/// a / h for h a primitive integer polynomial dividing a over Q (a may have rational content).
fn divide_rational(a: &MPoly, h: &MPoly) -> MPoly {
    if a.is_zero() {
        return a.clone();
    }
    let c = a.content();
    let s = if a.leading_coeff() < 0 { -c } else { c };
    let ap = a.primitive_part();
    divide(&ap, h).scale(&s)
}

impl MPoly {
    /// Greatest common divisor by the modular algorithm (`modgcd.rs`); same result as `gcd`.
    pub fn gcd_modular(&self, other: &MPoly) -> MPoly {
        gcd_modular(self, other)
    }
    /// Square-free part by the modular gcd; same result as `squarefree_part`.
    pub fn squarefree_part_modular(&self) -> MPoly {
        squarefree_part_modular(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_recovers_a_polynomial() {
        let f = Fp::new(1_000_000_007);
        // h(y) = 3 + 5 y + 7 y^2 as coefficient of monomial x^1 (n = 2, y = var 1)
        let pts = [2u64, 9, 11];
        let imgs: Vec<Pp> = pts
            .iter()
            .map(|&t| {
                let v = f.add(f.add(3, f.mul(5, t)), f.mul(7, f.mul(t, t)));
                Pp::from([(vec![1, 0], v)])
            })
            .collect();
        let h = interpolate(&pts, &imgs, 1, f);
        assert_eq!(h, Pp::from([(vec![1, 0], 3), (vec![1, 1], 5), (vec![1, 2], 7)]));
    }
}
