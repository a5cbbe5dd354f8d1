//! Certified irreducibility over Q of a multivariate integer polynomial, by specialisation.
//!
//! Argument (exact): let P in Z[x, y_1..y_k] have content 1 as a polynomial in x over
//! Q[y] and let y0 be an integer point with lc_x(P)(y0) != 0. If P(x, y0) is irreducible over Q,
//! then so is P: a factorisation P = G H with both factors of positive x-degree (content 1 forces
//! that) specialises to one of P(x, y0) with the same degrees, because the leading coefficients
//! multiply to lc_x(P)(y0) != 0. And P(x, y0) in Z[x] is irreducible over Q when it is
//! irreducible mod a prime p not dividing its leading coefficient (Rabin's test: x^(p^n) = x
//! mod f and gcd(x^(p^(n/r)) - x, f) = 1 for the primes r | n).
//!
//! Content 1 in x is shown by specialisation too: a common factor h(y) of the coefficients
//! c_j(y) would, after fixing all but one y-variable at an integer where one coefficient c_k
//! (the "keeper") keeps its degree in that variable, keep its own degree and divide the
//! univariate gcd of the specialised coefficients; its primitive part's leading coefficient
//! divides that of c_k, so for a prime p not dividing the latter the gcd mod p is not 1.
//! Contrapositive: gcd 1 mod such a p proves content degree 0 in that variable. (The keeper
//! must be one and the same coefficient for both conditions.)
//!
//! If no certificate is found the polynomial is *not* claimed irreducible (error).

pub use crate::cert::dv::{IrreducibilityWitness, ContentStep};
use crate::poly::modp::{upoly_gcd, upoly_powmod, upoly_trim, SplitMix, Zp};
use crate::poly::MPoly;
use rug::{Integer, Rational};



/// The irreducible factors (primitive) and one line per factor saying how it was certified.
/// Only the case "P itself is irreducible" is certified; otherwise an error is returned.
pub fn irreducible_factors(p: &MPoly) -> Result<(Vec<MPoly>, Vec<String>), String> {
    let why = certify_irreducible(p)?;
    Ok((vec![p.primitive_part()], vec![why]))
}

/// Values of the variables other than `x` and the specialised univariate integer polynomial.
fn specialise(p: &MPoly, x: usize, point: &[i64]) -> Vec<Integer> {
    let deg = p.degree_in(x).unwrap_or(0) as usize;
    let mut out = vec![Rational::from(0); deg + 1];
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for (i, &k) in e.iter().enumerate() {
            if i != x && k > 0 {
                { use rug::ops::Pow; t *= Rational::from(Integer::from(point[i]).pow(k)); }
            }
        }
        out[e[x] as usize] += t;
    }
    out.into_iter().map(|q| q.numer().clone()).collect()
}

fn to_mod(f: &Zp, c: &[Integer]) -> Vec<u64> {
    let mut v: Vec<u64> = c.iter().map(|x| f.from_integer(x)).collect();
    upoly_trim(&mut v);
    v
}

/// Rabin's irreducibility test over F_p (f of degree >= 1, any leading coefficient != 0).
pub fn irreducible_mod_p(f: &Zp, poly: &[u64]) -> bool {
    let mut g = poly.to_vec();
    upoly_trim(&mut g);
    let n = g.len().saturating_sub(1);
    if n == 0 {
        return false;
    }
    if n == 1 {
        return true;
    }
    let inv = f.inv(g[n]);
    for c in g.iter_mut() {
        *c = f.mul(*c, inv);
    }
    // frob[i] = x^(p^i) mod g
    let mut frob = vec![vec![0u64, 1]];
    for i in 1..=n {
        let next = upoly_powmod(f, &frob[i - 1], f.p, &g);
        frob.push(next);
    }
    let mut xn = frob[n].clone();
    upoly_trim(&mut xn);
    if xn != vec![0, 1] {
        return false;
    }
    for r in prime_divisors(n) {
        let mut h = frob[n / r].clone();
        h.resize(h.len().max(2), 0);
        h[1] = f.sub(h[1], 1);
        upoly_trim(&mut h);
        if upoly_gcd(f, &g, &h).len() != 1 {
            return false;
        }
    }
    true
}

fn prime_divisors(mut n: usize) -> Vec<usize> {
    let mut out = Vec::new();
    let mut d = 2;
    while d * d <= n {
        if n % d == 0 {
            out.push(d);
            while n % d == 0 {
                n /= d;
            }
        }
        d += 1;
    }
    if n > 1 {
        out.push(n);
    }
    out
}

/// Shows that `p` (nonconstant) is irreducible over Q; returns a one-line certificate.
pub fn certify_irreducible(p: &MPoly) -> Result<String, String> {
    certify_irreducible_witness(p).map(|(s, _)| s)
}

