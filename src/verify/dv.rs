//! Independent checker of `rps3/dv/1` certificates (the discriminant variety of an operation
//! mode). Uses `robot` (F1, F2, F3, N, D re-derived from the geometry) and `poly` (exact
//! polynomials, gcd) only; its prime-field arithmetic, bounds and grids are its own.
//!
//! Re-checked, with the mathematics in docs/dv.md:
//! 1. `poly` is the primitive product of the `factors`, which are pairwise distinct;
//! 2. each factor is irreducible over Q (`irreducibility_witnesses`: content 1 in the main
//!    variable and an irreducible specialisation mod a prime, Rabin's test);
//! 3. dominant components: for the named factor f, the remainder R of d3^e f(F) modulo D
//!    (d3 = lc_z D) has, modulo N, integer coefficients bounded by B (recomputed from L1 norms);
//!    modulo each listed prime (prime, product > B) it vanishes on a triangular grid that
//!    suffices for its degree (recomputed, using sign symmetries checked exactly here); so
//!    d3^e f(F) is in (N, D) and f = 0 on every non-vertical component of V;
//! 4. vertical components: the planes {y_k = 0} over which D vanishes identically are found
//!    here; the gcd of Res(N, d_j / planes) is a constant (no other curve); the named factor
//!    vanishes exactly on each plane component;
//! 5. each factor has an exact surface witness (smooth point of V, rank 2 of F on it).
//!
//! Then the product of the factors is the least polynomial vanishing on F(V).

use super::VerifyError;
use crate::poly::MPoly;
use crate::robot::{dkp_system, DkpSystem};
use rug::ops::Pow;
use rug::{Integer, Rational};
use serde_json::Value;

fn mal(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn inv(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}
fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, VerifyError> {
    v.get(k).ok_or_else(|| mal(format!("missing field \"{k}\"")))
}
fn as_u64(v: &Value, what: &str) -> Result<u64, VerifyError> {
    v.as_u64().ok_or_else(|| mal(format!("{what}: not an unsigned integer")))
}
fn as_str<'a>(v: &'a Value, what: &str) -> Result<&'a str, VerifyError> {
    v.as_str().ok_or_else(|| mal(format!("{what}: not a string")))
}
fn as_arr<'a>(v: &'a Value, what: &str) -> Result<&'a Vec<Value>, VerifyError> {
    v.as_array().ok_or_else(|| mal(format!("{what}: not an array")))
}

const U: [&str; 3] = ["u1", "u2", "u3"];

/// Limits of this checker (its work grows with the degree: grids of about degree^2 / 2 points
/// per prime, one prime per 20 bits of the coefficient bound). The committed DVs have total
/// degree 12 and 8, 383 and 52 terms, one and two factors.
const MAX_DV_DEGREE: u32 = 48;
const MAX_DV_TERMS: usize = 5_000;
const MAX_FACTORS: usize = 32;
/// Witness lists longer than this are refused (each entry costs a check).
const MAX_LIST: usize = 64;

fn within_dv_limits(p: &MPoly, what: &str) -> Result<(), VerifyError> {
    if p.degree().unwrap_or(0) > MAX_DV_DEGREE || p.num_terms() > MAX_DV_TERMS {
        return Err(mal(format!("{what}: above the DV checker's limits (total degree {MAX_DV_DEGREE}, {MAX_DV_TERMS} terms)")));
    }
    Ok(())
}

fn bounded_list<'a>(v: &'a Value, what: &str) -> Result<&'a Vec<Value>, VerifyError> {
    let a = as_arr(v, what)?;
    if a.len() > MAX_LIST {
        return Err(mal(format!("{what}: {} entries, above the limit of {MAX_LIST}", a.len())));
    }
    Ok(a)
}

