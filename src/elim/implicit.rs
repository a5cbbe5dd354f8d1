//! Modular implicitization: the implicit equation of the image of a variety, from points.
//!
//! Given a way to draw points of the image over F_p (the caller samples its variety, e.g.
//! {N = 0, D = 0}, and maps them by (F1, F2, F3^2)), the coefficients of the image's equation
//! P, taken over the monomials of weighted degree <= d, span the null space of the evaluation
//! matrix [m_j(point_i)]. The least d with a one-dimensional null space gives P mod p up to a
//! scalar; it is normalised at one fixed monomial, lifted over several primes by CRT, and
//! rational reconstruction stops when the lift is stable. The result is only *probably* right;
//! `proof` checks it exactly (the lift being stable is not a proof).

use crate::poly::modp::{crt_step, nullspace, rational_reconstruct, PrimeStream, SplitMix, Zp};
use crate::poly::MPoly;
use rug::{Integer, Rational};

/// A sampler of image points over F_p: `(field, rng, how_many)` -> points, or `None` when the
/// prime is unusable (a denominator vanishes, ...).
pub type Sampler<'a> = dyn Fn(&Zp, &mut SplitMix, usize) -> Option<Vec<Vec<u64>>> + 'a;

/// What the lift found, and what it cost.
#[derive(Clone, Debug)]
pub struct Implicit {
    /// Primitive, integer coefficients, positive leading coefficient.
    pub poly: MPoly,
    /// Weighted degree bound d at which the null space became one-dimensional.
    pub weighted_degree: u32,
    /// Number of monomials in the ansatz.
    pub ansatz_size: usize,
    /// Primes used in the lift (including the one that fixed the degree).
    pub primes: usize,
}

/// Exponent vectors with sum_i w_i e_i <= d, in a fixed (graded by the recursion) order.
pub fn weighted_monomials(weights: &[u32], d: u32) -> Vec<Vec<u32>> {
    fn rec(w: &[u32], left: u32, cur: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
        if cur.len() == w.len() {
            out.push(cur.clone());
            return;
        }
        let wi = w[cur.len()].max(1);
        let mut e = 0;
        while e * wi <= left {
            cur.push(e);
            rec(w, left - e * wi, cur, out);
            cur.pop();
            e += 1;
        }
    }
    let mut out = Vec::new();
    rec(weights, d, &mut Vec::new(), &mut out);
    out
}

fn evaluation_rows(f: &Zp, monos: &[Vec<u32>], pts: &[Vec<u64>]) -> Vec<Vec<u64>> {
    let maxe = monos.iter().flat_map(|m| m.iter().copied()).max().unwrap_or(0) as usize;
    pts.iter()
        .map(|pt| {
            let pw: Vec<Vec<u64>> = pt
                .iter()
                .map(|&v| {
                    let mut t = vec![1u64; maxe + 1];
                    for k in 1..=maxe {
                        t[k] = f.mul(t[k - 1], v);
                    }
                    t
                })
                .collect();
            monos
                .iter()
                .map(|m| m.iter().enumerate().fold(1u64, |acc, (i, &k)| f.mul(acc, pw[i][k as usize])))
                .collect()
        })
        .collect()
}

/// The null space of the evaluation matrix at `pts` over the ansatz `monos`.
fn kernel_mod_p(f: &Zp, monos: &[Vec<u32>], pts: &[Vec<u64>]) -> Vec<Vec<u64>> {
    nullspace(f, evaluation_rows(f, monos, pts), monos.len())
}

