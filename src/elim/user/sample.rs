//! Sampling the critical variety W = {f = 0, det(df/dx) = 0} of a user system over F_p along
//! random lines of parameter space, and the modular implicitization of its image from those
//! lines.
//!
//! Why lines and not points: on a random line a = a0 + t d the system {f(x, a0 + t d) = 0,
//! J(x, a0 + t d) = 0} in (x, t) is zero-dimensional, and the minimal polynomial E(t) of t in its
//! quotient ring (Groebner basis mod p, `user_gb`) has as roots exactly the t where the line
//! meets the projection of W. A generic line meets every hypersurface component of the
//! projection (also components whose points have positive-dimensional fibres in x: those are not
//! missed, unlike samplers that fix unknowns), and for the reduced DV polynomial P,
//! P(a0 + t d) = lambda * sqfree(E)(t): one line gives deg P linear equations on the coefficients
//! of P instead of the ~1 point a root-finding sampler gets, and needs no root over F_p. It needs
//! no structure of the system (linear in the parameters or not). Lines where the fibre is not
//! zero-dimensional, or where deg sqfree(E) drops, are non-generic and skipped.
//!
//! What this gives is only *probably* right (random lines and primes, a stable lift); the exact
//! checks are in `user_proof`.

use crate::elim::implicit::weighted_monomials;
use crate::poly::modp::{crt_step, nullspace, rational_reconstruct, upoly_gcd, upoly_roots, upoly_trim, ModPoly, PrimeStream, SplitMix, Zp};
use super::gb::{groebner, is_unit, is_zero_dimensional, min_poly_of_var, Budget, Fp, Poly, Ring};
use crate::poly::MPoly;
use rug::{Integer, Rational};

/// The critical system of a user system: the n equations and J = det(df/dx), all in the ring
/// (x_1..x_n, a_1..a_k).
#[derive(Clone, Debug)]
pub struct CriticalSystem {
    pub n: usize,
    pub k: usize,
    /// f_1..f_n, then J.
    pub polys: Vec<MPoly>,
}

/// The system restricted to the line a = a0 + t d, mod p, in the ring (x_1..x_n, t).
pub fn line_system(fl: &Zp, sys: &[ModPoly], n: usize, k: usize, a0: &[u64], d: &[u64]) -> Result<Vec<Poly<u64>>, String> {
    let ring = Ring::new(n + 1)?;
    let maxe = sys.iter().flat_map(|p| p.terms.iter().flat_map(|(e, _)| e[n..].iter().copied())).max().unwrap_or(0) as usize;
    // powers of L_j(t) = a0_j + d_j t
    let pw = line_powers(fl, &a0[..k], &d[..k], maxe);
    let mut out = Vec::with_capacity(sys.len());
    for p in sys {
        let mut terms: Vec<(u64, u64)> = Vec::new();
        for (e, c) in &p.terms {
            let mut u = vec![*c];
            for j in 0..k {
                let l = &pw[j][e[n + j] as usize];
                if l.len() > 1 || l[0] != 1 {
                    let mut prod = vec![0u64; u.len() + l.len() - 1];
                    for (a, &x) in u.iter().enumerate() {
                        for (b, &y) in l.iter().enumerate() {
                            prod[a + b] = fl.add(prod[a + b], fl.mul(x, y));
                        }
                    }
                    u = prod;
                }
            }
            let mut ex: Vec<u32> = e[..n].to_vec();
            ex.push(0);
            for (s, &c) in u.iter().enumerate() {
                if c != 0 {
                    ex[n] = s as u32;
                    terms.push((ring.encode(&ex).ok_or("degree above 255")?, c));
                }
            }
        }
        out.push(super::gb::from_terms(&Fp(*fl), terms));
    }
    Ok(out)
}

/// What one line gives: the square-free eliminant E(t) (monic, low to high; `[1]` when the line
/// misses the projection of W), or that the fibre is not zero-dimensional.
pub enum LineResult {
    Eliminant(Vec<u64>),
    NotZeroDimensional,
}