/// Checks a certificate of this kind; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    let t = std::time::Instant::now();
    let schema = as_str(field(v, "schema")?, "schema")?;
    if schema != crate::cert::dv::DV_SCHEMA {
        return Err(mal(format!("unsupported dv schema {schema:?}")));
    }
    let om = super::input::read_om(v, "om")?;
    let vars: Vec<&str> = as_arr(field(v, "vars")?, "vars")?.iter().filter_map(|x| x.as_str()).collect();
    if vars != U {
        return Err(mal("vars must be [\"u1\", \"u2\", \"u3\"]"));
    }
    // The design is read from g and h and the model rebuilt from it (`variables_meaning` is
    // text for people and is not read).
    let design = super::input::read_design(v)?;
    // The shape (every field, no unknown one) is the typed certificate's (`cert::dv`); the
    // proof steps below read the values.
    let typed: crate::cert::dv::DvCertificate = super::input::typed(v, "DV certificate")?;
    let parse = |s: &str, what: &str| super::input::parse_poly_bounded(s, &U, what);
    let poly = parse(as_str(field(v, "poly")?, "poly")?, "poly")?;
    within_dv_limits(&poly, "poly")?;
    // Fields a reader may take for claims must say what is checked: the degree and the number
    // of terms of `poly`, and the producer's own checks passed.
    if typed.degree != poly.degree().unwrap_or(0) || typed.terms != poly.num_terms() {
        return Err(inv(format!("degree {} and terms {} are not those of poly ({}, {})", typed.degree, typed.terms, poly.degree().unwrap_or(0), poly.num_terms())));
    }
    if !typed.checks.ok || !typed.checks.failures.is_empty() {
        return Err(inv("checks.ok is false or checks.failures is not empty: the producer's own checks failed"));
    }
    let factor_list = as_arr(field(v, "factors")?, "factors")?;
    if factor_list.len() > MAX_FACTORS {
        return Err(mal(format!("{} factors, above the limit of {MAX_FACTORS}", factor_list.len())));
    }
    let factors: Vec<MPoly> = factor_list.iter().map(|f| parse(as_str(f, "factor")?, "factor")).collect::<Result<_, _>>()?;
    for f in &factors {
        within_dv_limits(f, "factor")?;
    }
    // 1. product, distinct, integer primitive
    if factors.is_empty() {
        return Err(inv("no factors"));
    }
    // Degrees add up in a product: refusing a mismatch first keeps a list of many large factors
    // from being multiplied out (a product of degree far above the limit).
    let degree_sum: u32 = factors.iter().map(|f| f.degree().unwrap_or(0)).sum();
    if degree_sum != poly.degree().unwrap_or(0) {
        return Err(inv("poly is not the primitive product of the factors (the degrees do not add up)"));
    }
    let mut prod = MPoly::one(3);
    for (i, f) in factors.iter().enumerate() {
        if f.is_constant() {
            return Err(inv(format!("factor {i} is constant")));
        }
        if f.primitive_part() != *f {
            return Err(inv(format!("factor {i} is not primitive with integer coefficients")));
        }
        for g in &factors[..i] {
            if g == f {
                return Err(inv(format!("factor {i} repeats an earlier one (not square-free)")));
            }
        }
        prod = &prod * f;
    }
    if prod.primitive_part() != poly || poly.primitive_part() != poly {
        return Err(inv("poly is not the primitive product of the factors"));
    }
    // 2. irreducibility
    let wit = as_arr(field(v, "irreducibility_witnesses")?, "irreducibility_witnesses")?;
    if wit.len() != factors.len() {
        return Err(mal("one irreducibility witness per factor expected"));
    }
    for (i, (f, w)) in factors.iter().zip(wit).enumerate() {
        check_irreducible(f, w).map_err(|e| match e {
            VerifyError::Invalid(m) => inv(format!("factor {i}: {m}")),
            other => other,
        })?;
    }
    // 3.-5. membership
    let sys = dkp_system(&design, om);
    let m = field(field(v, "checks")?, "membership")?;
    if m.is_null() {
        return Err(inv("no membership proof in the certificate"));
    }
    let (dom, primes, grid_pts) = check_dominant(&sys, &factors, field(m, "dominant")?)?;
    let planes = check_vertical(&sys, &factors, field(m, "vertical")?)?;
    let mut covered = vec![false; factors.len()];
    for w in bounded_list(field(m, "surfaces")?, "surfaces")? {
        let i = check_surface(&sys, w, dom, &planes, factors.len())?;
        covered[i] = true;
    }
    if let Some(i) = covered.iter().position(|c| !c) {
        return Err(inv(format!("factor {i} has no surface witness (its zero set might not be in the DV)")));
    }
    Ok(format!(
        "dv certificate {om}, design {}: {} irreducible factor(s), degree {}; d3^e f{dom}(F) in (N, D) checked mod {primes} primes on {grid_pts} grid points each; vertical planes {:?}; minimal; {:.2} s",
        super::input::design_text(&design),
        factors.len(),
        poly.degree().unwrap_or(0),
        planes.iter().map(|(k, f)| format!("{}=0 -> f{f}", om.unknowns()[*k])).collect::<Vec<_>>(),
        t.elapsed().as_secs_f64()
    ))
}

// ------------------------------------------------------------------------------------------
// Prime fields (own Montgomery arithmetic).

#[derive(Clone, Copy)]
struct Fp {
    p: u64,
    ninv: u64,
    r2: u64,
    one: u64,
}

impl Fp {
    fn new(p: u64) -> Fp {
        let mut x: u64 = 1;
        for _ in 0..7 {
            x = x.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(x)));
        }
        let r = ((1u128 << 64) % p as u128) as u64;
        let r2 = ((r as u128 * r as u128) % p as u128) as u64;
        Fp { p, ninv: x.wrapping_neg(), r2, one: r }
    }
    #[inline]
    fn redc(&self, t: u128) -> u64 {
        let m = (t as u64).wrapping_mul(self.ninv);
        let u = ((t + m as u128 * self.p as u128) >> 64) as u64;
        if u >= self.p {
            u - self.p
        } else {
            u
        }
    }
    #[inline]
    fn mul(&self, a: u64, b: u64) -> u64 {
        self.redc(a as u128 * b as u128)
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
    fn enc(&self, a: u64) -> u64 {
        self.mul(a % self.p, self.r2)
    }
    fn int(&self, n: &Integer) -> u64 {
        let r = Integer::from(n % self.p);
        let r = if r < 0 { r + self.p } else { r };
        self.enc(r.to_u64().unwrap_or(0))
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
    /// Square root of a nonzero square (Tonelli-Shanks), Montgomery in and out; None if not a
    /// square.
    fn sqrt(&self, a: u64) -> Option<u64> {
        let p = self.p;
        if self.pow(a, (p - 1) / 2) != self.one {
            return None;
        }
        let (mut q, mut s) = (p - 1, 0u32);
        while q % 2 == 0 {
            q /= 2;
            s += 1;
        }
        let mut zq = self.enc(2);
        while self.pow(zq, (p - 1) / 2) == self.one {
            zq = self.add(zq, self.one);
        }
        let (mut m, mut c, mut t, mut r) = (s, self.pow(zq, q), self.pow(a, q), self.pow(a, (q + 1) / 2));
        while t != self.one {
            let mut i = 0;
            let mut t2 = t;
            while t2 != self.one {
                t2 = self.mul(t2, t2);
                i += 1;
            }
            let mut b = c;
            for _ in 0..(m - i - 1) {
                b = self.mul(b, b);
            }
            m = i;
            c = self.mul(b, b);
            t = self.mul(t, c);
            r = self.mul(r, b);
        }
        (self.mul(r, r) == a).then_some(r)
    }
}

/// Deterministic Miller-Rabin for 64-bit integers.
fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for sp in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        if n % sp == 0 {
            return n == sp;
        }
    }
    let (mut d, mut s) = (n - 1, 0);
    while d % 2 == 0 {
        d /= 2;
        s += 1;
    }
    let mulm = |a: u64, b: u64| ((a as u128 * b as u128) % n as u128) as u64;
    let powm = |mut a: u64, mut e: u64| {
        let mut r = 1u64;
        while e > 0 {
            if e & 1 == 1 {
                r = mulm(r, a);
            }
            a = mulm(a, a);
            e >>= 1;
        }
        r
    };
    'w: for a in [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        let mut x = powm(a, d);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = mulm(x, x);
            if x == n - 1 {
                continue 'w;
            }
        }
        return false;
    }
    true
}