/// Finds the implicit equation of least weighted degree (<= max_degree) vanishing on the
/// sampled image. `weights` are the weights of the image coordinates.
pub fn implicitize(weights: &[u32], max_degree: u32, sample: &Sampler<'_>, seed: u64) -> Result<Implicit, String> {
    let nparams = weights.len();
    let mut rng = SplitMix(seed);
    let mut primes = PrimeStream::new();
    // 1. Degree from the first usable prime.
    let (p0, monos, v0) = loop {
        let p = primes.next().ok_or("ran out of primes")?;
        let f = Zp::new(p);
        let mut found = None;
        let mut usable = true;
        for d in 1..=max_degree {
            let monos = weighted_monomials(weights, d);
            let n = monos.len();
            let Some(pts) = sample(&f, &mut rng, n + 8 + n / 8) else {
                usable = false;
                break;
            };
            let ns = kernel_mod_p(&f, &monos, &pts);
            if ns.len() == 1 {
                found = Some((monos, ns.into_iter().next().unwrap_or_default()));
                break;
            }
            if ns.len() > 1 {
                return Err(format!(
                    "the image is not a hypersurface of weighted degree {d} (null space of dimension {})",
                    ns.len()
                ));
            }
        }
        if !usable {
            continue;
        }
        match found {
            Some((m, v)) => break (p, m, v),
            None => return Err(format!("no implicit equation of weighted degree <= {max_degree}")),
        }
    };
    let d = monos.iter().map(|m| m.iter().zip(weights).map(|(e, w)| e * w).sum::<u32>()).max().unwrap_or(0);
    // Normalise at the last nonzero coordinate.
    let j0 = v0.iter().rposition(|&x| x != 0).ok_or("zero kernel vector")?;
    let f0 = Zp::new(p0);
    let inv = f0.inv(v0[j0]);
    let mut residues: Vec<Integer> = v0.iter().map(|&x| Integer::from(f0.mul(x, inv))).collect();
    let mut modulus = Integer::from(p0);
    let mut used = 1usize;
    let mut last: Option<Vec<Rational>> = None;
    // 2. Lift.
    for p in primes {
        let f = Zp::new(p);
        let n = monos.len();
        let Some(pts) = sample(&f, &mut rng, n + 8 + n / 8) else { continue };
        let ns = kernel_mod_p(&f, &monos, &pts);
        if ns.len() != 1 || ns[0][j0] == 0 {
            continue; // unlucky prime
        }
        let inv = f.inv(ns[0][j0]);
        for (r, &x) in residues.iter_mut().zip(&ns[0]) {
            *r = crt_step(r, &modulus, f.mul(x, inv), p);
        }
        modulus *= p;
        used += 1;
        let rec: Option<Vec<Rational>> = residues.iter().map(|r| rational_reconstruct(r, &modulus)).collect();
        if let Some(rec) = rec {
            if last.as_ref() == Some(&rec) {
                let poly = MPoly::from_terms(nparams, monos.iter().cloned().zip(rec));
                return Ok(Implicit { poly: poly.primitive_part(), weighted_degree: d, ansatz_size: n, primes: used });
            }
            last = Some(rec);
        } else {
            last = None;
        }
        if used > 400 {
            break;
        }
    }
    Err("the modular lift did not stabilise".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The image of t -> (t^2, t^3) is y^2 - x^3 = 0 (the cuspidal cubic).
    #[test]
    fn cuspidal_cubic_from_its_parametrisation() {
        let s = |f: &Zp, rng: &mut SplitMix, n: usize| -> Option<Vec<Vec<u64>>> {
            Some((0..n).map(|_| {
                let t = rng.below(f.p);
                vec![f.mul(t, t), f.mul(t, f.mul(t, t))]
            }).collect())
        };
        let r = implicitize(&[1, 1], 6, &s, 7).unwrap();
        let expect = crate::poly::parse_poly("x^3 - y^2", &["x", "y"]).unwrap();
        assert_eq!(r.poly, expect.primitive_part());
        assert_eq!(r.weighted_degree, 3);
    }

    #[test]
    fn weighted_monomial_count() {
        // a, b weight 1, C weight 2, d = 2: 1, a, b, a^2, ab, b^2, C = 7
        assert_eq!(weighted_monomials(&[1, 1, 2], 2).len(), 7);
    }
}