/// Groebner basis of the line system and the square-free minimal polynomial of t.
pub fn eliminant_on_line(fl: &Zp, sys: &[ModPoly], n: usize, k: usize, a0: &[u64], d: &[u64], budget: &Budget) -> Result<(LineResult, Vec<Poly<u64>>), String> {
    let ring = Ring::new(n + 1)?;
    let gens = line_system(fl, sys, n, k, a0, d)?;
    let gb = groebner(&ring, &Fp(*fl), &gens, budget)?;
    if is_unit(&gb) {
        return Ok((LineResult::Eliminant(vec![1]), gb));
    }
    if !is_zero_dimensional(&ring, &gb) {
        return Ok((LineResult::NotZeroDimensional, gb));
    }
    let e = min_poly_of_var(&ring, &Fp(*fl), &gb, n, 20_000, budget)?;
    Ok((LineResult::Eliminant(squarefree_mod_p(fl, &e)), gb))
}

/// e / gcd(e, e'), monic (char p is larger than any degree here).
pub fn squarefree_mod_p(fl: &Zp, e: &[u64]) -> Vec<u64> {
    let mut de: Vec<u64> = e.iter().enumerate().skip(1).map(|(i, &c)| fl.mul(c, i as u64 % fl.p)).collect();
    upoly_trim(&mut de);
    if de.is_empty() {
        return monic_u(fl, e);
    }
    let g = upoly_gcd(fl, e, &de);
    monic_u(fl, &crate::poly::modp::upoly_div_exact(fl, e, &g))
}

fn monic_u(fl: &Zp, e: &[u64]) -> Vec<u64> {
    let mut e = e.to_vec();
    upoly_trim(&mut e);
    match e.last() {
        Some(&l) => {
            let inv = fl.inv(l);
            e.iter().map(|&c| fl.mul(c, inv)).collect()
        }
        None => e,
    }
}

/// The critical system mod p (None when p divides a denominator).
pub fn reduce_system(fl: &Zp, sys: &CriticalSystem) -> Option<Vec<ModPoly>> {
    sys.polys.iter().map(|p| ModPoly::from_mpoly(fl, p)).collect()
}

fn random_line(fl: &Zp, rng: &mut SplitMix, k: usize) -> (Vec<u64>, Vec<u64>) {
    ((0..k).map(|_| rng.below(fl.p)).collect(), (0..k).map(|_| 1 + rng.below(fl.p - 1)).collect())
}

/// The lifted DV polynomial and what it cost.
#[derive(Clone, Debug)]
pub struct LineLift {
    /// Primitive integer polynomial in the k parameters (the constant 1 when no line meets the
    /// projection of W: no critical values, the critical part of the DV is empty).
    pub poly: MPoly,
    pub degree: u32,
    pub ansatz_size: usize,
    pub primes: usize,
    pub lines: usize,
    /// Random lines whose fibre was not zero-dimensional (skipped).
    pub skipped_lines: usize,
}

/// pw[j][e] = the coefficients in t of (a0_j + d_j t)^e mod p, for e <= maxe.
fn line_powers(fl: &Zp, a0: &[u64], d: &[u64], maxe: usize) -> Vec<Vec<Vec<u64>>> {
    a0.iter()
        .zip(d)
        .map(|(&a, &dj)| {
            let mut t = vec![vec![1u64]];
            for e in 1..=maxe {
                let prev = &t[e - 1];
                let mut next = vec![0u64; prev.len() + 1];
                for (i, &c) in prev.iter().enumerate() {
                    next[i] = fl.add(next[i], fl.mul(c, a));
                    next[i + 1] = fl.add(next[i + 1], fl.mul(c, dj));
                }
                t.push(next);
            }
            t
        })
        .collect()
}