// ------------------------------------------------------------------------------------------
// Univariate polynomials mod p (plain residues, low to high), for Rabin's test.

fn trim(a: &mut Vec<u64>) {
    while a.last() == Some(&0) {
        a.pop();
    }
}
fn pmul(fp: &Fp, a: &[u64], b: &[u64]) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0u64; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] = fp.add(out[i + j], fp.mul(x, y));
        }
    }
    trim(&mut out);
    out
}
fn prem(fp: &Fp, a: &[u64], m: &[u64]) -> Vec<u64> {
    let mut r = a.to_vec();
    trim(&mut r);
    let n = m.len() - 1;
    let li = fp.inv(m[n]);
    while r.len() > n {
        let top = r.pop().unwrap_or(0);
        let q = fp.mul(top, li);
        let sh = r.len() - n;
        for i in 0..n {
            r[sh + i] = fp.sub(r[sh + i], fp.mul(q, m[i]));
        }
        trim(&mut r);
    }
    r
}
fn pgcd(fp: &Fp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    trim(&mut a);
    trim(&mut b);
    while !b.is_empty() {
        let r = prem(fp, &a, &b);
        a = b;
        b = r;
    }
    a
}
fn ppowmod(fp: &Fp, base: &[u64], mut e: u64, m: &[u64]) -> Vec<u64> {
    let mut r = vec![fp.one];
    let mut b = prem(fp, base, m);
    while e > 0 {
        if e & 1 == 1 {
            r = prem(fp, &pmul(fp, &r, &b), m);
        }
        b = prem(fp, &pmul(fp, &b, &b), m);
        e >>= 1;
    }
    r
}
/// Rabin: f (degree n >= 1, nonzero leading coefficient mod p) is irreducible over F_p.
fn rabin(fp: &Fp, f: &[u64]) -> bool {
    let mut f = f.to_vec();
    trim(&mut f);
    let n = f.len().saturating_sub(1);
    if n == 0 {
        return false;
    }
    let x = vec![0, fp.one];
    let mut frob = vec![x.clone()];
    for i in 1..=n {
        let nx = ppowmod(fp, &frob[i - 1], fp.p, &f);
        frob.push(nx);
    }
    if prem(fp, &frob[n], &f) != prem(fp, &x, &f) {
        return false;
    }
    let mut m = n;
    let mut r = 2;
    let mut primes = Vec::new();
    while r * r <= m {
        if m % r == 0 {
            primes.push(r);
            while m % r == 0 {
                m /= r;
            }
        }
        r += 1;
    }
    if m > 1 {
        primes.push(m);
    }
    for r in primes {
        let mut h = frob[n / r].clone();
        h.resize(h.len().max(2), 0);
        h[1] = fp.sub(h[1], fp.one);
        trim(&mut h);
        if pgcd(fp, &f, &h).len() != 1 {
            return false;
        }
    }
    true
}

/// p with all variables but `var` fixed at `point`: integer coefficients in var (low to high).
fn specialise(p: &MPoly, var: usize, point: &[i64]) -> Result<Vec<Integer>, VerifyError> {
    let n = p.degree_in(var).unwrap_or(0) as usize;
    let mut out = vec![Integer::new(); n + 1];
    for (e, c) in p.terms() {
        if *c.denom() != 1 {
            return Err(inv("non-integer coefficient"));
        }
        let mut t = Integer::from(c.numer());
        for (i, &k) in e.iter().enumerate() {
            if i != var && k > 0 {
                t *= Integer::from(point[i]).pow(k);
            }
        }
        out[e[var] as usize] += t;
    }
    Ok(out)
}
fn to_fp(fp: &Fp, c: &[Integer]) -> Vec<u64> {
    let mut v: Vec<u64> = c.iter().map(|x| fp.int(x)).collect();
    trim(&mut v);
    v
}

