//! Exact checks for the DV P of a user system with several unknowns, and what they prove.
//!
//! Claim: V(P) = closure of pi(W), W = {f = 0, J = det(df/dx) = 0} in C^(n+k), pi the
//! projection to the k parameters, P = f_1 ... f_r with distinct factors irreducible over Q.
//!
//! 1. **Vanishing** (pi(W) in V(P)), exact over Q, one of:
//!    - *linear in the parameters with constant coefficients* (f = C a + b(x), rank C = k, as for
//!      f = g(x) - p): row reduction over Q gives a = g(x) and param-free equations h(x) = 0, and
//!      J depends on x only; W is the graph of g over V(h, J). Without h: P(g(x)) is divisible by
//!      the square-free part of J (exact division), i.e. vanishes on V(J). With h: P(g(x))
//!      reduces to 0 modulo a Groebner basis of (h, J) over Q, or else 1 is in
//!      (h, J, 1 - s P(g(x))) (Rabinowitsch: P(g) is in the radical).
//!    - otherwise the same two tests for P itself modulo (f, J) in all n + k variables.
//!
//!    A proper Rabinowitsch ideal proves that P does *not* vanish on W (part of the projection
//!    is missing, e.g. a lower-dimensional piece, or the lift is wrong). Exceeding the budget
//!    leaves vanishing unproven.
//! 2. **Minimality**, per factor f_i: a point w of W over F_p (p not dividing a denominator) where
//!    the (n+1) x (n+k) Jacobian of (f, J) has rank n + 1, its x-columns rank n, and
//!    (P / f_i)(pi(w)) != 0 mod p. By Hensel's lemma w lifts to a point of W over Z_p, where W is
//!    smooth of dimension k - 1 and pi restricted to W is immersive, so pi maps a neighbourhood
//!    onto a (k-1)-dimensional piece of V(P) (by 1) on which P / f_i != 0, hence inside V(f_i).
//!    Such a point exists over the algebraic closure of Q_p, hence (completeness of the theory of
//!    algebraically closed fields of characteristic 0) over C; closure of pi(W) is defined over
//!    Q, so it contains V(f_i) with all its Galois conjugate components.
//! 3. **Irreducibility** of each factor: `factor::certify_irreducible`.
//!
//! All three together prove the claim. Anything less is reported as probabilistic.
//!
//! **Properness** (solutions escaping to infinity, which add the non-properness set to the DV):
//! if the top-degree forms in x of the equations do not involve the parameters and have only
//! the trivial common zero (their ideal mod p is zero-dimensional; the Hilbert function can only
//! grow mod p, so this holds over Q too), no solution goes to infinity and the DV is complete.
//! Otherwise the non-properness set is *not* computed, and the report says so.

use crate::poly::modp::{nullspace, ModPoly, PrimeStream, SplitMix, Zp};
use super::gb::{from_terms, groebner, is_unit, is_zero_dimensional, normal_form, Budget, Fp, Poly, Qq, Ring};
use super::sample::{points_of_w, CriticalSystem};
use crate::poly::MPoly;
use rug::Rational;
use serde::Serialize;

/// One check: whether it proved its part, and how (one line).
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    pub proven: bool,
    pub how: String,
}

fn to_q_poly(ring: &Ring, p: &MPoly) -> Result<Poly<Rational>, String> {
    let mut terms = Vec::with_capacity(p.num_terms());
    for (e, c) in p.terms() {
        terms.push((ring.encode(e).ok_or("degree above 255")?, c.clone()));
    }
    Ok(from_terms(&Qq, terms))
}

/// The structure f = C a + b(x) with C constant of rank k: (g(x) with a = g(x) on f = 0, the
/// param-free equations h(x)); polynomials in the n unknowns.
pub fn solve_linear_parameters(eqs: &[MPoly], n: usize, k: usize) -> Option<(Vec<MPoly>, Vec<MPoly>)> {
    let mut rows: Vec<(Vec<Rational>, MPoly)> = Vec::new();
    for f in eqs {
        let mut c = vec![Rational::new(); k];
        let mut b = MPoly::zero(n);
        for (e, coef) in f.terms() {
            let pdeg: u32 = e[n..].iter().sum();
            if pdeg == 0 {
                b.add_term(e[..n].to_vec(), coef.clone());
            } else if pdeg == 1 && e[..n].iter().all(|&x| x == 0) {
                let j = (0..k).find(|&j| e[n + j] == 1)?;
                c[j] += coef;
            } else {
                return None;
            }
        }
        rows.push((c, b));
    }
    // Gauss-Jordan on the parameter columns
    // rank k is required, so column col gets its pivot in row col
    for col in 0..k {
        let r = col;
        let pr = (r..rows.len()).find(|&i| rows[i].0[col] != 0)?;
        rows.swap(r, pr);
        let inv = rows[r].0[col].clone().recip();
        rows[r].0.iter_mut().for_each(|x| *x *= &inv);
        rows[r].1 = rows[r].1.scale(&inv);
        for i in 0..rows.len() {
            if i != r && rows[i].0[col] != 0 {
                let m = rows[i].0[col].clone();
                let (pc, pb) = (rows[r].0.clone(), rows[r].1.clone());
                for (x, y) in rows[i].0.iter_mut().zip(&pc) {
                    *x -= Rational::from(&m * y);
                }
                rows[i].1 = &rows[i].1 - &pb.scale(&m);
            }
        }
    }
    // row i < k: a_i + b_i(x) = 0
    let g: Vec<MPoly> = (0..k).map(|i| -&rows[i].1).collect();
    let h: Vec<MPoly> = rows[k..].iter().map(|(_, b)| b.clone()).filter(|b| !b.is_zero()).collect();
    Some((g, h))
}