/// The rows "P(a0 + t d) is proportional to E(t)" for one line: for each monomial m its
/// restriction M_m(t) (degree <= D); the rows are sum_m c_m (M_m[j] - e_j M_m[D]) = 0, j < D.
fn line_rows(fl: &Zp, monos: &[Vec<u32>], a0: &[u64], d: &[u64], e: &[u64], deg: usize) -> Vec<Vec<u64>> {
    let k = a0.len();
    let pw = line_powers(fl, a0, d, deg);
    let cols: Vec<Vec<u64>> = monos
        .iter()
        .map(|m| {
            let mut u = vec![1u64];
            for j in 0..k {
                let l = &pw[j][m[j] as usize];
                let mut prod = vec![0u64; u.len() + l.len() - 1];
                for (a, &x) in u.iter().enumerate() {
                    for (b, &y) in l.iter().enumerate() {
                        prod[a + b] = fl.add(prod[a + b], fl.mul(x, y));
                    }
                }
                u = prod;
            }
            u.resize(deg + 1, 0);
            u
        })
        .collect();
    (0..deg)
        .map(|j| cols.iter().map(|c| fl.sub(c[j], fl.mul(e[j], c[deg]))).collect())
        .collect()
}

/// The modular lift over random lines (see the module doc). `max_degree` bounds deg P. A line
/// with a larger eliminant degree than the first ones means those were not generic: the lift
/// starts again with another seed (three attempts).
pub fn lift_by_lines(sys: &CriticalSystem, max_degree: u32, seed: u64, budget: &Budget) -> Result<LineLift, String> {
    let f = |fl: &Zp, ms: &[ModPoly], a0: &[u64], d: &[u64]| -> Result<LineResult, String> {
        Ok(eliminant_on_line(fl, ms, sys.n, sys.k, a0, d, budget)?.0)
    };
    lift_with(sys, &f, max_degree, seed)
}

/// What a line contributes: the square-free polynomial in t whose roots are the line's points
/// on the hypersurface being implicitized.
pub type LineFn<'a> = dyn Fn(&Zp, &[ModPoly], &[u64], &[u64]) -> Result<LineResult, String> + 'a;

/// The lift of `lift_by_lines` for any per-line function (`sys.polys` are what it reads).
pub fn lift_with(sys: &CriticalSystem, line_fn: &LineFn<'_>, max_degree: u32, seed: u64) -> Result<LineLift, String> {
    let mut last_err = String::new();
    for attempt in 0..3u64 {
        match lift_attempt(sys, line_fn, max_degree, seed.wrapping_add(attempt.wrapping_mul(0x9e37_79b9))) {
            Ok(l) => return Ok(l),
            Err(Attempt::Retry(e)) => last_err = e,
            Err(Attempt::Fail(e)) => return Err(e),
        }
    }
    Err(last_err)
}

enum Attempt {
    Retry(String),
    Fail(String),
}

impl From<String> for Attempt {
    fn from(e: String) -> Self {
        Attempt::Fail(e)
    }
}

impl From<&str> for Attempt {
    fn from(e: &str) -> Self {
        Attempt::Fail(e.to_string())
    }
}