fn check_irreducible(f: &MPoly, w: &Value) -> Result<(), VerifyError> {
    let x = as_u64(field(w, "main_var")?, "main_var")? as usize;
    let ints = |v: &Value, what: &str| -> Result<Vec<i64>, VerifyError> {
        let a = as_arr(v, what)?;
        let out: Vec<i64> = a.iter().filter_map(|e| e.as_i64()).collect();
        if out.len() != 3 || a.len() != 3 {
            return Err(mal(format!("{what}: three integers expected")));
        }
        Ok(out)
    };
    if x >= 3 {
        return Err(mal("main_var out of range"));
    }
    let point = ints(field(w, "point")?, "point")?;
    let p = as_u64(field(w, "prime")?, "prime")?;
    if !is_prime(p) || p < 3 {
        return Err(inv(format!("{p} is not an odd prime")));
    }
    let fp = Fp::new(p);
    let deg = f.degree_in(x).unwrap_or(0) as usize;
    let uni = specialise(f, x, &point)?;
    if uni.len() != deg + 1 || fp.int(&uni[deg]) == 0 {
        return Err(inv("the specialisation loses degree (mod p)"));
    }
    if !rabin(&fp, &to_fp(&fp, &uni)) {
        return Err(inv(format!("the specialisation is not irreducible mod {p}")));
    }
    // content 1 in x
    let coeffs = f.coeffs_in(x);
    if let Some(j) = field(w, "constant_coefficient")?.as_u64() {
        let c = coeffs.get(j as usize).ok_or_else(|| inv("constant_coefficient out of range"))?;
        if c.is_zero() || !c.is_constant() {
            return Err(inv("the named coefficient is not a nonzero constant"));
        }
        return Ok(());
    }
    let steps = bounded_list(field(w, "content_steps")?, "content_steps")?;
    for y in (0..3).filter(|&y| y != x) {
        if coeffs.iter().all(|c| c.degree_in(y).unwrap_or(0) == 0) {
            continue; // all coefficients free of y: the content is too
        }
        let mut shown = false;
        for s in steps.iter().filter(|s| s.get("var").and_then(|v| v.as_u64()) == Some(y as u64)) {
            let pt = ints(field(s, "point")?, "point")?;
            let pr = as_u64(field(s, "prime")?, "prime")?;
            let k = as_u64(field(s, "keeper")?, "keeper")? as usize;
            if !is_prime(pr) || pr < 3 {
                return Err(inv(format!("{pr} is not an odd prime")));
            }
            let fq = Fp::new(pr);
            let keeper = coeffs.get(k).filter(|c| !c.is_zero()).ok_or_else(|| inv("keeper is not a nonzero coefficient"))?;
            let kd = keeper.degree_in(y).unwrap_or(0) as usize;
            let ku = specialise(keeper, y, &pt)?;
            if ku.len() != kd + 1 || fq.int(&ku[kd]) == 0 {
                continue;
            }
            let mut g: Vec<u64> = Vec::new();
            for c in coeffs.iter().filter(|c| !c.is_zero()) {
                let u = to_fp(&fq, &specialise(c, y, &pt)?);
                g = if g.is_empty() { u } else { pgcd(&fq, &g, &u) };
            }
            if g.len() == 1 {
                shown = true;
                break;
            }
        }
        if !shown {
            return Err(inv(format!("content 1 in var {x} not shown for var {y}")));
        }
    }
    Ok(())
}

// ------------------------------------------------------------------------------------------
// Dominant components.

/// f(u1, u2, u3) -> f(a, b + s, b - s) with s^2 = 3C, integer primitive.
fn abc_form(f: &MPoly) -> Result<MPoly, VerifyError> {
    let (a, b, s) = (MPoly::var(4, 0), MPoly::var(4, 1), MPoly::var(4, 3));
    let q = f.compose(&[a, &b + &s, &b - &s]);
    let mut out = MPoly::zero(3);
    for (e, c) in q.terms() {
        if e[3] % 2 == 1 {
            return Err(inv("factor is not even in c"));
        }
        let k = e[3] / 2;
        out.add_term(vec![e[0], e[1], e[2] + k], Rational::from(c * Integer::from(3).pow(k)));
    }
    Ok(out.primitive_part())
}

/// (degree in the sphere variables, L1 norm) per power of z.
type Prof = Vec<Option<(u32, Integer)>>;

fn prof_of(p: &MPoly) -> Prof {
    let mut out: Prof = vec![None; p.degree_in(0).unwrap_or(0) as usize + 1];
    for (e, c) in p.terms() {
        let d = e[1] + e[2] + e[3];
        let n = Integer::from(c.numer().abs_ref());
        let slot = &mut out[e[0] as usize];
        *slot = Some(match slot.take() {
            None => (d, n),
            Some((d0, n0)) => (d0.max(d), n0 + n),
        });
    }
    out
}
fn add_into(slot: &mut Option<(u32, Integer)>, v: Option<(u32, Integer)>) {
    if let Some((d, n)) = v {
        *slot = Some(match slot.take() {
            None => (d, n),
            Some((d0, n0)) => (d0.max(d), n0 + n),
        });
    }
}
fn mulb(a: &Option<(u32, Integer)>, b: &Option<(u32, Integer)>) -> Option<(u32, Integer)> {
    match (a, b) {
        (Some((d1, n1)), Some((d2, n2))) => Some((d1 + d2, Integer::from(n1 * n2))),
        _ => None,
    }
}
fn prof_mul(a: &Prof, b: &Prof) -> Prof {
    let mut out: Prof = vec![None; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            add_into(&mut out[i + j], mulb(x, y));
        }
    }
    out
}

