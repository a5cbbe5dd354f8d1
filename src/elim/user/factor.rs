//! Factorization over Q of a square-free integer polynomial in the parameters (the DV of a user
//! system can be reducible: the planar 2R arm's is (r^2 - (l1 + l2)^2)(r^2 - (l1 - l2)^2)).
//!
//! Method (Zassenhaus, then Wang-style lifting), chosen because every step ends in an exact
//! check, so a wrong guess costs time, never a wrong answer:
//! 1. change coordinates a = c + t d + (0, y_2, .., y_k) with an integer direction d where the
//!    top-degree form of P is nonzero, so Q(t, y) = P(a) has a constant leading coefficient in t
//!    (factors then are monic in t up to constants; nothing is lost to leading coefficients);
//! 2. factor the univariate Q(t, 0) over Z: factors mod a 62-bit prime (distinct-degree and
//!    Cantor-Zassenhaus splitting), linear Hensel lifting to p^l above twice the Mignotte bound,
//!    recombination by exact trial division;
//! 3. lift the univariate factors in y, degree by degree up to deg P (the Diophantine equations
//!    solved by partial fractions over Q), then recombine lifted factors by exact trial division
//!    of Q. Whatever is found is multiplied back and compared with P exactly.
//!
//! If a step fails (no good prime, too many modular factors to recombine) the polynomial is
//! returned as one factor and the caller's irreducibility certificate decides.

use crate::poly::modp::{upoly_div_exact, upoly_gcd, upoly_mul, upoly_powmod, upoly_rem, upoly_trim, PrimeStream, SplitMix, Zp};
use crate::poly::MPoly;
use rug::{Integer, Rational};

/// Irreducible factors (primitive, positive leading coefficient) of a square-free polynomial,
/// and one line saying how they were found. The product equals `p.primitive_part()` (checked).
pub fn factor_squarefree(p: &MPoly) -> (Vec<MPoly>, String) {
    let p = p.primitive_part();
    if p.is_constant() {
        return (Vec::new(), "constant".into());
    }
    match factor_inner(&p) {
        Ok(mut fs) => {
            let prod = fs.iter().fold(MPoly::one(p.nvars()), |a, f| &a * f);
            if prod.primitive_part() == p {
                fs.sort_by_key(|f| (f.degree(), f.num_terms()));
                let n = fs.len();
                (fs, format!("{n} factor(s) by Hensel lifting; product checked exactly"))
            } else {
                (vec![p], "factorization failed its exact check; kept as one polynomial".into())
            }
        }
        Err(e) => (vec![p], format!("not factored ({e})")),
    }
}