#[allow(clippy::too_many_lines)]
fn lift_attempt(sys: &CriticalSystem, line_fn: &LineFn<'_>, max_degree: u32, seed: u64) -> Result<LineLift, Attempt> {
    let k = sys.k;
    let mut rng = SplitMix(seed);
    let mut primes = PrimeStream::new();
    let mut lines = 0usize;
    let mut skipped = 0usize;
    // 1. the degree: the largest square-free eliminant degree on a few lines of a first prime
    let mut deg = 0usize;
    let mut first = None;
    while first.is_none() {
        let p = primes.next().ok_or("ran out of primes")?;
        let fl = Zp::new(p);
        let Some(ms) = reduce_system(&fl, sys) else { continue };
        let mut ok = 0;
        let mut tries = 0;
        while ok < 3 {
            tries += 1;
            if tries > 12 {
                return Err(Attempt::Fail(
                    "the system restricted to random lines of parameter space is not zero-dimensional: \
                     the generic fibre of {f = 0, det(df/dx) = 0} over the parameters is positive-dimensional"
                        .into(),
                ));
            }
            let (a0, d) = random_line(&fl, &mut rng, k);
            lines += 1;
            match line_fn(&fl, &ms, &a0, &d)? {
                LineResult::Eliminant(e) => {
                    deg = deg.max(e.len() - 1);
                    ok += 1;
                }
                LineResult::NotZeroDimensional => skipped += 1,
            }
        }
        first = Some(p);
    }
    if deg == 0 {
        return Ok(LineLift { poly: MPoly::one(k), degree: 0, ansatz_size: 1, primes: 1, lines, skipped_lines: skipped });
    }
    if deg as u32 > max_degree {
        return Err(Attempt::Fail(format!("the DV has degree {deg} > {max_degree} (the limit)")));
    }
    let weights = vec![1u32; k];
    let monos = weighted_monomials(&weights, deg as u32);
    let nm = monos.len();
    // 2. kernel per prime, lift
    let mut primes = PrimeStream::new();
    let mut residues: Vec<Integer> = Vec::new();
    let mut modulus = Integer::from(1);
    let mut j0 = usize::MAX;
    let mut used = 0usize;
    let mut last: Option<Vec<Rational>> = None;
    let mut failures = 0usize;
    for p in primes.by_ref() {
        if used > 200 || failures > 20 {
            break;
        }
        let fl = Zp::new(p);
        let Some(ms) = reduce_system(&fl, sys) else { continue };
        let mut rows: Vec<Vec<u64>> = Vec::new();
        let mut attempts = 0;
        let mut raised = None;
        // At least deg + 2 lines: fewer lines lie on a curve of degree <= deg (their product
        // times anything), which would satisfy every row. With >= deg + 1 lines, two of which
        // meet (always, for two parameters), a solution Q has Q = c P on each line with one c
        // (compare at the meeting points), so Q - c P vanishes on all lines and is 0.
        let want_lines = (deg + 2).max((nm + 8).div_ceil(deg));
        let mut good_lines = 0usize;
        while good_lines < want_lines && attempts < 4 * want_lines + 16 {
            attempts += 1;
            let (a0, d) = random_line(&fl, &mut rng, k);
            lines += 1;
            match line_fn(&fl, &ms, &a0, &d)? {
                LineResult::Eliminant(e) if e.len() - 1 == deg => {
                    rows.extend(line_rows(&fl, &monos, &a0, &d, &e, deg));
                    good_lines += 1;
                }
                LineResult::Eliminant(e) if e.len() - 1 > deg => {
                    raised = Some(e.len() - 1);
                    break;
                }
                LineResult::Eliminant(_) => {}
                LineResult::NotZeroDimensional => skipped += 1,
            }
        }
        if let Some(dnew) = raised {
            // the first lines were not generic: start again with the larger degree
            return Err(Attempt::Retry(format!("eliminant degrees {deg} on the first lines, then {dnew}: no generic lines found")));
        }
        let nrows = rows.len();
        let ns = nullspace(&fl, rows, nm);
        if std::env::var("RPS3_DEBUG_LIFT").is_ok() {
            eprintln!("lift: prime {p}: {nrows} rows, kernel dimension {}", ns.len());
        }
        if ns.len() != 1 {
            failures += 1;
            continue;
        }
        let v = &ns[0];
        if j0 == usize::MAX {
            j0 = v.iter().rposition(|&x| x != 0).ok_or("zero kernel vector")?;
            residues = vec![Integer::new(); nm];
        }
        if v[j0] == 0 {
            failures += 1;
            continue;
        }
        let inv = fl.inv(v[j0]);
        for (r, &x) in residues.iter_mut().zip(v) {
            *r = crt_step(r, &modulus, fl.mul(x, inv), p);
        }
        modulus *= p;
        used += 1;
        let rec: Option<Vec<Rational>> = residues.iter().map(|r| rational_reconstruct(r, &modulus)).collect();
        if std::env::var("RPS3_DEBUG_LIFT").is_ok() {
            eprintln!("lift: {used} primes, reconstruction {}", if rec.is_some() { "found" } else { "not yet" });
        }
        match rec {
            Some(rec) if last.as_ref() == Some(&rec) => {
                let poly = MPoly::from_terms(k, monos.iter().cloned().zip(rec)).primitive_part();
                return Ok(LineLift { poly, degree: deg as u32, ansatz_size: nm, primes: used, lines, skipped_lines: skipped });
            }
            Some(rec) => last = Some(rec),
            None => last = None,
        }
    }
    Err(Attempt::Fail("the modular lift over random lines did not stabilise (no one-dimensional kernel or no stable reconstruction)".into()))
}