/// e, degree bounds of R_0..R_2, and the bound on |coefficients| of NF(R_i).
fn bounds(f_abc: &MPoly, sys: &DkpSystem) -> Result<(u32, [u32; 3], Integer), VerifyError> {
    let one: Prof = vec![Some((0, Integer::from(1)))];
    let pf: Vec<Prof> = sys.f.iter().map(prof_of).collect();
    let maxe = [f_abc.degree_in(0).unwrap_or(0), f_abc.degree_in(1).unwrap_or(0), 2 * f_abc.degree_in(2).unwrap_or(0)];
    let pows: Vec<Vec<Prof>> = (0..3)
        .map(|i| {
            let mut v = vec![one.clone()];
            for k in 1..=maxe[i] as usize {
                let n = prof_mul(&v[k - 1], &pf[i]);
                v.push(n);
            }
            v
        })
        .collect();
    let mut g: Prof = Vec::new();
    for (e, c) in f_abc.terms() {
        let t = prof_mul(&prof_mul(&pows[0][e[0] as usize], &pows[1][e[1] as usize]), &pows[2][2 * e[2] as usize]);
        if g.len() < t.len() {
            g.resize(t.len(), None);
        }
        let cn = Some((0u32, Integer::from(c.numer().abs_ref())));
        for (m, x) in t.iter().enumerate() {
            add_into(&mut g[m], mulb(x, &cn));
        }
    }
    while matches!(g.last(), Some(None)) {
        g.pop();
    }
    let dp = prof_of(&sys.jac_det);
    if dp.len() != 4 || dp[3].is_none() {
        return Err(inv("D is not cubic in z"));
    }
    let e = (g.len() as u32).saturating_sub(3);
    let d3pow = |k: u32| dp[3].as_ref().map(|(d, n)| (d * k, Integer::from(n.pow(k))));
    let mut r: [Option<(u32, Integer)>; 3] = [None, None, None];
    let (mut a, mut b, mut c): (Option<(u32, Integer)>, Option<(u32, Integer)>, Option<(u32, Integer)>) =
        (Some((0, Integer::from(1))), None, None);
    for (m, gm) in g.iter().enumerate() {
        let m = m as u32;
        if m < 2 {
            add_into(&mut r[m as usize], mulb(gm, &d3pow(e)));
            continue;
        }
        if m > 2 {
            let mut na = mulb(&dp[3], &b);
            add_into(&mut na, mulb(&dp[2], &a));
            let mut nb = mulb(&dp[3], &c);
            add_into(&mut nb, mulb(&dp[1], &a));
            let nc = mulb(&dp[0], &a);
            a = na;
            b = nb;
            c = nc;
        }
        let k = mulb(gm, &d3pow(e + 2 - m));
        add_into(&mut r[2], mulb(&k, &a));
        add_into(&mut r[1], mulb(&k, &b));
        add_into(&mut r[0], mulb(&k, &c));
    }
    let mut degs = [0u32; 3];
    let mut bound = Integer::new();
    for i in 0..3 {
        if let Some((d, n)) = &r[i] {
            degs[i] = *d;
            let nf = Integer::from(3).pow(d / 2) * n;
            bound = bound.max(nf);
        }
    }
    Ok((e, degs, bound))
}

fn flip(p: &MPoly, vars: &[usize]) -> MPoly {
    MPoly::from_terms(
        p.nvars(),
        p.terms().map(|(e, c)| {
            let s: u32 = vars.iter().map(|&v| e[v]).sum();
            (e.clone(), if s % 2 == 1 { Rational::from(-c) } else { c.clone() })
        }),
    )
}
fn sign_of(a: &MPoly, b: &MPoly) -> Option<i32> {
    if a == b {
        Some(1)
    } else if *a == -b.clone() {
        Some(-1)
    } else {
        None
    }
}

/// Parity (0/1) of each R_i in each sphere variable, from sign symmetries checked here.
fn parities(sys: &DkpSystem, e: u32) -> Result<[[u32; 3]; 3], VerifyError> {
    let d = &sys.jac_det;
    let d3 = d.coeffs_in(0).pop().ok_or_else(|| inv("D = 0"))?;
    let mut out = [[0u32; 3]; 3];
    for k in 1..4 {
        let sym = |vs: &[usize]| {
            flip(&sys.f[0], vs) == sys.f[0]
                && flip(&sys.f[1], vs) == sys.f[1]
                && sign_of(&flip(&sys.f[2], vs), &sys.f[2]).is_some()
                && sign_of(&flip(d, vs), d).is_some()
        };
        let with_z = if sym(&[k]) {
            false
        } else if sym(&[0, k]) {
            true
        } else {
            return Err(inv(format!("no sign symmetry in variable {k}: grid reduction not available")));
        };
        let eps = sign_of(&flip(&d3, &[k]), &d3).ok_or_else(|| inv("d3 neither even nor odd"))?;
        let s = if eps < 0 && e % 2 == 1 { -1 } else { 1 };
        for (i, row) in out.iter_mut().enumerate() {
            let sign = if with_z && i % 2 == 1 { -s } else { s };
            row[k - 1] = u32::from(sign < 0);
        }
    }
    Ok(out)
}

/// z-coefficient polynomials of p in the sphere variables, mod p (Montgomery).
struct Zc {
    by_z: Vec<Vec<([u32; 3], u64)>>,
}
impl Zc {
    fn new(fp: &Fp, p: &MPoly) -> Result<Zc, VerifyError> {
        let mut by_z = vec![Vec::new(); p.degree_in(0).unwrap_or(0) as usize + 1];
        for (e, c) in p.terms() {
            if *c.denom() != 1 {
                return Err(inv("non-integer coefficient in the system"));
            }
            by_z[e[0] as usize].push(([e[1], e[2], e[3]], fp.int(c.numer())));
        }
        Ok(Zc { by_z })
    }
    fn at(&self, fp: &Fp, pw: &[Vec<u64>]) -> Vec<u64> {
        self.by_z
            .iter()
            .map(|ts| {
                let mut s = 0;
                for (e, c) in ts {
                    let t = fp.mul(fp.mul(*c, pw[0][e[0] as usize]), fp.mul(pw[1][e[1] as usize], pw[2][e[2] as usize]));
                    s = fp.add(s, t);
                }
                s
            })
            .collect()
    }
}