/// Check 1 (see the module doc). `j` is det(df/dx) in the n + k variables; `p` is in k.
pub fn prove_vanishing(eqs: &[MPoly], j: &MPoly, n: usize, k: usize, p: &MPoly, budget: &Budget) -> Check {
    match prove_vanishing_inner(eqs, j, n, k, p, budget) {
        Ok(c) => c,
        Err(e) => Check { proven: false, how: format!("vanishing not proven: {e}") },
    }
}

fn prove_vanishing_inner(eqs: &[MPoly], j: &MPoly, n: usize, k: usize, p: &MPoly, budget: &Budget) -> Result<Check, String> {
    if let Some((g, h)) = solve_linear_parameters(eqs, n, k) {
        let jx = j.truncate_vars_checked(n).ok_or("J involves the parameters")?;
        let pg = p.compose(&g);
        if h.is_empty() {
            if jx.is_zero() {
                return Ok(Check { proven: false, how: "det(df/dx) is identically zero".into() });
            }
            let sq = jx.squarefree_part();
            return Ok(if pg.is_zero() || pg.div_exact(&sq).is_some() {
                Check { proven: true, how: "linear in the parameters, a = g(x): P(g(x)) is divisible by the square-free part of det(df/dx) (exact division over Q)".into() }
            } else {
                Check { proven: false, how: "P(g(x)) is NOT divisible by the square-free part of det(df/dx): P does not vanish on all of W (part of the projection is missing from P, or a wrong lift)".into() }
            });
        }
        let mut ideal = h.clone();
        ideal.push(jx);
        return membership(&ideal, &pg, n, budget, "linear in the parameters, a = g(x): P(g(x))", "(h, det(df/dx)) in the unknowns");
    }
    let pk = p.remap(n + k, &(n..n + k).collect::<Vec<_>>());
    let mut ideal = eqs.to_vec();
    ideal.push(j.clone());
    membership(&ideal, &pk, n + k, budget, "P", "(f, det(df/dx)) in unknowns and parameters")
}

/// Whether `q` is in the radical of `ideal` (polynomials in `nv` variables): NF modulo a
/// Groebner basis over Q, else Rabinowitsch.
fn membership(ideal: &[MPoly], q: &MPoly, nv: usize, budget: &Budget, what: &str, of: &str) -> Result<Check, String> {
    let ring = Ring::new(nv)?;
    let gens: Vec<Poly<Rational>> = ideal.iter().map(|f| to_q_poly(&ring, f)).collect::<Result<_, _>>()?;
    let gb = groebner(&ring, &Qq, &gens, budget)?;
    let qq = to_q_poly(&ring, q)?;
    if normal_form(&ring, &Qq, &qq, &gb, budget)?.is_empty() {
        return Ok(Check { proven: true, how: format!("{what} reduces to 0 modulo a Groebner basis over Q of {of} ({} elements)", gb.len()) });
    }
    // Rabinowitsch: 1 in (ideal, 1 - s q) with s a new last variable
    let ring2 = Ring::new(nv + 1)?;
    let mut gens2: Vec<Poly<Rational>> = ideal.iter().map(|f| to_q_poly(&ring2, &f.remap(nv + 1, &(0..nv).collect::<Vec<_>>()))).collect::<Result<_, _>>()?;
    let s = MPoly::var(nv + 1, nv);
    let qs = &q.remap(nv + 1, &(0..nv).collect::<Vec<_>>()) * &s;
    gens2.push(to_q_poly(&ring2, &(&MPoly::one(nv + 1) - &qs))?);
    let gb2 = groebner(&ring2, &Qq, &gens2, budget)?;
    Ok(if is_unit(&gb2) {
        Check { proven: true, how: format!("{what} is in the radical of {of}: 1 is in (.., 1 - s {what}) (Groebner basis over Q)") }
    } else {
        Check {
            proven: false,
            how: format!(
                "{what} is NOT in the radical of {of}: P does not vanish on all of W, so part of the projection is missing from P \
                 (a component of W whose image is not a hypersurface, e.g. a point with a positive-dimensional fibre, or a wrong lift)"
            ),
        }
    })
}

trait TruncateChecked {
    fn truncate_vars_checked(&self, n: usize) -> Option<MPoly>;
}

impl TruncateChecked for MPoly {
    fn truncate_vars_checked(&self, n: usize) -> Option<MPoly> {
        if self.terms().any(|(e, _)| e[n..].iter().any(|&x| x != 0)) {
            return None;
        }
        Some(MPoly::from_terms(n, self.terms().map(|(e, c)| (e[..n].to_vec(), c.clone()))))
    }
}