/// Up to `max` points of W over F_p (coordinates x then a), found on random lines: an F_p root
/// t0 of the eliminant, then the remaining coordinates one at a time (minimal polynomial of the
/// next unknown in the quotient, an F_p root, added as a linear equation). Every point returned
/// is checked to satisfy all equations mod p.
pub fn points_of_w(fl: &Zp, sys: &CriticalSystem, rng: &mut SplitMix, max: usize, max_lines: usize, budget: &Budget) -> Result<Vec<Vec<u64>>, String> {
    let (n, k) = (sys.n, sys.k);
    let ms = reduce_system(fl, sys).ok_or("prime divides a denominator")?;
    let ring = Ring::new(n + 1)?;
    let f = Fp(*fl);
    let mut out = Vec::new();
    for _ in 0..max_lines {
        if out.len() >= max {
            break;
        }
        let (a0, d) = random_line(fl, rng, k);
        let (res, gb) = eliminant_on_line(fl, &ms, n, k, &a0, &d, budget)?;
        let LineResult::Eliminant(e) = res else { continue };
        if e.len() < 2 {
            continue;
        }
        for t0 in upoly_roots(fl, &e, rng) {
            let mut gens = gb.clone();
            gens.push(linear(&ring, fl, n, t0));
            let mut coords = vec![None; n];
            if let Some(x) = solve_rest(&ring, &f, gens, &mut coords, rng, budget)? {
                let a: Vec<u64> = (0..k).map(|j| fl.add(a0[j], fl.mul(t0, d[j]))).collect();
                let pt: Vec<u64> = x.into_iter().chain(a).collect();
                if ms.iter().all(|p| p.eval(fl, &pt) == 0) {
                    out.push(pt);
                    if out.len() >= max {
                        break;
                    }
                }
            }
        }
    }
    Ok(out)
}

/// x_v - r (without a zero constant term).
fn linear(ring: &Ring, fl: &Zp, v: usize, r: u64) -> Poly<u64> {
    let mut p = vec![(ring.var(v), 1u64)];
    if r != 0 {
        p.push((0, fl.neg(r)));
    }
    p
}

/// Fixes the unknowns x_0.. one by one at F_p roots of their minimal polynomials.
fn solve_rest(ring: &Ring, f: &Fp, gens: Vec<Poly<u64>>, coords: &mut Vec<Option<u64>>, rng: &mut SplitMix, budget: &Budget) -> Result<Option<Vec<u64>>, String> {
    let gb = groebner(ring, f, &gens, budget)?;
    if is_unit(&gb) || !is_zero_dimensional(ring, &gb) {
        return Ok(None);
    }
    let Some(v) = coords.iter().position(|c| c.is_none()) else {
        return Ok(Some(coords.iter().map(|c| c.unwrap_or(0)).collect()));
    };
    let mp = min_poly_of_var(ring, f, &gb, v, 20_000, budget)?;
    for r in upoly_roots(&f.0, &mp, rng).into_iter().take(2) {
        let mut g2 = gb.clone();
        g2.push(linear(ring, &f.0, v, r));
        coords[v] = Some(r);
        if let Some(x) = solve_rest(ring, f, g2, coords, rng, budget)? {
            return Ok(Some(x));
        }
        coords[v] = None;
    }
    Ok(None)
}

// ---------------------------------------------------------------------------------------------
// Solutions escaping to infinity (the non-properness set).

/// The fibre system f(x, a) mod p at a parameter point, in the ring of the n unknowns.
pub fn fibre_system(fl: &Zp, eqs: &[ModPoly], n: usize, a: &[u64]) -> Result<Vec<Poly<u64>>, String> {
    let ring = Ring::new(n)?;
    eqs.iter()
        .map(|p| {
            let mut terms = Vec::with_capacity(p.terms.len());
            for (e, c) in &p.terms {
                let mut v = *c;
                for (j, &aj) in a.iter().enumerate() {
                    if e[n + j] > 0 {
                        v = fl.mul(v, fl.pow(aj, e[n + j] as u64));
                    }
                }
                if v != 0 {
                    terms.push((ring.encode(&e[..n]).ok_or("degree above 255")?, v));
                }
            }
            Ok(super::gb::from_terms(&Fp(*fl), terms))
        })
        .collect()
}