/// Multiplication in F_p[z]/(z^3 + k2 z^2 + k1 z + k0).
fn cmul(fp: &Fp, k: &[u64; 3], a: &[u64; 3], b: &[u64; 3]) -> [u64; 3] {
    let mut t = [0u64; 5];
    for i in 0..3 {
        for j in 0..3 {
            t[i + j] = fp.add(t[i + j], fp.mul(a[i], b[j]));
        }
    }
    for top in [4usize, 3] {
        let c = t[top];
        for i in 0..3 {
            t[top - 3 + i] = fp.sub(t[top - 3 + i], fp.mul(c, k[i]));
        }
    }
    [t[0], t[1], t[2]]
}

/// Checks g = 0 in the cubic algebra over every point of the triangular grid of degree `delta`
/// mod p (x1 = sphere variable 1, solved from N; rows in variable 2, points in variable 3).
fn grid_mod_p(p: u64, f_abc: &MPoly, sys: &DkpSystem, delta: u32) -> Result<usize, VerifyError> {
    let fp = Fp::new(p);
    let fz: Vec<Zc> = sys.f.iter().map(|q| Zc::new(&fp, q)).collect::<Result<_, _>>()?;
    let dz = Zc::new(&fp, &sys.jac_det)?;
    let terms: Vec<([u32; 3], u64)> = f_abc.terms().map(|(e, c)| ([e[0], e[1], e[2]], fp.int(c.numer()))).collect();
    let da = f_abc.degree_in(0).unwrap_or(0) as usize;
    let db = f_abc.degree_in(1).unwrap_or(0) as usize;
    let dc = f_abc.degree_in(2).unwrap_or(0) as usize;
    let maxdeg = 16usize;
    let mut count = 0;
    for row in 0..=delta as u64 {
        let y = fp.enc(row + 2); // y = 1 would leave 1 - y^2 - w^2 = -w^2 only
        let need = delta as u64 - row + 1;
        let mut got = 0;
        let mut wi = 0u64;
        while got < need {
            wi += 1;
            if wi > 1_000_000 {
                return Err(inv("grid row cannot be filled"));
            }
            let w = fp.enc(wi);
            let rho = fp.sub(fp.sub(fp.one, fp.mul(y, y)), fp.mul(w, w));
            if rho == 0 {
                continue;
            }
            let Some(x) = fp.sqrt(rho) else { continue };
            let q = [x, y, w];
            let pw: Vec<Vec<u64>> = q
                .iter()
                .map(|&v| {
                    let mut t = vec![fp.one; maxdeg + 1];
                    for i in 1..=maxdeg {
                        t[i] = fp.mul(t[i - 1], v);
                    }
                    t
                })
                .collect();
            let d0 = dz.at(&fp, &pw);
            if d0[3] == 0 {
                continue;
            }
            let li = fp.inv(d0[3]);
            let k = [fp.mul(d0[0], li), fp.mul(d0[1], li), fp.mul(d0[2], li)];
            let elt = |c: &[u64]| -> [u64; 3] {
                // c0 + c1 z + c2 z^2 (degree <= 2 in z)
                let mut v = [0u64; 3];
                for (i, &ci) in c.iter().enumerate() {
                    v[i] = ci;
                }
                v
            };
            let fv: Vec<[u64; 3]> = fz.iter().map(|z| elt(&z.at(&fp, &pw))).collect();
            let cc = cmul(&fp, &k, &fv[2], &fv[2]);
            // powers, then sum of terms (plain, not Horner: an independent evaluation order)
            let powers = |base: &[u64; 3], n: usize| {
                let mut v = vec![[fp.one, 0, 0]];
                for i in 1..=n {
                    let nx = cmul(&fp, &k, &v[i - 1], base);
                    v.push(nx);
                }
                v
            };
            let (pa, pb, pc) = (powers(&fv[0], da), powers(&fv[1], db), powers(&cc, dc));
            let mut acc = [0u64; 3];
            for (e, c) in &terms {
                let t = cmul(&fp, &k, &cmul(&fp, &k, &pa[e[0] as usize], &pb[e[1] as usize]), &pc[e[2] as usize]);
                for i in 0..3 {
                    acc[i] = fp.add(acc[i], fp.mul(*c, t[i]));
                }
            }
            if acc != [0, 0, 0] {
                return Err(inv(format!("mod {p}: the factor does not vanish on V at grid row {row}, w = {wi}")));
            }
            got += 1;
            count += 1;
        }
    }
    Ok(count)
}

