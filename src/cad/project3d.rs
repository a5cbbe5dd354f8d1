//! The exact CAD projection of a surface P(u1, u2, u3) = 0 over a box, down to u1: the critical
//! u1 values of a 3D decomposition (where the topology of the slices u1 = t can change).
//!
//! Level 2 (eliminate u3), for the irreducible factors F_i of P: lc_{u3} F_i, disc_{u3} F_i,
//! res_{u3}(F_i, F_j) and F_i(u1, u2, ylo), F_i(u1, u2, yhi) (box faces), each made square-free
//! and primitive. Level 1 (eliminate u2), for those bivariate g_k: lc_{u2} g_k, disc_{u2} g_k,
//! res_{u2}(g_k, g_l), g_k(u1, xlo), g_k(u1, xhi) (a g_k free of u2 is itself in level 1).
//! Over an open u1-interval free of level-1 roots every g_k has a constant number of distinct
//! real roots in (xlo, xhi), continuous, never meeting each other nor the box edges, and over
//! each 2D sector between them every F_i is delineable in u3 and its roots never meet the box
//! faces (leading coefficients are in the sets: no degree drop). So the slice CAD at any
//! rational u1 of the interval (`cad::slice`, whose projection is the specialisation of level 2)
//! has the same columns, sections and cells, which vary continuously with u1: each open 2D cell
//! sweeps an open 3D cell. This is Collins' projection with the leading coefficients only
//! (McCallum's degree-invariance argument applies on the open cells, where lc != 0); it is
//! used for the open cells only, never for cells over the critical values.
//!
//! Cost: resultants and discriminants are modular (`poly::modres`), square-free parts use the
//! modular gcd (`poly::modgcd`), both exact. For OM1 (P irreducible of total degree 12, degree
//! 8 in u3) the whole projection now finishes (about 200 s wall under load; it did not finish
//! in 20 min with the subresultant gcd), but its critical polynomial has degree 1558 and
//! ~10700-bit coefficients, and isolating it as one product is the new wall (docs/cad.md). The
//! work is bounded by a time budget checked between steps, and the steps and their times are
//! reported either way.

use crate::poly::modres::{discriminant_modular, resultant_modular};
use crate::poly::modgcd::squarefree_part_modular;
use super::slice::roots_inside;
use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use crate::roots::AlgebraicReal;
use rug::Rational;
use std::time::{Duration, Instant};

/// The two projection levels and the critical u1 values.
#[derive(Clone, Debug)]
pub struct Projection3d {
    /// Bivariate polynomials in (u1, u2): square-free, primitive, nonconstant, distinct.
    pub level2: Vec<MPoly>,
    /// Univariate polynomials in u1: square-free, primitive, nonconstant, distinct.
    pub level1: Vec<UPoly>,
    /// What was computed, with wall-clock seconds, in order.
    pub steps: Vec<(String, f64)>,
}

/// Why the projection stopped.
#[derive(Clone, Debug)]
pub struct ProjectionAborted {
    pub reason: String,
    pub steps: Vec<(String, f64)>,
}

struct Budget {
    start: Instant,
    limit: Duration,
    steps: Vec<(String, f64)>,
    /// Print each step to stderr as it starts and ends (long runs).
    log: bool,
}

impl Budget {
    fn step<T>(&mut self, name: impl Into<String>, f: impl FnOnce() -> T) -> Result<T, ProjectionAborted> {
        let name = name.into();
        if self.start.elapsed() > self.limit {
            return Err(ProjectionAborted {
                reason: format!("time budget of {:.0} s exceeded before step {name:?}", self.limit.as_secs_f64()),
                steps: self.steps.clone(),
            });
        }
        if self.log {
            eprintln!("[{:8.2} s] start {name}", self.start.elapsed().as_secs_f64());
        }
        let t = Instant::now();
        let out = f();
        let secs = t.elapsed().as_secs_f64();
        if self.log {
            eprintln!("[{:8.2} s] done  {name} ({secs:.2} s)", self.start.elapsed().as_secs_f64());
        }
        self.steps.push((name, secs));
        Ok(out)
    }
}

fn push_distinct_m(set: &mut Vec<MPoly>, p: MPoly) {
    if !p.is_zero() && !p.is_constant() && !set.contains(&p) {
        set.push(p);
    }
}

fn push_distinct_u(set: &mut Vec<UPoly>, p: UPoly) {
    if p.is_zero() || p.is_constant() {
        return;
    }
    let p = p.square_free_part().primitive_part();
    if !set.contains(&p) {
        set.push(p);
    }
}