/// The monic minimal polynomial of the linear form sum r_i x_i on the fibre at a, or `None`
/// when the fibre is empty or not zero-dimensional. Computed as the minimal polynomial of a new
/// last variable s with s - l(x) added (same quotient ring).
fn fibre_min_poly(fl: &Zp, eqs: &[ModPoly], n: usize, a: &[u64], r: &[u64], budget: &Budget) -> Result<Option<Vec<u64>>, String> {
    let ring = Ring::new(n + 1)?;
    let base = fibre_system(fl, eqs, n, a)?;
    let lift = |p: &Poly<u64>| -> Result<Poly<u64>, String> {
        let r0 = Ring::new(n)?;
        p.iter()
            .map(|(m, c)| {
                let mut e = r0.decode(*m)[..n].to_vec();
                e.push(0);
                Ok((ring.encode(&e).ok_or("degree above 255")?, *c))
            })
            .collect::<Result<Vec<_>, String>>()
            .map(|t| super::gb::from_terms(&Fp(*fl), t))
    };
    let mut gens: Vec<Poly<u64>> = base.iter().map(lift).collect::<Result<_, _>>()?;
    let mut lin: Vec<(u64, u64)> = vec![(ring.var(n), 1)];
    for (i, &ri) in r.iter().enumerate() {
        lin.push((ring.var(i), fl.neg(ri)));
    }
    gens.push(super::gb::from_terms(&Fp(*fl), lin));
    let gb = groebner(&ring, &Fp(*fl), &gens, budget)?;
    if is_unit(&gb) || !is_zero_dimensional(&ring, &gb) {
        return Ok(None);
    }
    Ok(Some(min_poly_of_var(&ring, &Fp(*fl), &gb, n, 20_000, budget)?))
}