fn check_dominant(sys: &DkpSystem, factors: &[MPoly], d: &Value) -> Result<(usize, usize, usize), VerifyError> {
    if sys.f.iter().chain([&sys.jac_det]).any(|p| p.degree_in(1).is_none()) {
        return Err(inv("degenerate system"));
    }
    for p in sys.f.iter().chain([&sys.jac_det]) {
        if p.terms().any(|(e, _)| e.iter().any(|&k| k > 16)) {
            return Err(inv("system degree beyond the checker's tables"));
        }
    }
    if sys.f.iter().any(|p| p.degree_in(0).unwrap_or(0) > 2) {
        return Err(inv("F of degree > 2 in z: not supported by this checker"));
    }
    let i = as_u64(field(d, "factor")?, "dominant.factor")? as usize;
    let f = factors.get(i).ok_or_else(|| mal("dominant.factor out of range"))?;
    let f_abc = abc_form(f)?;
    let (e, degs, bound) = bounds(&f_abc, sys)?;
    let par = parities(sys, e)?;
    let delta = (0..3).map(|i| degs[i].saturating_sub(par[i].iter().sum::<u32>()) / 2).max().unwrap_or(0);
    // recorded values must match (a tampered record is rejected)
    let b = field(d, "bounds")?;
    if as_u64(field(b, "lc_exponent")?, "lc_exponent")? != e as u64 {
        return Err(inv(format!("recorded lc_exponent differs from the recomputed {e}")));
    }
    if as_str(field(b, "coefficient_bound")?, "coefficient_bound")? != bound.to_string() {
        return Err(inv("recorded coefficient_bound differs from the recomputed bound"));
    }
    if as_u64(field(d, "grid_degree")?, "grid_degree")? != delta as u64 {
        return Err(inv(format!("recorded grid_degree differs from the recomputed {delta}")));
    }
    let primes: Vec<u64> = bounded_list(field(d, "primes")?, "primes")?.iter().map(|p| as_u64(p, "prime")).collect::<Result<_, _>>()?;
    let mut prod = Integer::from(1);
    for (k, &p) in primes.iter().enumerate() {
        if !is_prime(p) || p < 1 << 20 || primes[..k].contains(&p) {
            return Err(inv(format!("{p}: not a distinct prime >= 2^20")));
        }
        prod *= p;
    }
    if prod <= bound {
        return Err(inv(format!("the product of the primes ({} bits) does not exceed the coefficient bound ({} bits)", prod.significant_bits(), bound.significant_bits())));
    }
    use rayon::prelude::*;
    let counts: Vec<usize> = primes.par_iter().map(|&p| grid_mod_p(p, &f_abc, sys, delta)).collect::<Result<_, _>>()?;
    Ok((i, primes.len(), counts.first().copied().unwrap_or(0)))
}

// ------------------------------------------------------------------------------------------
// Vertical components.

fn strip(mut p: MPoly, var: usize) -> MPoly {
    while !p.is_zero() && p.eval_var(var, &Rational::new()).is_zero() {
        p = MPoly::from_terms(
            p.nvars(),
            p.terms().map(|(e, c)| {
                let mut f = e.clone();
                f[var] -= 1;
                (f, c.clone())
            }),
        );
    }
    p
}

/// (plane variable, factor) pairs, re-derived and checked.
fn check_vertical(sys: &DkpSystem, factors: &[MPoly], v: &Value) -> Result<Vec<(usize, usize)>, VerifyError> {
    let names = sys.om.unknowns();
    let zero = Rational::new();
    let cap = |k: usize| {
        let j = if k == 1 { 2 } else { 1 };
        (sys.n.eval_var(k, &zero), j)
    };
    let planes: Vec<usize> = (1..4)
        .filter(|&k| {
            let (nk, j) = cap(k);
            sys.jac_det.eval_var(k, &zero).rem_monic(&nk, j).is_zero()
        })
        .collect();
    let x1 = (1..4).find(|k| !planes.contains(k)).ok_or_else(|| inv("all sphere variables are planes"))?;
    let mut rho = MPoly::one(4);
    for k in (1..4).filter(|&k| k != x1) {
        rho = &rho - &(&MPoly::var(4, k) * &MPoly::var(4, k));
    }
    let mut g = MPoly::zero(4);
    for dj in sys.jac_det.coeffs_in(0) {
        let mut c = dj.rem_monic(&sys.n, x1);
        for &t in &planes {
            c = strip(c, t);
        }
        if c.is_zero() {
            continue;
        }
        let cs = c.coeffs_in(x1);
        let al = cs.first().cloned().unwrap_or_else(|| MPoly::zero(4));
        let be = cs.get(1).cloned().unwrap_or_else(|| MPoly::zero(4));
        let r = &(&al * &al) - &(&rho * &(&be * &be));
        g = if g.is_zero() { r } else { g.gcd(&r) };
    }
    if g.is_zero() || !g.is_constant() {
        return Err(inv("the coefficients of D may vanish together on a curve outside the planes"));
    }
    let recorded = bounded_list(field(v, "planes")?, "vertical.planes")?;
    if recorded.len() != planes.len() {
        return Err(inv(format!("vertical planes: recorded {}, found {}", recorded.len(), planes.len())));
    }
    let mut out = Vec::new();
    for &k in &planes {
        let rec = recorded
            .iter()
            .find(|r| r.get("variable").and_then(|s| s.as_str()) == Some(names[k]))
            .ok_or_else(|| inv(format!("plane {} = 0 not covered in the certificate", names[k])))?;
        let i = as_u64(field(rec, "factor")?, "plane factor")? as usize;
        let f = factors.get(i).ok_or_else(|| mal("plane factor out of range"))?;
        let f_abc = abc_form(f)?;
        let (nk, j) = cap(k);
        let red = |p: &MPoly| p.eval_var(k, &zero).rem_monic(&nk, j);
        let (f1, f2, f3) = (red(&sys.f[0]), red(&sys.f[1]), red(&sys.f[2]));
        let cc = (&f3 * &f3).rem_monic(&nk, j);
        // sum of terms with reduced powers (independent of the producer's Horner)
        let pw = |b: &MPoly, n: u32| {
            let mut v = vec![MPoly::one(4)];
            for i in 1..=n as usize {
                let nx = (&v[i - 1] * b).rem_monic(&nk, j);
                v.push(nx);
            }
            v
        };
        let (pa, pb, pc) = (
            pw(&f1, f_abc.degree_in(0).unwrap_or(0)),
            pw(&f2, f_abc.degree_in(1).unwrap_or(0)),
            pw(&cc, f_abc.degree_in(2).unwrap_or(0)),
        );
        let mut acc = MPoly::zero(4);
        for (e, c) in f_abc.terms() {
            let t = (&(&pa[e[0] as usize] * &pb[e[1] as usize]).rem_monic(&nk, j) * &pc[e[2] as usize]).rem_monic(&nk, j);
            acc = &acc + &t.scale(c);
        }
        if !acc.is_zero() {
            return Err(inv(format!("factor {i} does not vanish on the vertical component over {} = 0", names[k])));
        }
        out.push((k, i));
    }
    Ok(out)
}