fn terms_and_degree(p: &MPoly) -> String {
    format!("{} terms, degree {}", p.num_terms(), p.degree().unwrap_or(0))
}

/// The projection of the factors `factors` (3 variables, integer coefficients) over the box
/// `ubox = [l1, h1, l2, h2, l3, h3]` (squared lengths), within `budget`.
pub fn project3d(factors: &[MPoly], ubox: &[Rational; 6], budget: Duration) -> Result<Projection3d, ProjectionAborted> {
    project3d_logged(factors, ubox, budget, false)
}

/// [`project3d`], printing every step to stderr when `log`.
pub fn project3d_logged(factors: &[MPoly], ubox: &[Rational; 6], budget: Duration, log: bool) -> Result<Projection3d, ProjectionAborted> {
    let mut b = Budget { start: Instant::now(), limit: budget, steps: Vec::new(), log };
    let [_, _, xl, xh, yl, yh] = ubox.clone();
    // level 2: eliminate u3 (variable 2)
    let mut raw2: Vec<(String, MPoly)> = Vec::new();
    for (i, f) in factors.iter().enumerate() {
        let d = f.degree_in(2).unwrap_or(0);
        if d == 0 {
            raw2.push((format!("F{i} (free of u3)"), f.truncate_vars(2)));
            continue;
        }
        let c = f.coeffs_in(2);
        raw2.push((format!("lc_u3 F{i}"), c[c.len() - 1].truncate_vars(2)));
        if d >= 2 {
            let disc = b.step(format!("disc_u3 F{i}"), || discriminant_modular(f, 2))?;
            let label = format!("disc_u3 F{i}: {}", terms_and_degree(&disc));
            b.steps.push((label, 0.0));
            raw2.push((format!("disc_u3 F{i}"), disc.truncate_vars(2)));
        }
        raw2.push((format!("F{i}(u3 = lo)"), f.eval_var(2, &yl).truncate_vars(2)));
        raw2.push((format!("F{i}(u3 = hi)"), f.eval_var(2, &yh).truncate_vars(2)));
        for (j, g) in factors.iter().enumerate().skip(i + 1) {
            if g.degree_in(2).unwrap_or(0) > 0 {
                let r = b.step(format!("res_u3(F{i}, F{j})"), || resultant_modular(f, g, 2))?;
                raw2.push((format!("res_u3(F{i}, F{j})"), r.truncate_vars(2)));
            }
        }
    }
    let mut level2: Vec<MPoly> = Vec::new();
    for (name, p) in raw2 {
        if p.is_zero() || p.is_constant() {
            continue;
        }
        let sq = b.step(format!("square-free part of {name} ({})", terms_and_degree(&p)), || squarefree_part_modular(&p))?;
        // Its factors over Q instead of the part itself: the same zero set and the same level-1
        // zero set (disc(ab) = disc(a) disc(b) res(a, b)^2, res(ab, c) = res(a, c) res(b, c)), but
        // far cheaper: OM1's disc_u3 part (degree 39 in u2) took 155-244 s for its disc_u2, its
        // 11 factors (the largest of degree 20 in u2) a few seconds. The factorisation's product
        // is checked exactly (`elim::user::factor`); the cad/3 checker checks it again.
        let (fs, _) = b.step(format!("factors of {name}"), || crate::elim::user::factor::factor_squarefree(&sq))?;
        for f in fs {
            push_distinct_m(&mut level2, f.primitive_part());
        }
    }
    // level 1: eliminate u2 (variable 1)
    let mut level1: Vec<UPoly> = Vec::new();
    let as_u1 = |p: &MPoly| UPoly::from_mpoly(p, 0).unwrap_or_else(|_| UPoly::zero());
    for (k, g) in level2.iter().enumerate() {
        let d = g.degree_in(1).unwrap_or(0);
        if d == 0 {
            push_distinct_u(&mut level1, as_u1(g));
            continue;
        }
        let c = g.coeffs_in(1);
        push_distinct_u(&mut level1, as_u1(&c[c.len() - 1]));
        if d >= 2 {
            let disc = b.step(format!("disc_u2 g{k} ({})", terms_and_degree(g)), || as_u1(&discriminant_modular(g, 1)))?;
            push_distinct_u(&mut level1, disc);
        }
        push_distinct_u(&mut level1, as_u1(&g.eval_var(1, &xl)));
        push_distinct_u(&mut level1, as_u1(&g.eval_var(1, &xh)));
        for (l, h) in level2.iter().enumerate().skip(k + 1) {
            if h.degree_in(1).unwrap_or(0) > 0 {
                let r = b.step(format!("res_u2(g{k}, g{l})"), || as_u1(&resultant_modular(g, h, 1)))?;
                push_distinct_u(&mut level1, r);
            }
        }
    }
    // The square-free product of level 1 is not formed: the critical values are isolated
    // through a coprime basis of level 1 (below), whose product it is. For both modes' DVs
    // together (`cad::overlay3`) its square-free part alone did not finish in 12 minutes.
    Ok(Projection3d { level2, level1, steps: b.steps })
}