/// As [`certify_irreducible`], with the re-checkable data.
pub fn certify_irreducible_witness(p: &MPoly) -> Result<(String, IrreducibilityWitness), String> {
    let nv = p.nvars();
    let used = p.vars_used();
    if used.is_empty() {
        return Err("a constant is not irreducible".into());
    }
    let mut rng = SplitMix(_seed(nv));
    // Try each variable as the main one.
    for &x in &used {
        let (content, constant_coefficient, content_steps) = match content_is_one(p, x, &mut rng) {
            Some(w) => w,
            None => continue,
        };
        let lc = p.coeffs_in(x).pop().unwrap_or_else(|| MPoly::zero(nv));
        for _attempt in 0..60 {
            let point: Vec<i64> = (0..nv).map(|i| if i == x { 0 } else { rng.below(41) as i64 - 20 }).collect();
            let rpoint: Vec<Rational> = point.iter().map(|&v| Rational::from(v)).collect();
            if lc.eval(&rpoint) == 0 {
                continue;
            }
            let uni = specialise(p, x, &point);
            for pr in small_primes(&mut rng).into_iter().take(40) {
                let f = Zp::new(pr);
                if f.from_integer(&uni[uni.len() - 1]) == 0 {
                    continue;
                }
                if irreducible_mod_p(&f, &to_mod(&f, &uni)) {
                    let text = format!(
                        "irreducible over Q: content 1 in var {x} ({content}); specialisation of the other variables at {:?} has degree {} in var {x} and is irreducible mod {pr} (Rabin test)",
                        point.iter().enumerate().filter(|(i, _)| *i != x).map(|(_, v)| *v).collect::<Vec<_>>(),
                        uni.len() - 1
                    );
                    let w = IrreducibilityWitness {
                        main_var: x,
                        point: point.clone(),
                        prime: pr,
                        degree: (uni.len() - 1) as u32,
                        constant_coefficient,
                        content_steps,
                    };
                    return Ok((text, w));
                }
            }
        }
    }
    Err("irreducibility over Q not certified (the polynomial may factor)".into())
}

const fn _seed(nv: usize) -> u64 {
    0x1_77ed_0000 + nv as u64
}

/// Primes between 1e5 and 1e6, random order (fast Rabin tests, plenty of them).
fn small_primes(rng: &mut SplitMix) -> Vec<u64> {
    let mut out = Vec::new();
    while out.len() < 40 {
        let c = 100_001 + 2 * rng.below(450_000);
        if crate::poly::modp::is_prime_u64(c) {
            out.push(c);
        }
    }
    out
}

/// Content of p in variable x over Q[other variables] is 1: returns a description, or None if
/// not shown.
/// Returns a description, the index of a constant coefficient if there is one, and the steps.
fn content_is_one(p: &MPoly, x: usize, rng: &mut SplitMix) -> Option<(String, Option<usize>, Vec<ContentStep>)> {
    let nv = p.nvars();
    let all = p.coeffs_in(x);
    if let Some(j) = all.iter().position(|c| !c.is_zero() && c.is_constant()) {
        return Some(("a coefficient in that variable is a nonzero constant".into(), Some(j), Vec::new()));
    }
    let index: Vec<usize> = (0..all.len()).filter(|&j| !all[j].is_zero()).collect();
    let coeffs: Vec<MPoly> = index.iter().map(|&j| all[j].clone()).collect();
    let mut steps = Vec::new();
    // For every other variable y used by the coefficients: the content has degree 0 in y.
    let others: Vec<usize> = p.vars_used().into_iter().filter(|&v| v != x).collect();
    for &y in &others {
        let mut shown = false;
        'tries: for _ in 0..40 {
            let point: Vec<i64> = (0..nv).map(|i| if i == x || i == y { 0 } else { rng.below(41) as i64 - 20 }).collect();
            let rpoint: Vec<Rational> = point.iter().map(|&v| Rational::from(v)).collect();
            // One coefficient (the keeper) whose y-leading coefficient survives the
            // specialisation, over Q and mod p: then a common factor of positive degree in y
            // would keep its degree and give a nontrivial gcd mod p.
            let lcs: Vec<Rational> = coeffs.iter().map(|c| c.coeffs_in(y).last().map(|t| t.eval(&rpoint)).unwrap_or_default()).collect();
            if lcs.iter().all(|v| *v == 0) {
                continue;
            }
            let unis: Vec<Vec<Integer>> = coeffs.iter().map(|c| specialise(c, y, &point)).collect();
            for pr in small_primes(rng).into_iter().take(10) {
                let f = Zp::new(pr);
                let Some(keeper) = lcs.iter().position(|v| *v != 0 && f.from_rational(v).map(|r| r != 0).unwrap_or(false)) else {
                    continue;
                };
                let mut g: Vec<u64> = Vec::new();
                for u in &unis {
                    let m = to_mod(&f, u);
                    g = if g.is_empty() { m } else { upoly_gcd(&f, &g, &m) };
                }
                if g.len() == 1 {
                    shown = true;
                    steps.push(ContentStep { var: y, point: point.clone(), prime: pr, keeper: index[keeper] });
                    break 'tries;
                }
            }
        }
        if !shown {
            return None;
        }
    }
    Some((format!("coefficients coprime after specialisation, variables {others:?}"), None, steps))
}