// ------------------------------------------------------------------------------------------
// Surface witnesses.

type Uq = Vec<Rational>;
fn umul(a: &Uq, b: &Uq) -> Uq {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut o = vec![Rational::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            o[i + j] += Rational::from(x * y);
        }
    }
    o
}
fn uadd(a: &Uq, b: &Uq, neg: bool) -> Uq {
    (0..a.len().max(b.len()))
        .map(|i| {
            let x = a.get(i).cloned().unwrap_or_default();
            let y = b.get(i).cloned().unwrap_or_default();
            if neg {
                x - y
            } else {
                x + y
            }
        })
        .collect()
}
/// Determinant by elimination-free expansion along the first row (4x4: small).
fn udet(m: &[Vec<Uq>]) -> Uq {
    if m.len() == 1 {
        return m[0][0].clone();
    }
    let mut acc = Vec::new();
    for c in 0..m.len() {
        let minor: Vec<Vec<Uq>> = m[1..].iter().map(|r| r.iter().enumerate().filter(|(j, _)| *j != c).map(|(_, x)| x.clone()).collect()).collect();
        acc = uadd(&acc, &umul(&m[0][c], &udet(&minor)), c % 2 == 1);
    }
    acc
}
fn urem(a: &Uq, m: &Uq) -> Uq {
    let mut r = a.clone();
    let n = m.len() - 1;
    while r.len() > n {
        let top = r.pop().unwrap_or_default();
        let q = Rational::from(&top / &m[n]);
        let sh = r.len() - n;
        for i in 0..n {
            r[sh + i] -= Rational::from(&q * &m[i]);
        }
    }
    r
}
fn at_q(p: &MPoly, q: &[Rational; 3]) -> Uq {
    let mut o = vec![Rational::new(); p.degree_in(0).unwrap_or(0) as usize + 1];
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for k in 0..3 {
            t *= Rational::from(q[k].clone().pow(e[k + 1]));
        }
        o[e[0] as usize] += t;
    }
    o
}

/// Checks one witness; returns the factor it supports.
fn check_surface(sys: &DkpSystem, w: &Value, dom: usize, planes: &[(usize, usize)], nf: usize) -> Result<usize, VerifyError> {
    let i = as_u64(field(w, "factor")?, "surface.factor")? as usize;
    if i >= nf {
        return Err(mal("surface.factor out of range"));
    }
    let kind = as_str(field(w, "kind")?, "kind")?;
    let qv = as_arr(field(w, "q0")?, "q0")?;
    if qv.len() != 3 {
        return Err(mal("q0: three rationals"));
    }
    let q: Vec<Rational> = qv.iter().map(|s| as_str(s, "q0").and_then(|s| s.parse::<Rational>().map_err(|_| mal("q0: not a rational")))).collect::<Result<_, _>>()?;
    let q = [q[0].clone(), q[1].clone(), q[2].clone()];
    let rows = as_arr(field(w, "minor_rows")?, "minor_rows")?;
    let r: Vec<usize> = rows.iter().filter_map(|x| x.as_u64()).map(|x| x as usize).collect();
    if r.len() != 2 || r[0] >= 3 || r[1] >= 3 || r[0] == r[1] {
        return Err(mal("minor_rows: two distinct indices in 0..3"));
    }
    let polys = [&sys.n, &sys.jac_det, &sys.f[r[0]], &sys.f[r[1]]];
    let nq: Rational = q.iter().map(|c| Rational::from(c * c)).sum::<Rational>() - 1;
    if nq != 0 {
        return Err(inv("surface witness: q0 is not on the sphere"));
    }
    match kind {
        "dominant" => {
            if i != dom {
                return Err(inv("dominant witness for a factor that is not the dominant one"));
            }
            let d0 = at_q(&sys.jac_det, &q);
            if d0.len() != 4 || d0[3] == 0 {
                return Err(inv("dominant witness: d3(q0) = 0"));
            }
            let m: Vec<Vec<Uq>> = polys.iter().map(|p| (0..4).map(|v| at_q(&p.derivative(v), &q)).collect()).collect();
            let det = urem(&udet(&m), &d0);
            if det.iter().all(|c| *c == 0) {
                return Err(inv("dominant witness: the minor vanishes at every point above q0"));
            }
        }
        "plane" => {
            let &(k, fi) = planes
                .iter()
                .find(|(k, _)| q[*k - 1] == 0)
                .ok_or_else(|| inv("plane witness: q0 is on no vertical plane"))?;
            if fi != i {
                return Err(inv(format!("plane witness for factor {i}, but the plane over variable {k} is covered by factor {fi}")));
            }
            let z0: Rational = as_str(field(w, "z0")?, "z0")?.parse().map_err(|_| mal("z0: not a rational"))?;
            let pt = [z0, q[0].clone(), q[1].clone(), q[2].clone()];
            if sys.jac_det.eval(&pt) != 0 {
                return Err(inv("plane witness: D != 0"));
            }
            let m: Vec<Vec<Uq>> = polys.iter().map(|p| (0..4).map(|v| vec![p.derivative(v).eval(&pt)]).collect()).collect();
            if udet(&m).iter().all(|c| *c == 0) {
                return Err(inv("plane witness: the minor vanishes"));
            }
        }
        _ => return Err(mal(format!("unknown surface witness kind {kind:?}"))),
    }
    Ok(i)
}