fn factor_inner(p: &MPoly) -> Result<Vec<MPoly>, String> {
    let k = p.nvars();
    let vars: Vec<usize> = p.vars_used();
    if vars.len() <= 1 {
        let v = vars.first().copied().unwrap_or(0);
        let u: Vec<Integer> = univariate_coeffs(p, v);
        let fs = factor_univariate_z(&u)?;
        return Ok(fs.into_iter().map(|c| from_univariate(&c, k, v)).collect());
    }
    let deg = p.degree().unwrap_or(0);
    let mut rng = SplitMix(0xfac7_0000 + p.num_terms() as u64);
    for _attempt in 0..4 {
        // 1. coordinates: a_0 = d_0 t, a_i = d_i t + y_i + c_i
        let d: Vec<i64> = (0..k).map(|i| if i == 0 { 1 + rng.below(5) as i64 } else { rng.below(11) as i64 - 5 }).collect();
        let c: Vec<i64> = (0..k).map(|i| if i == 0 { 0 } else { rng.below(21) as i64 - 10 }).collect();
        // Q in variables (t, y_1.., y_{k-1}), k variables
        let images: Vec<MPoly> = (0..k)
            .map(|i| {
                let mut img = MPoly::var(k, 0).scale(&Rational::from(d[i]));
                if i > 0 {
                    img = &img + &MPoly::var(k, i);
                    img = &img + &MPoly::constant(k, Rational::from(c[i]));
                }
                img
            })
            .collect();
        let q = p.compose(&images);
        if q.degree_in(0) != Some(deg) {
            continue; // top form vanishes at d
        }
        let lc = q.coeffs_in(0).last().and_then(|x| x.as_constant()).ok_or("leading coefficient not constant")?;
        let qm = q.scale(&lc.clone().recip());
        // 2. univariate factors of Q(t, 0)
        let mut q0 = qm.clone();
        for v in 1..k {
            q0 = q0.eval_var(v, &Rational::new());
        }
        let u: Vec<Rational> = (0..=deg as usize).map(|i| q0.coeff(&exp1(k, 0, i as u32))).collect();
        let den = u.iter().fold(Integer::from(1), |acc, x| acc.lcm(x.denom()));
        let ui: Vec<Integer> = u.iter().map(|x| (x.clone() * Rational::from(den.clone())).numer().clone()).collect();
        let Ok(ufs) = factor_univariate_z(&ui) else { continue };
        if ufs.len() == 1 {
            return Ok(vec![p.clone()]);
        }
        // monic rational factors in t (as k-variable polynomials in variable 0)
        let monic: Vec<Vec<Rational>> = ufs
            .iter()
            .map(|f| {
                let l = Rational::from(f.last().cloned().unwrap_or_default());
                f.iter().map(|x| Rational::from(x.clone()) / &l).collect()
            })
            .collect();
        // 3. lifting in y
        let Some(lifted) = hensel_in_y(&qm, &monic, deg)? else { continue };
        // recombination by trial division of qm
        let mut rest = qm.clone();
        let mut found: Vec<MPoly> = Vec::new();
        let mut left: Vec<usize> = (0..lifted.len()).collect();
        let mut size = 1;
        while size <= left.len() / 2 {
            let mut hit = None;
            for subset in subsets(&left, size) {
                let cand = truncate_y(&subset.iter().fold(MPoly::one(k), |a, &i| &a * &lifted[i]), deg);
                if let Some(quot) = rest.div_exact(&cand) {
                    hit = Some((subset, cand, quot));
                    break;
                }
            }
            match hit {
                Some((subset, cand, quot)) => {
                    found.push(cand);
                    rest = quot;
                    left.retain(|i| !subset.contains(i));
                }
                None => size += 1,
            }
            if subsets_count(left.len(), size) > 5000 {
                return Err("too many lifted factors to recombine".into());
            }
        }
        found.push(rest);
        // back to the parameters: t = a_0 / d_0, y_i = a_i - d_i a_0 / d_0 - c_i
        let inv: Vec<MPoly> = (0..k)
            .map(|i| {
                let t = MPoly::var(k, 0).scale(&Rational::from((1, d[0])));
                if i == 0 {
                    t
                } else {
                    &(&MPoly::var(k, i) - &t.scale(&Rational::from(d[i]))) - &MPoly::constant(k, Rational::from(c[i]))
                }
            })
            .collect();
        return Ok(found.iter().map(|f| f.compose(&inv).primitive_part()).collect());
    }
    Err("no generic coordinates found".into())
}

fn exp1(k: usize, v: usize, e: u32) -> Vec<u32> {
    let mut x = vec![0u32; k];
    x[v] = e;
    x
}

fn univariate_coeffs(p: &MPoly, v: usize) -> Vec<Integer> {
    let d = p.degree_in(v).unwrap_or(0) as usize;
    let mut out = vec![Integer::new(); d + 1];
    for (e, c) in p.terms() {
        out[e[v] as usize] += c.numer();
    }
    out
}

fn from_univariate(c: &[Integer], k: usize, v: usize) -> MPoly {
    MPoly::from_terms(k, c.iter().enumerate().map(|(i, x)| (exp1(k, v, i as u32), Rational::from(x.clone())))).primitive_part()
}