/// Rational function num/den (den monic) with deg num + deg den < xs.len() through the points,
/// by the extended Euclidean algorithm on (prod (t - x_i), interpolant) stopped at half degree.
fn rational_interpolate(fl: &Zp, xs: &[u64], ys: &[u64]) -> Option<(Vec<u64>, Vec<u64>)> {
    let n = xs.len();
    let u = crate::poly::modp::upoly_interpolate(fl, xs, ys);
    let mut m = vec![1u64];
    for &x in xs {
        m = crate::poly::modp::upoly_mul(fl, &m, &[fl.neg(x), 1]);
    }
    let (mut r0, mut r1) = (m, u);
    let (mut s0, mut s1): (Vec<u64>, Vec<u64>) = (Vec::new(), vec![1]);
    while !r1.is_empty() && 2 * (r1.len() - 1) >= n {
        let (q, r) = divrem_u(fl, &r0, &r1);
        let qs = crate::poly::modp::upoly_mul(fl, &q, &s1);
        let mut s2 = s0.clone();
        s2.resize(s2.len().max(qs.len()), 0);
        for (i, &x) in qs.iter().enumerate() {
            s2[i] = fl.sub(s2[i], x);
        }
        upoly_trim(&mut s2);
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if s1.is_empty() {
        return None;
    }
    let inv = fl.inv(*s1.last()?);
    let den: Vec<u64> = s1.iter().map(|&c| fl.mul(c, inv)).collect();
    let num: Vec<u64> = r1.iter().map(|&c| fl.mul(c, inv)).collect();
    if xs.iter().any(|&x| crate::poly::modp::upoly_eval(fl, &den, x) == 0) {
        return None;
    }
    Some((num, den))
}

/// Quotient and remainder of a by b (b nonzero) over F_p.
pub(super) fn divrem_u(fl: &Zp, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>) {
    let mut r = a.to_vec();
    upoly_trim(&mut r);
    let db = b.len() - 1;
    if r.len() <= db {
        return (Vec::new(), r);
    }
    let inv = fl.inv(b[db]);
    let mut q = vec![0u64; r.len() - db];
    while r.len() > db {
        let k = r.len() - 1;
        let c = fl.mul(r[k], inv);
        q[k - db] = c;
        for i in 0..=db {
            r[k - db + i] = fl.sub(r[k - db + i], fl.mul(c, b[i]));
        }
        upoly_trim(&mut r);
    }
    (q, r)
}

/// The points of the line a0 + t d over which solutions of f = 0 go to infinity, as a
/// square-free monic polynomial in t: for a random linear form l, the coefficients of the monic
/// minimal polynomial of l on the fibre are rational functions of t (elementary symmetric
/// functions of the l-values of the solutions); they have a pole exactly where some solution
/// is unbounded. They are rebuilt from fibres at random t by rational interpolation, with the
/// number of points doubled until the result also fits fresh points. Probabilistic.
pub fn escapes_on_line(fl: &Zp, eqs: &[ModPoly], n: usize, a0: &[u64], d: &[u64], seed: u64, budget: &Budget) -> Result<LineResult, String> {
    let mut rng = SplitMix(seed ^ a0.first().copied().unwrap_or(0));
    let r: Vec<u64> = (0..n).map(|_| 1 + rng.below(fl.p - 1)).collect();
    let k = a0.len();
    let at = |t: u64| -> Vec<u64> { (0..k).map(|j| fl.add(a0[j], fl.mul(t, d[j]))).collect() };
    // the generic degree m of the minimal polynomial
    let mut m = 0usize;
    for _ in 0..3 {
        let t = rng.below(fl.p);
        match fibre_min_poly(fl, eqs, n, &at(t), &r, budget)? {
            Some(mp) => m = m.max(mp.len() - 1),
            None => return Ok(LineResult::NotZeroDimensional),
        }
    }
    if m == 0 {
        return Ok(LineResult::Eliminant(vec![1]));
    }
    let mut ts: Vec<u64> = Vec::new();
    let mut vals: Vec<Vec<u64>> = vec![Vec::new(); m];
    let mut want = 8usize;
    while want <= 1024 {
        while ts.len() < want + 3 {
            let t = rng.below(fl.p);
            if ts.contains(&t) {
                continue;
            }
            if let Some(mp) = fibre_min_poly(fl, eqs, n, &at(t), &r, budget)? {
                if mp.len() - 1 == m {
                    ts.push(t);
                    for j in 0..m {
                        vals[j].push(mp[j]);
                    }
                }
            }
        }
        // rebuild from the first `want` points, check on the last 3
        let mut den_all = vec![1u64];
        let mut ok = true;
        for vj in vals.iter() {
            match rational_interpolate(fl, &ts[..want], &vj[..want]) {
                Some((num, den)) => {
                    for i in want..ts.len() {
                        let (nv, dv) = (crate::poly::modp::upoly_eval(fl, &num, ts[i]), crate::poly::modp::upoly_eval(fl, &den, ts[i]));
                        if dv == 0 || fl.mul(nv, fl.inv(dv)) != vj[i] {
                            ok = false;
                        }
                    }
                    // lcm of denominators
                    let g = upoly_gcd(fl, &den_all, &den);
                    den_all = crate::poly::modp::upoly_mul(fl, &den_all, &crate::poly::modp::upoly_div_exact(fl, &den, &g));
                }
                None => ok = false,
            }
            if !ok {
                break;
            }
        }
        if ok {
            return Ok(LineResult::Eliminant(squarefree_mod_p(fl, &den_all)));
        }
        want *= 2;
        ts.truncate(0);
        vals.iter_mut().for_each(|v| v.clear());
    }
    Err("the escape points on a line were not found (rational interpolation did not stabilise)".into())
}

/// The non-properness set: the implicit equation of the parameters over which solutions of
/// f = 0 go to infinity (the constant 1 when none are found on random lines). Probabilistic.
pub fn nonproperness_set(eqs: &[MPoly], n: usize, k: usize, max_degree: u32, seed: u64, budget: &Budget) -> Result<LineLift, String> {
    let sys = CriticalSystem { n, k, polys: eqs.to_vec() };
    let f = |fl: &Zp, ms: &[ModPoly], a0: &[u64], d: &[u64]| -> Result<LineResult, String> { escapes_on_line(fl, ms, n, a0, d, seed, budget) };
    lift_with(&sys, &f, max_degree, seed)
}