/// Pairwise coprime, square-free, primitive, nonconstant polynomials whose product has the same
/// roots as the product of `ps` (a gcd-free basis, by splitting off common gcds).
pub fn coprime_basis(ps: &[UPoly]) -> Vec<UPoly> {
    let mut basis: Vec<UPoly> = Vec::new();
    for p in ps {
        if p.is_zero() || p.is_constant() {
            continue;
        }
        let mut p = p.square_free_part().primitive_part();
        let mut next = Vec::with_capacity(basis.len() + 2);
        for b in basis.drain(..) {
            if p.is_constant() {
                next.push(b);
                continue;
            }
            let g = p.gcd(&b).primitive_part();
            if g.is_constant() {
                next.push(b);
                continue;
            }
            let rest = b.div_exact(&g).expect("a gcd divides (bug)").primitive_part();
            p = p.div_exact(&g).expect("a gcd divides (bug)").primitive_part();
            next.push(g);
            if !rest.is_constant() {
                next.push(rest);
            }
        }
        if !p.is_constant() {
            next.push(p);
        }
        basis = next;
    }
    basis
}

impl Projection3d {
    /// The critical u1 values in the open range (l1, h1), sorted, refined to `bits` relative bits.
    ///
    /// The roots of the product of `level1` are isolated through a coprime basis of `level1`, one basis
    /// polynomial at a time (for OM1 the product has degree 1558 and does not isolate in 24
    /// min; its factors take ~25 s): basis elements have no common root, so the enclosures
    /// are refined until pairwise disjoint, after which each holds exactly one root of
    /// that product (what `cad::locate` relies on) and their order is the order of the roots.
    pub fn critical(&self, l1: &Rational, h1: &Rational, bits: u32) -> Vec<AlgebraicReal> {
        self.critical_with_basis(l1, h1, bits).values
    }

    /// [`Self::critical`] with the coprime basis and, for each value, the basis polynomial it is
    /// a root of; every isolating interval is refined until Descartes' bound of its basis
    /// polynomial is exactly 1 there (what the `rps3/cad/3` checker tests).
    pub fn critical_with_basis(&self, l1: &Rational, h1: &Rational, bits: u32) -> CriticalValues {
        let basis = coprime_basis(&self.level1);
        let mut c: Vec<(usize, AlgebraicReal)> =
            basis.iter().enumerate().flat_map(|(j, b)| roots_inside(b, l1, h1).into_iter().map(move |r| (j, r))).collect();
        loop {
            c.sort_by(|a, b| a.1.enclosure().0.cmp(&b.1.enclosure().0));
            let mut overlapping = false;
            for i in 1..c.len() {
                if c[i - 1].1.enclosure().1 >= c[i].1.enclosure().0 {
                    c[i - 1].1.refine();
                    c[i].1.refine();
                    overlapping = true;
                }
            }
            if !overlapping {
                break;
            }
        }
        let w = Rational::from(Rational::from(h1 - l1) >> bits);
        for (j, a) in c.iter_mut() {
            a.refine_to_width(&w);
            for _ in 0..200 {
                let (lo, hi) = a.enclosure();
                if lo == hi || crate::roots::descartes::descartes_bound(&basis[*j], &lo, &hi) == 1 {
                    break;
                }
                a.refine();
            }
        }
        CriticalValues { basis_of: c.iter().map(|x| x.0).collect(), values: c.into_iter().map(|x| x.1).collect(), basis }
    }
}

/// The critical values with the coprime basis they are roots of.
#[derive(Clone, Debug)]
pub struct CriticalValues {
    pub basis: Vec<UPoly>,
    /// basis_of[k]: the index of the basis polynomial that values[k] is a root of.
    pub basis_of: Vec<usize>,
    pub values: Vec<AlgebraicReal>,
}