/// A minimality witness (check 2): the prime, the point of W mod p, the factor it covers.
#[derive(Clone, Debug, Serialize)]
pub struct Witness {
    pub factor: usize,
    pub prime: u64,
    pub point: Vec<u64>,
}

fn rank_mod_p(fl: &Zp, rows: Vec<Vec<u64>>, ncols: usize) -> usize {
    ncols - nullspace(fl, rows, ncols).len()
}

/// Check 2 (see the module doc) for the factors of P (in the k parameters).
pub fn prove_minimality(sys: &CriticalSystem, factors: &[MPoly], seed: u64, budget: &Budget) -> (Check, Vec<Witness>) {
    let (n, k) = (sys.n, sys.k);
    let nv = n + k;
    let product = factors.iter().fold(MPoly::one(k), |acc, f| &acc * f);
    let cofactors: Vec<Option<MPoly>> = factors.iter().map(|f| product.div_exact(f)).collect();
    let jac: Vec<Vec<MPoly>> = sys.polys.iter().map(|p| (0..nv).map(|v| p.derivative(v)).collect()).collect();
    let mut rng = SplitMix(seed);
    let mut witnesses: Vec<Witness> = Vec::new();
    let mut found = vec![false; factors.len()];
    for p in PrimeStream::below((1u64 << 61) - 1).take(3) {
        if found.iter().all(|&b| b) {
            break;
        }
        let fl = Zp::new(p);
        let Some(jm): Option<Vec<Vec<ModPoly>>> = jac.iter().map(|row| row.iter().map(|d| ModPoly::from_mpoly(&fl, d)).collect()).collect() else { continue };
        let Some(cm): Option<Vec<ModPoly>> = cofactors.iter().map(|c| c.as_ref().and_then(|c| ModPoly::from_mpoly(&fl, c))).collect() else { continue };
        let pts = match points_of_w(&fl, sys, &mut rng, 6 * factors.len() + 4, 30 + 10 * factors.len(), budget) {
            Ok(p) => p,
            Err(_) => continue,
        };
        for pt in pts {
            let full: Vec<Vec<u64>> = jm.iter().map(|row| row.iter().map(|d| d.eval(&fl, &pt)).collect()).collect();
            if rank_mod_p(&fl, full.clone(), nv) != n + 1 {
                continue;
            }
            let xpart: Vec<Vec<u64>> = full.iter().map(|r| r[..n].to_vec()).collect();
            if rank_mod_p(&fl, xpart, n) != n {
                continue;
            }
            for (i, c) in cm.iter().enumerate() {
                if !found[i] && c.eval(&fl, &pt[n..]) != 0 {
                    found[i] = true;
                    witnesses.push(Witness { factor: i, prime: p, point: pt.clone() });
                }
            }
        }
    }
    let missing: Vec<usize> = (0..factors.len()).filter(|&i| !found[i]).collect();
    let check = if missing.is_empty() {
        Check {
            proven: true,
            how: format!(
                "every factor has a smooth point of W mod p with pi immersive and the other factors nonzero ({} witness(es), Hensel lift)",
                witnesses.len()
            ),
        }
    } else {
        Check { proven: false, how: format!("minimality not proven: no witness point found for factor(s) {missing:?}") }
    };
    (check, witnesses)
}

/// The properness check (see the module doc): `Ok(true)` proper, `Ok(false)` possibly not.
pub fn leading_forms_proper(eqs: &[MPoly], n: usize) -> Result<bool, String> {
    let mut tops: Vec<MPoly> = Vec::new();
    for f in eqs {
        let d = f.terms().map(|(e, _)| e[..n].iter().sum::<u32>()).max().unwrap_or(0);
        let mut t = MPoly::zero(n);
        for (e, c) in f.terms() {
            if e[..n].iter().sum::<u32>() == d {
                if e[n..].iter().any(|&x| x != 0) {
                    return Ok(false); // the top forms depend on the parameters: not decided here
                }
                t.add_term(e[..n].to_vec(), c.clone());
            }
        }
        tops.push(t);
    }
    let ring = Ring::new(n)?;
    for p in PrimeStream::below((1u64 << 60) - 1).take(3) {
        let fl = Zp::new(p);
        let Some(ms): Option<Vec<ModPoly>> = tops.iter().map(|t| ModPoly::from_mpoly(&fl, t)).collect() else { continue };
        let gens: Vec<Poly<u64>> = ms
            .iter()
            .map(|m| from_terms(&Fp(fl), m.terms.iter().map(|(e, c)| (ring.encode(e).unwrap_or(u64::MAX), *c)).collect()))
            .collect();
        if gens.iter().any(|g| g.iter().any(|t| t.0 == u64::MAX)) {
            return Err("degree above 255".into());
        }
        let gb = groebner(&ring, &Fp(fl), &gens, &Budget::default())?;
        return Ok(is_zero_dimensional(&ring, &gb));
    }
    Err("no usable prime".into())
}