fn subsets(items: &[usize], size: usize) -> Vec<Vec<usize>> {
    fn rec(items: &[usize], size: usize, start: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == size {
            out.push(cur.clone());
            return;
        }
        for i in start..items.len() {
            cur.push(items[i]);
            rec(items, size, i + 1, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    rec(items, size, 0, &mut Vec::new(), &mut out);
    out
}

fn subsets_count(n: usize, k: usize) -> u128 {
    let mut c: u128 = 1;
    for i in 0..k.min(n) {
        c = c * (n - i) as u128 / (i + 1) as u128;
    }
    c
}

/// Drops the terms of y-degree (all variables but 0) above `deg`.
fn truncate_y(p: &MPoly, deg: u32) -> MPoly {
    MPoly::from_terms(p.nvars(), p.terms().filter(|(e, _)| e[1..].iter().sum::<u32>() <= deg).map(|(e, c)| (e.clone(), c.clone())))
}

// ---------------------------------------------------------------------------------------------
// Lifting in y over Q.

/// Dense univariate polynomials over Q (low to high).
fn q_trim(a: &mut Vec<Rational>) {
    while a.last().map(|x| *x == 0).unwrap_or(false) {
        a.pop();
    }
}

fn q_mul(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Rational::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += Rational::from(x * y);
        }
    }
    q_trim(&mut out);
    out
}

fn q_divrem(a: &[Rational], b: &[Rational]) -> (Vec<Rational>, Vec<Rational>) {
    let mut r = a.to_vec();
    q_trim(&mut r);
    let db = b.len() - 1;
    if r.len() <= db {
        return (Vec::new(), r);
    }
    let mut q = vec![Rational::new(); r.len() - db];
    while r.len() > db {
        let k = r.len() - 1;
        let c = Rational::from(&r[k] / &b[db]);
        for i in 0..=db {
            r[k - db + i] -= Rational::from(&c * &b[i]);
        }
        q[k - db] = c;
        r.pop();
        q_trim(&mut r);
    }
    (q, r)
}

fn q_sub(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
    let mut out = vec![Rational::new(); a.len().max(b.len())];
    for (i, x) in a.iter().enumerate() {
        out[i] += x;
    }
    for (i, x) in b.iter().enumerate() {
        out[i] -= x;
    }
    q_trim(&mut out);
    out
}

/// s with s a = 1 mod m (a, m coprime), by the extended Euclidean algorithm.
fn q_inverse_mod(a: &[Rational], m: &[Rational]) -> Option<Vec<Rational>> {
    let (mut r0, mut r1) = (m.to_vec(), q_divrem(a, m).1);
    let (mut s0, mut s1) = (Vec::<Rational>::new(), vec![Rational::from(1)]);
    while !r1.is_empty() {
        let (q, r) = q_divrem(&r0, &r1);
        let s2 = q_sub(&s0, &q_mul(&q, &s1));
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if r0.len() != 1 {
        return None;
    }
    let inv = r0[0].clone().recip();
    let s: Vec<Rational> = s0.iter().map(|x| Rational::from(x * &inv)).collect();
    Some(q_divrem(&s, m).1)
}

/// Lifts Q(t, y) = prod F_j with F_j(t, 0) = u_j (monic, pairwise coprime) up to total
/// y-degree `deg`. `None` when the u_j are not coprime.
fn hensel_in_y(q: &MPoly, u: &[Vec<Rational>], deg: u32) -> Result<Option<Vec<MPoly>>, String> {
    let k = q.nvars();
    let r = u.len();
    // partial-fraction multipliers s_j = (prod_{i != j} u_i)^{-1} mod u_j
    let mut s = Vec::with_capacity(r);
    for j in 0..r {
        let other = (0..r).filter(|&i| i != j).fold(vec![Rational::from(1)], |acc, i| q_mul(&acc, &u[i]));
        match q_inverse_mod(&other, &u[j]) {
            Some(x) => s.push(x),
            None => return Ok(None),
        }
    }
    let to_m = |c: &[Rational]| MPoly::from_terms(k, c.iter().enumerate().map(|(i, x)| (exp1(k, 0, i as u32), x.clone())));
    let mut f: Vec<MPoly> = u.iter().map(|c| to_m(c)).collect();
    for m in 1..=deg {
        let prod = f.iter().fold(MPoly::one(k), |a, g| truncate_y(&(&a * g), m));
        let err = truncate_y(&(q - &prod), m);
        // the y-degree-m part, grouped by y-monomial
        let mut groups: std::collections::BTreeMap<Vec<u32>, Vec<Rational>> = std::collections::BTreeMap::new();
        for (e, c) in err.terms() {
            if e[1..].iter().sum::<u32>() != m {
                continue;
            }
            let g = groups.entry(e[1..].to_vec()).or_default();
            let t = e[0] as usize;
            if g.len() <= t {
                g.resize(t + 1, Rational::new());
            }
            g[t] += c;
        }
        if groups.is_empty() {
            continue;
        }
        for (ym, e) in groups {
            for j in 0..r {
                let delta = q_divrem(&q_mul(&e, &s[j]), &u[j]).1;
                let mut mono = vec![0u32; k];
                mono[1..].copy_from_slice(&ym);
                let add = MPoly::from_terms(
                    k,
                    delta.iter().enumerate().map(|(i, x)| {
                        let mut mm = mono.clone();
                        mm[0] = i as u32;
                        (mm, x.clone())
                    }),
                );
                f[j] = &f[j] + &add;
            }
        }
        if f.iter().map(|g| g.num_terms()).sum::<usize>() > 200_000 {
            return Err("lifted factors too large".into());
        }
    }
    Ok(Some(f))
}

// ---------------------------------------------------------------------------------------------
// Univariate factorization over Z.

/// Irreducible factors over Q (primitive integer coefficient vectors, low to high) of a
/// square-free integer polynomial of degree >= 1.
pub fn factor_univariate_z(c: &[Integer]) -> Result<Vec<Vec<Integer>>, String> {
    let mut f: Vec<Integer> = c.to_vec();
    while f.last().map(|x| *x == 0).unwrap_or(false) {
        f.pop();
    }
    if f.len() <= 2 {
        return Ok(vec![primitive(&f)]);
    }
    let f = primitive(&f);
    let d = f.len() - 1;
    let lc = f[d].clone();
    // a prime keeping the degree, f square-free mod p
    let mut chosen = None;
    for p in PrimeStream::below((1u64 << 62) - 1).take(20) {
        let fl = Zp::new(p);
        if fl.from_integer(&lc) == 0 {
            continue;
        }
        let fp: Vec<u64> = f.iter().map(|x| fl.from_integer(x)).collect();
        let mut dfp: Vec<u64> = fp.iter().enumerate().skip(1).map(|(i, &x)| fl.mul(x, i as u64)).collect();
        upoly_trim(&mut dfp);
        if upoly_gcd(&fl, &fp, &dfp).len() == 1 {
            chosen = Some((fl, fp));
            break;
        }
    }
    let (fl, fp) = chosen.ok_or("no prime keeps the polynomial square-free")?;
    let mut rng = SplitMix(0x5eed ^ d as u64);
    let mods = factor_mod_p(&fl, &fp, &mut rng);
    if mods.len() == 1 {
        return Ok(vec![f]);
    }
    // Mignotte-style bound on the coefficients of lc * (any factor): 2^d |lc| ||f||_2 (crude)
    let norm2 = f.iter().fold(Integer::new(), |acc, x| acc + Integer::from(x * x)).sqrt() + Integer::from(1);
    let bound = (Integer::from(1) << d as u32) * Integer::from(lc.abs_ref()) * norm2 * 2u32;
    let p = Integer::from(fl.p);
    let mut modulus = p.clone();
    let mut lifted: Vec<Vec<Integer>> = mods.iter().map(|g| g.iter().map(|&x| Integer::from(x)).collect()).collect();
    // s_j = lc^{-1} (prod_{i != j} g_i)^{-1} mod g_j over F_p
    let r = mods.len();
    let lc_inv = fl.inv(fl.from_integer(&lc));
    let mut s = Vec::with_capacity(r);
    for j in 0..r {
        let other = (0..r).filter(|&i| i != j).fold(vec![1u64], |acc, i| upoly_mul(&fl, &acc, &mods[i]));
        let inv = inverse_mod_p(&fl, &other, &mods[j]).ok_or("modular factors not coprime")?;
        s.push(inv.iter().map(|&x| fl.mul(x, lc_inv)).collect::<Vec<u64>>());
    }
    while modulus <= bound {
        // e = (f - lc prod g_j) / modulus mod p
        let prod = lifted.iter().fold(vec![lc.clone()], |acc, g| z_mul(&acc, g));
        let mut e = vec![0u64; d + 1];
        for (i, fi) in f.iter().enumerate() {
            let diff: Integer = fi - prod.get(i).cloned().unwrap_or_default();
            let (q, rem) = diff.div_rem_floor(modulus.clone());
            if rem != 0 {
                return Err("Hensel lifting inconsistency".into());
            }
            e[i] = fl.from_integer(&q);
        }
        upoly_trim(&mut e);
        for j in 0..r {
            let delta = upoly_rem(&fl, &upoly_mul(&fl, &e, &s[j]), &mods[j]);
            for (i, &x) in delta.iter().enumerate() {
                lifted[j][i] += Integer::from(&modulus * x);
            }
        }
        modulus *= &p;
        for g in lifted.iter_mut() {
            for x in g.iter_mut() {
                *x = pos_mod(x, &modulus);
            }
        }
    }
    // recombination
    let half = Integer::from(&modulus >> 1);
    let sym = |x: Integer| if x > half { x - &modulus } else { x };
    let mut rest = f.clone();
    let mut left: Vec<usize> = (0..r).collect();
    let mut out = Vec::new();
    let mut size = 1;
    while 2 * size <= left.len() {
        if subsets_count(left.len(), size) > 20_000 {
            return Err("too many modular factors to recombine".into());
        }
        let lc_rest = rest.last().cloned().unwrap_or_default();
        let mut hit = None;
        for subset in subsets(&left, size) {
            let prod = subset.iter().fold(vec![lc_rest.clone()], |acc, &i| z_mul(&acc, &lifted[i]));
            let cand: Vec<Integer> = prod.into_iter().map(|x| sym(pos_mod(&x, &modulus))).collect();
            let cand = primitive(&cand);
            if let Some(q) = z_div_exact(&rest, &cand) {
                hit = Some((subset, cand, q));
                break;
            }
        }
        match hit {
            Some((subset, cand, q)) => {
                out.push(cand);
                rest = primitive(&q);
                left.retain(|i| !subset.contains(i));
            }
            None => size += 1,
        }
    }
    out.push(rest);
    Ok(out)
}

fn pos_mod(x: &Integer, m: &Integer) -> Integer {
    let r = Integer::from(x % m);
    if r < 0 {
        r + m
    } else {
        r
    }
}

fn primitive(f: &[Integer]) -> Vec<Integer> {
    let g = f.iter().fold(Integer::new(), |acc, x| acc.gcd(x));
    if g == 0 {
        return f.to_vec();
    }
    let sign = if f.last().map(|x| *x < 0).unwrap_or(false) { -1 } else { 1 };
    f.iter().map(|x| Integer::from(x / &g) * sign).collect()
}

fn z_mul(a: &[Integer], b: &[Integer]) -> Vec<Integer> {
    let mut out = vec![Integer::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += Integer::from(x * y);
        }
    }
    out
}

/// a / b over Z when exact.
fn z_div_exact(a: &[Integer], b: &[Integer]) -> Option<Vec<Integer>> {
    let mut r = a.to_vec();
    let db = b.len() - 1;
    if r.len() <= db {
        return None;
    }
    let mut q = vec![Integer::new(); r.len() - db];
    for k in (db..r.len()).rev() {
        let (c, rem) = r[k].clone().div_rem(b[db].clone());
        if rem != 0 {
            return None;
        }
        for i in 0..=db {
            r[k - db + i] -= Integer::from(&c * &b[i]);
        }
        q[k - db] = c;
    }
    if r.iter().all(|x| *x == 0) {
        Some(q)
    } else {
        None
    }
}

fn inverse_mod_p(fl: &Zp, a: &[u64], m: &[u64]) -> Option<Vec<u64>> {
    let (mut r0, mut r1) = (m.to_vec(), upoly_rem(fl, a, m));
    let (mut s0, mut s1): (Vec<u64>, Vec<u64>) = (Vec::new(), vec![1]);
    while !r1.is_empty() {
        let q = upoly_div_quot(fl, &r0, &r1);
        let qs = upoly_mul(fl, &q, &s1);
        let mut s2 = s0.clone();
        s2.resize(s2.len().max(qs.len()), 0);
        for (i, &x) in qs.iter().enumerate() {
            s2[i] = fl.sub(s2[i], x);
        }
        upoly_trim(&mut s2);
        let r = upoly_rem(fl, &r0, &r1);
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if r0.len() != 1 {
        return None;
    }
    let inv = fl.inv(r0[0]);
    let s: Vec<u64> = s0.iter().map(|&x| fl.mul(x, inv)).collect();
    Some(upoly_rem(fl, &s, m))
}

/// Quotient of a by b (b nonzero).
fn upoly_div_quot(fl: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    super::sample::divrem_u(fl, a, b).0
}

/// Monic irreducible factors mod p of a square-free polynomial (distinct-degree, then
/// Cantor-Zassenhaus equal-degree splitting).
fn factor_mod_p(fl: &Zp, f: &[u64], rng: &mut SplitMix) -> Vec<Vec<u64>> {
    let lc = *f.last().unwrap_or(&1);
    let inv = fl.inv(lc);
    let mut g: Vec<u64> = f.iter().map(|&x| fl.mul(x, inv)).collect();
    let mut out = Vec::new();
    let mut h = vec![0u64, 1];
    let mut i = 0usize;
    while g.len() > 2 * (i + 1) {
        i += 1;
        h = upoly_powmod(fl, &h, fl.p, &g);
        let mut hx = h.clone();
        hx.resize(hx.len().max(2), 0);
        hx[1] = fl.sub(hx[1], 1);
        upoly_trim(&mut hx);
        let gi = upoly_gcd(fl, &g, &hx);
        if gi.len() > 1 {
            equal_degree(fl, &gi, i, rng, &mut out);
            g = upoly_div_exact(fl, &g, &gi);
            h = upoly_rem(fl, &h, &g);
        }
    }
    if g.len() > 1 {
        let l = fl.inv(*g.last().unwrap_or(&1));
        out.push(g.iter().map(|&x| fl.mul(x, l)).collect());
    }
    out
}

fn equal_degree(fl: &Zp, g: &[u64], i: usize, rng: &mut SplitMix, out: &mut Vec<Vec<u64>>) {
    let d = g.len() - 1;
    if d == i {
        let l = fl.inv(g[d]);
        out.push(g.iter().map(|&x| fl.mul(x, l)).collect());
        return;
    }
    loop {
        let a: Vec<u64> = (0..d).map(|_| rng.below(fl.p)).collect();
        // a^((p^i - 1)/2) = (a^(1 + p + .. + p^(i-1)))^((p-1)/2) mod g
        let mut norm = upoly_rem(fl, &a, g);
        let mut frob = norm.clone();
        for _ in 1..i {
            frob = upoly_powmod(fl, &frob, fl.p, g);
            norm = upoly_rem(fl, &upoly_mul(fl, &norm, &frob), g);
        }
        let mut b = upoly_powmod(fl, &norm, (fl.p - 1) / 2, g);
        if b.is_empty() {
            b.push(0);
        }
        b[0] = fl.sub(b[0], 1);
        upoly_trim(&mut b);
        let k = upoly_gcd(fl, g, &b);
        if k.len() > 1 && k.len() < g.len() {
            let other = upoly_div_exact(fl, g, &k);
            equal_degree(fl, &k, i, rng, out);
            equal_degree(fl, &other, i, rng, out);
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::parse_poly;

    #[test]
    fn univariate_against_known_factorizations() {
        // (x^2 + 1)(x - 3)(2x + 5)(x^3 - 2)
        let v = ["x"];
        let f = parse_poly("(x^2 + 1)*(x - 3)*(2*x + 5)*(x^3 - 2)", &v).unwrap();
        let (fs, _) = factor_squarefree(&f);
        assert_eq!(fs.len(), 4);
        let prod = fs.iter().fold(MPoly::one(1), |a, g| &a * g);
        assert_eq!(prod.primitive_part(), f.primitive_part());
        // irreducible x^4 + 1 (splits mod every prime)
        let g = parse_poly("x^4 + 1", &v).unwrap();
        assert_eq!(factor_squarefree(&g).0.len(), 1);
    }

    #[test]
    fn multivariate_products_are_split() {
        let v = ["a", "b", "c"];
        let f = parse_poly("(a^2 + b^2 - 9)*(a^2 + b^2 - 1)*(a*b*c - 2*c + 1)", &v).unwrap();
        let (fs, _) = factor_squarefree(&f);
        assert_eq!(fs.len(), 3, "{fs:?}");
        for g in &fs {
            assert!(f.div_exact(g).is_some());
        }
        let h = parse_poly("a^2 + b^2 + c^2 - 1", &v).unwrap();
        assert_eq!(factor_squarefree(&h).0.len(), 1);
    }
}
