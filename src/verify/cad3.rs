//! Verification of 3D decompositions of joint space (schema `rps3/cad/3`, `rps3 cad --out`).
//!
//! Independent of the producer (no `cad`, `elim` or `solve`): `crate::poly` (exact and modular
//! polynomial arithmetic), `super::dv` (the DV checker), `super::cad` (the slice checker) and
//! this file's own Descartes counts. Each step is a function named for what it proves:
//! 1. [`verified_dv_factors`]: the embedded DV certificate is verified (same mode and design);
//!    its irreducible factors F_i(u1, u2, u3) are what the rest is derived from;
//! 2. [`recomputed_u3_projection`]: the u3-projection of the F_i is recomputed (lc_u3,
//!    disc_u3, pairwise res_u3, the two u3-faces, square-free and primitive);
//!    [`check_level2`]: the file's level-2 polynomials factor it (exact division, all used);
//!    [`level1_of`]: level 1 is computed from them (lc_u2, disc_u2, pairwise res_u2, the two
//!    u2-faces), its degrees must be the file's;
//! 3. [`check_basis`]: every level-1 polynomial is a constant times a product of
//!    `critical_basis` polynomials (exact division), so their roots are basis roots;
//! 4. [`check_critical_values`]: each basis polynomial's roots in the open u1-range are exactly
//!    its listed critical values (Descartes' rule after a Moebius map: 1 sign variation in each
//!    of its open intervals, 0 in each open gap, no root at an endpoint), and all listed values
//!    are strictly ordered and disjoint; so no basis (hence level-1) root lies between two
//!    consecutive ones;
//! 5. [`check_sectors`]: one sector per open u1-interval, its sample strictly between the two
//!    critical values, its slice a `rps3/slice/1` certificate at rho1 = sample over the
//!    (rho2, rho3) box, verified by the slice checker with the same DV, whose projection is the
//!    specialisation of level 2 at the sample (the same roots: the condition for the slice's
//!    cells to sweep the 3D cells over the sector); the cell list matches the slices;
//! 6. [`check_adjacencies`]: slice adjacencies are the slice's (checked there); a segment
//!    (t, u2, u3), t in [t_L, t_R] (the squared samples of the two sectors), has no root of P on
//!    the closed range (Sturm) and its ends lie in the two claimed cells (slice location);
//!    [`carried_counts`]: a cell whose sample was undecided may carry the count of a cell joined
//!    to it by a DV-free adjacency (`count_via`), which must check;
//! 7. [`check_regions`]: each region's cells have its certified count and are connected by
//!    checked adjacencies; every certified cell is in one region; no checked adjacency joins two
//!    different counts (it would be a DV-free path between them).
//! What this proves: the open box minus the planes u1 = critical value is the union of the
//! listed open 3D cells (sweeps of the sample slices' cells), each avoiding the DV with the
//! count of its certificate; the regions are connected. Not claimed: the planes' own cells,
//! maximality of regions.

use super::slice::{check_slice, same_up_to_constant, sqfree_upoly, CheckedSlice, Sturm};
use super::VerifyError;
use crate::cert::cad3::{Adjacency3, Cad3Certificate, CAD3_SCHEMA};
use crate::poly::modgcd::squarefree_part_modular;
use crate::poly::modres::{discriminant_modular, resultant_modular};
use crate::poly::upoly::UPoly;
use crate::poly::MPoly;
use rug::{Integer, Rational};
use serde_json::Value;
use std::cmp::Ordering;

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn invalid(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

const U: [&str; 3] = ["u1", "u2", "u3"];
/// Degree limit of a basis polynomial (OM1's level 1 reaches 418).
const MAX_BASIS_DEGREE: usize = 2_000;
/// Number limits of the lists: the OM1 default box has 135 critical values and 7,874 cells.
const MAX_CRITICAL: usize = 2_000;
const MAX_CELLS: usize = 200_000;
/// Largest size of an isolating endpoint (numerator plus denominator bits).
const MAX_ENDPOINT_BITS: u32 = 2_048;

fn rat(s: &str, what: &str) -> Result<Rational, VerifyError> {
    super::input::parse_rational(s, what)
}

fn bounded_rat(s: &str, what: &str) -> Result<Rational, VerifyError> {
    let r = rat(s, what)?;
    if r.numer().significant_bits() + r.denom().significant_bits() > MAX_ENDPOINT_BITS {
        return Err(malformed(format!("{what}: above the limit of {MAX_ENDPOINT_BITS} bits")));
    }
    Ok(r)
}

/// Upper bound on the roots of p in the open (a, b) (a < b), counted with multiplicity, exact
/// when it is 0 or 1: the sign variations of (1 + x)^d p((a + b x) / (1 + x)) (Descartes' rule
/// after the Moebius map (0, oo) -> (a, b)), in integers.
pub(super) fn descartes_bound(p: &UPoly, a: &Rational, b: &Rational) -> usize {
    let Some(d) = p.degree() else { return 0 };
    if d == 0 {
        return 0;
    }
    // q(y) = ad^d p((an + y) / ad): scale by powers of ad, then shift by an
    let (an, ad) = (a.numer().clone(), a.denom().clone());
    let mut pw = Integer::from(1);
    let mut c: Vec<Integer> = p.coeffs().to_vec();
    for i in (0..=d).rev() {
        c[i] *= &pw;
        pw *= &ad;
    }
    let mut q = UPoly::from_coeffs(c);
    q.taylor_shift_in_place(&an);
    // x in (0, 1) <-> y = ad (b - a) x = (kn / kd) x: r(x) = kd^d q(kn x / kd)
    let k = Rational::from(Rational::from(b - a) * &ad);
    let (kn, kd) = (k.numer().clone(), k.denom().clone());
    let mut c: Vec<Integer> = q.coeffs().to_vec();
    let (mut pn, mut pd) = (Integer::from(1), Integer::from(1));
    let n = c.len();
    let mut dpow = vec![Integer::from(1); n];
    for item in dpow.iter_mut().skip(1) {
        pd *= &kd;
        *item = pd.clone();
    }
    for (i, ci) in c.iter_mut().enumerate() {
        *ci *= &pn;
        *ci *= &dpow[n - 1 - i];
        pn *= &kn;
    }
    // roots in (0, 1) -> roots of the reversal in (1, oo) -> after x -> x + 1 in (0, oo)
    let mut r = UPoly::from_coeffs(c).reverse();
    r.taylor_shift_one_in_place();
    r.sign_variations()
}

/// Descartes tests one certificate may cause at most (gaps are bisected until Descartes' bound
/// is 0: complex roots near the axis need a few levels; an unlisted real root never ends).
const MAX_GAP_TESTS: usize = 50_000;
/// Bisection depth per gap.
const MAX_GAP_DEPTH: u32 = 48;

/// Work of all Descartes tests of one certificate, in units of deg^2 (a Taylor shift costs
/// deg^2 big-number additions): the committed OM2 certificate uses ~2e6, OM1's ~1e8.
const MAX_DESCARTES_WORK: u64 = 2_000_000_000;
/// Basis polynomials at most (OM1: a few dozen).
const MAX_BASIS: usize = 2_000;

/// Counts one Descartes test of `p` against the budgets.
fn charge(p: &UPoly, tests: &mut usize, work: &mut u64) -> Result<(), VerifyError> {
    *tests += 1;
    let d = p.degree().unwrap_or(0) as u64;
    *work += d * d;
    if *tests > MAX_GAP_TESTS || *work > MAX_DESCARTES_WORK {
        return Err(malformed(format!(
            "more than {MAX_GAP_TESTS} Descartes tests or {MAX_DESCARTES_WORK} units of work for the critical values: above the checker's limit"
        )));
    }
    Ok(())
}

/// True when p has no root in the open (a, b): Descartes' bound 0, else bisection at a point
/// where p != 0, within the depth and the shared budgets.
fn root_free_open(p: &UPoly, a: &Rational, b: &Rational, depth: u32, budget: &mut (usize, u64)) -> Result<bool, VerifyError> {
    charge(p, &mut budget.0, &mut budget.1)?;
    if descartes_bound(p, a, b) == 0 {
        return Ok(true);
    }
    if depth == 0 {
        return Ok(false);
    }
    let m = Rational::from(a + b) / 2u32;
    if p.sign_at(&m) == Ordering::Equal {
        return Ok(false);
    }
    Ok(root_free_open(p, a, &m, depth - 1, budget)? && root_free_open(p, &m, b, depth - 1, budget)?)
}

/// Step 1: the DV certificate is verified; its factors (in u1, u2, u3) and the DV itself.
fn verified_dv_factors(v: &Value, cert: &Cad3Certificate) -> Result<(MPoly, Vec<MPoly>), VerifyError> {
    let om = super::input::read_om(v, "om")?;
    let design = super::input::read_design(v)?;
    let dv = super::slice::verified_dv(v, om, &design)?;
    let lambda = v.get("dv_certificate").map(|c| super::slice::dv_scale(c, &design)).transpose()?.unwrap_or_else(|| Rational::from(1));
    let mut factors = Vec::new();
    for (i, f) in cert.dv_certificate.factors.iter().enumerate() {
        let f = super::input::parse_poly_bounded(f, &U, &format!("dv_certificate.factors[{i}]"))?;
        factors.push(if lambda == 1 { f } else { crate::robot::geometry::dv_of_submultiple(&f, &lambda) });
    }
    // the factors must be the DV's (the DV checker proves their irreducibility)
    let mut prod = MPoly::one(3);
    for f in &factors {
        prod = &prod * f;
    }
    if prod.primitive_part() != dv.primitive_part() && (-prod).primitive_part() != dv.primitive_part() {
        return Err(invalid("the DV certificate's factors do not multiply to its polynomial"));
    }
    Ok((dv, factors))
}

fn push_distinct_m(set: &mut Vec<MPoly>, p: MPoly) {
    if p.is_zero() || p.is_constant() {
        return;
    }
    let p = squarefree_part_modular(&p).primitive_part();
    if !set.iter().any(|q| *q == p || *q == -p.clone()) {
        set.push(p);
    }
}

fn push_distinct_u(set: &mut Vec<UPoly>, p: UPoly) {
    if p.is_zero() || p.is_constant() {
        return;
    }
    let p = p.square_free_part().primitive_part();
    if !set.iter().any(|q| *q == p || *q == -p.clone()) {
        set.push(p);
    }
}

fn as_u1(p: &MPoly) -> UPoly {
    UPoly::from_mpoly(p, 0).unwrap_or_else(|_| UPoly::zero())
}

/// Step 2a: the u3-projection of the DV's factors, recomputed (square-free, primitive).
/// `ubox` = squared box [l1, h1, l2, h2, l3, h3].
fn recomputed_u3_projection(factors: &[MPoly], ubox: &[Rational; 6]) -> Vec<MPoly> {
    let mut raw: Vec<MPoly> = Vec::new();
    for (i, f) in factors.iter().enumerate() {
        let d = f.degree_in(2).unwrap_or(0);
        if d == 0 {
            push_distinct_m(&mut raw, f.truncate_vars(2));
            continue;
        }
        let c = f.coeffs_in(2);
        push_distinct_m(&mut raw, c[c.len() - 1].truncate_vars(2));
        if d >= 2 {
            push_distinct_m(&mut raw, discriminant_modular(f, 2).truncate_vars(2));
        }
        push_distinct_m(&mut raw, f.eval_var(2, &ubox[4]).truncate_vars(2));
        push_distinct_m(&mut raw, f.eval_var(2, &ubox[5]).truncate_vars(2));
        for g in factors.iter().skip(i + 1) {
            if g.degree_in(2).unwrap_or(0) > 0 {
                push_distinct_m(&mut raw, resultant_modular(f, g, 2).truncate_vars(2));
            }
        }
    }
    raw
}

/// Step 2b: the file's level 2 factors the recomputed u3-projection: each recomputed polynomial
/// is a constant times a product of distinct listed ones (exact division), and every listed one
/// is used. So level 2 has the same zero set, and the level-1 polynomials computed from it (step
/// 2c) the same zero set as those of the recomputed projection (disc and res are multiplicative).
fn check_level2(cert: &Cad3Certificate, raw: &[MPoly]) -> Result<Vec<MPoly>, VerifyError> {
    let mut level2 = Vec::new();
    for (k, s) in cert.projection.level2.iter().enumerate() {
        let p = super::input::parse_poly_bounded(s, &U[..2], &format!("projection.level2[{k}]"))?;
        if p.is_constant() {
            return Err(invalid(format!("projection.level2[{k}] is constant")));
        }
        level2.push(p);
    }
    let mut used = vec![false; level2.len()];
    for (i, r) in raw.iter().enumerate() {
        let mut rest = r.clone();
        for (k, g) in level2.iter().enumerate() {
            if rest.is_constant() {
                break;
            }
            if let Some(q) = crate::poly::modgcd::divide_exact_modular(&rest, g) {
                rest = q;
                used[k] = true;
            }
        }
        if !rest.is_constant() {
            return Err(invalid(format!("projection: recomputed u3-projection polynomial {i} is not a product of the listed level-2 polynomials")));
        }
    }
    if let Some(k) = used.iter().position(|u| !u) {
        return Err(invalid(format!("projection.level2[{k}] divides no polynomial of the recomputed u3-projection")));
    }
    Ok(level2)
}

/// Step 2c: level 1 (the u2-projection of level 2 over the u2-range), computed here. The same
/// definition as the producer's `cad::project3d`, written again on purpose: the checker must not
/// run the producer's code (it may use `poly`'s exact and modular arithmetic, as both do).
fn level1_of(level2: &[MPoly], ubox: &[Rational; 6]) -> Result<Vec<UPoly>, VerifyError> {
    let mut level1: Vec<UPoly> = Vec::new();
    for (k, g) in level2.iter().enumerate() {
        let d = g.degree_in(1).unwrap_or(0);
        if d == 0 {
            push_distinct_u(&mut level1, as_u1(g));
            continue;
        }
        let c = g.coeffs_in(1);
        push_distinct_u(&mut level1, as_u1(&c[c.len() - 1]));
        if d >= 2 {
            let disc = as_u1(&discriminant_modular(g, 1));
            if disc.is_zero() {
                return Err(invalid(format!("projection.level2[{k}] is not square-free in u2")));
            }
            push_distinct_u(&mut level1, disc);
        }
        push_distinct_u(&mut level1, as_u1(&g.eval_var(1, &ubox[2])));
        push_distinct_u(&mut level1, as_u1(&g.eval_var(1, &ubox[3])));
        for h in level2.iter().skip(k + 1) {
            if h.degree_in(1).unwrap_or(0) > 0 {
                let r = as_u1(&resultant_modular(g, h, 1));
                if r.is_zero() {
                    return Err(invalid(format!("projection.level2[{k}] has a common factor with another level-2 polynomial")));
                }
                push_distinct_u(&mut level1, r);
            }
        }
    }
    Ok(level1)
}

/// Step 3: the basis polynomials, read (dense, bounded), and every level-1 polynomial a product
/// of some of them up to a constant.
fn check_basis(cert: &Cad3Certificate, level1: &[UPoly]) -> Result<Vec<UPoly>, VerifyError> {
    if cert.critical_basis.len() > MAX_BASIS {
        return Err(malformed(format!("{} basis polynomials: above the limit of {MAX_BASIS}", cert.critical_basis.len())));
    }
    let mut basis = Vec::new();
    for (j, coeffs) in cert.critical_basis.iter().enumerate() {
        if coeffs.len() < 2 || coeffs.len() > MAX_BASIS_DEGREE + 1 {
            return Err(malformed(format!("critical_basis[{j}]: degree must be 1 to {MAX_BASIS_DEGREE}")));
        }
        let c: Vec<Integer> = coeffs
            .iter()
            .map(|s| s.parse::<Integer>().map_err(|_| malformed(format!("critical_basis[{j}]: {s:?} is not an integer"))))
            .collect::<Result<_, _>>()?;
        let p = UPoly::from_coeffs(c);
        if p.is_constant() {
            return Err(malformed(format!("critical_basis[{j}] is constant")));
        }
        basis.push(p);
    }
    for (k, q) in level1.iter().enumerate() {
        let mut rest = q.clone();
        for b in &basis {
            if rest.is_constant() {
                break;
            }
            if let Some(r) = rest.div_exact(b) {
                rest = r;
            }
        }
        if !rest.is_constant() {
            return Err(invalid(format!("level-1 polynomial {k} (degree {:?}) is not a product of critical_basis polynomials", q.degree())));
        }
    }
    Ok(basis)
}

/// A critical value: (basis index, lo, hi), lo == hi for an exact rational root.
type Critical = (usize, Rational, Rational);

/// Step 4: the critical values are all the basis roots in the open (l1, h1), each isolated, in
/// strict increasing order.
fn check_critical_values(cert: &Cad3Certificate, basis: &[UPoly], l1: &Rational, h1: &Rational) -> Result<Vec<Critical>, VerifyError> {
    if cert.critical.len() > MAX_CRITICAL {
        return Err(malformed(format!("{} critical values: above the limit of {MAX_CRITICAL}", cert.critical.len())));
    }
    let mut crit: Vec<Critical> = Vec::new();
    let mut budget = (0usize, 0u64);
    for (k, c) in cert.critical.iter().enumerate() {
        let (lo, hi) = (bounded_rat(&c.lo, "critical lo")?, bounded_rat(&c.hi, "critical hi")?);
        let b = basis.get(c.basis).ok_or_else(|| invalid(format!("critical value {k}: no basis polynomial {}", c.basis)))?;
        if lo > hi || lo <= *l1 || hi >= *h1 {
            return Err(invalid(format!("critical value {k}: [{lo}, {hi}] is not an interval inside the open u1-range")));
        }
        if lo == hi {
            if b.sign_at(&lo) != Ordering::Equal {
                return Err(invalid(format!("critical value {k}: {lo} is not a root of basis polynomial {}", c.basis)));
            }
        } else if b.sign_at(&lo) == Ordering::Equal || b.sign_at(&hi) == Ordering::Equal || {
            charge(b, &mut budget.0, &mut budget.1)?;
            descartes_bound(b, &lo, &hi) != 1
        } {
            return Err(invalid(format!("critical value {k}: ({lo}, {hi}) does not isolate one root of basis polynomial {}", c.basis)));
        }
        if let Some((_, _, prev_hi)) = crit.last() {
            if *prev_hi >= lo {
                return Err(invalid(format!("critical value {k} is not strictly after critical value {}", k - 1)));
            }
        }
        crit.push((c.basis, lo, hi));
    }
    // each basis polynomial: no root in the open gaps between its own values (their endpoints
    // were checked to be non-roots above)
    for (j, b) in basis.iter().enumerate() {
        let mut left = l1.clone();
        for (k, (bj, lo, hi)) in crit.iter().enumerate() {
            if *bj != j {
                continue;
            }
            if !root_free_open(b, &left, lo, MAX_GAP_DEPTH, &mut budget)? {
                return Err(invalid(format!("basis polynomial {j} may have a root before critical value {k} that is not listed")));
            }
            left = hi.clone();
        }
        if !root_free_open(b, &left, h1, MAX_GAP_DEPTH, &mut budget)? {
            return Err(invalid(format!("basis polynomial {j} may have an unlisted root after its last critical value")));
        }
    }
    Ok(crit)
}

/// Step 5: the sectors, their samples and slices. Returns the checked slices.
/// One sector (step 5): its sample between its critical values, its slice checked against the
/// shared DV, and the slice's projection equal to level 2 at the sample.
fn check_sector(s: usize, slice_json: &Value, cert: &Cad3Certificate, dv: &MPoly, level2: &[MPoly], crit: &[Critical], ubox: &[Rational; 6]) -> Result<CheckedSlice, VerifyError> {
    let sec = &cert.sectors[s];
    let r1 = bounded_rat(&sec.sample_rho1, "sample_rho1")?;
    let t = Rational::from(&r1 * &r1);
    let lo = if s == 0 { &ubox[0] } else { &crit[s - 1].2 };
    let hi = if s == crit.len() { &ubox[1] } else { &crit[s].1 };
    if !(r1 > 0 && *lo < t && t < *hi) {
        return Err(invalid(format!("sector {s}: the sample rho1^2 = {t} is not strictly between its critical values")));
    }
    let sl = &sec.slice;
    if sl.om != cert.om || sl.g != cert.g || sl.h != cert.h || sl.fixed != "rho1" || sl.rho1.as_deref() != Some(sec.sample_rho1.as_str()) {
        return Err(invalid(format!("sector {s}: the slice is not the slice rho1 = sample of this mode and design")));
    }
    if sl.bbox[..] != cert.bbox[2..] {
        return Err(invalid(format!("sector {s}: the slice's box is not the (rho2, rho3) box")));
    }
    if sl.dv_certificate.is_some() || sl.dv.is_some() {
        return Err(malformed(format!("sector {s}: the slice carries its own DV (the decomposition's is used)")));
    }
    let checked = check_slice(slice_json, dv).map_err(|e| match e {
        VerifyError::Malformed(m) => malformed(format!("sector {s} slice: {m}")),
        VerifyError::Invalid(m) => invalid(format!("sector {s} slice: {m}")),
    })?;
    // the slice's projection has the roots of level 2 at u1 = t: its cells sweep the 3D cells
    let mut prod = UPoly::one();
    for g in level2 {
        let gt = UPoly::from_mpoly(&g.eval_var(0, &t), 1).map_err(|e| invalid(e.to_string()))?;
        if gt.is_zero() {
            return Err(invalid(format!("sector {s}: a level-2 polynomial vanishes on the sample slice")));
        }
        if !gt.is_constant() {
            prod = &prod * &gt.square_free_part();
        }
    }
    if !same_up_to_constant(&sqfree_upoly(&prod), &checked.q) {
        return Err(invalid(format!("sector {s}: the slice's projection is not level 2 at the sample (the sample is not generic)")));
    }
    Ok(checked)
}

fn check_sectors(
    v: &Value,
    cert: &Cad3Certificate,
    dv: &MPoly,
    level2: &[MPoly],
    crit: &[Critical],
    ubox: &[Rational; 6],
) -> Result<Vec<CheckedSlice>, VerifyError> {
    if cert.sectors.len() != crit.len() + 1 {
        return Err(invalid(format!("{} sectors for {} critical values: need one more", cert.sectors.len(), crit.len())));
    }
    let sectors_json = v.get("sectors").and_then(|s| s.as_array()).ok_or_else(|| malformed("no sectors"))?;
    // the slices are independent: checked in parallel, errors reported for the first sector
    use rayon::prelude::*;
    let checked: Vec<Result<CheckedSlice, VerifyError>> =
        (0..cert.sectors.len()).into_par_iter().map(|s| check_sector(s, &sectors_json[s]["slice"], cert, dv, level2, crit, ubox)).collect();
    let mut slices = Vec::new();
    let mut next_cell = 0usize;
    for (s, checked) in checked.into_iter().enumerate() {
        let checked = checked?;
        let sec = &cert.sectors[s];
        if sec.first_cell != next_cell {
            return Err(invalid(format!("sector {s}: first_cell must be {next_cell}")));
        }
        next_cell += checked.counts.len();
        if next_cell > MAX_CELLS {
            return Err(malformed(format!("more than {MAX_CELLS} cells")));
        }
        slices.push(checked);
    }
    // the cell list: one per slice cell, with its count and sample
    if cert.cells.len() != next_cell {
        return Err(invalid(format!("{} cells listed, the sectors' slices have {next_cell}", cert.cells.len())));
    }
    for (id, c) in cert.cells.iter().enumerate() {
        let sec = cert.sectors.get(c.sector).ok_or_else(|| invalid(format!("cell {id}: no sector {}", c.sector)))?;
        let sl = &slices[c.sector];
        let own = sl.counts.get(c.slice_cell).copied().flatten();
        // a count not from the slice must say where it comes from (step 6 checks it)
        let count_ok = match (own, c.count, c.count_via) {
            (Some(n), Some(m), None) => n == m,
            (None, None, None) => true,
            (None, Some(_), Some(_)) => true,
            _ => false,
        };
        let ok = c.id == id
            && sec.first_cell.checked_add(c.slice_cell) == Some(id)
            && c.slice_cell < sl.counts.len()
            && count_ok
            && c.sample[0] == sec.sample_rho1
            && rat(&c.sample[1], "cell sample")? == sl.samples[c.slice_cell][0]
            && rat(&c.sample[2], "cell sample")? == sl.samples[c.slice_cell][1];
        if !ok {
            return Err(invalid(format!("cell {id}: not cell {} of sector {}'s slice with its count and sample", c.slice_cell, c.sector)));
        }
    }
    Ok(slices)
}

/// P(t, x, y) as a polynomial in t.
fn along_u1(p: &MPoly, x: &Rational, y: &Rational) -> UPoly {
    as_u1(&p.eval_var(2, y).eval_var(1, x))
}

/// Line adjacencies at most (each restricts the DV to a line: OM1 uses a few dozen).
const MAX_LINES: usize = 20_000;

/// The squared samples of sectors `i` and `i + 1`, which `u1` must repeat.
fn sector_samples(cert: &Cad3Certificate, k: usize, i: usize, u1: &[String; 2]) -> Result<(Rational, Rational), VerifyError> {
    if i + 1 >= cert.sectors.len() {
        return Err(invalid(format!("adjacency {k}: no critical value {i}")));
    }
    let sample = |s: usize| -> Result<Rational, VerifyError> {
        let r = rat(&cert.sectors[s].sample_rho1, "sample_rho1")?;
        Ok(Rational::from(&r * &r))
    };
    let (tl, tr) = (sample(i)?, sample(i + 1)?);
    if bounded_rat(&u1[0], "adjacency u1")? != tl || bounded_rat(&u1[1], "adjacency u1")? != tr {
        return Err(invalid(format!("adjacency {k}: it does not run between the samples of sectors {i} and {}", i + 1)));
    }
    Ok((tl, tr))
}

/// True when p has no root on the closed [lo, hi] (exact: square-free part, signs at the ends,
/// Sturm inside).
fn root_free_on(p: &UPoly, lo: &Rational, hi: &Rational) -> bool {
    let p = sqfree_upoly(p);
    !p.is_zero() && (p.is_constant() || (p.sign_at(lo) != Ordering::Equal && p.sign_at(hi) != Ordering::Equal && Sturm::new(&p).count_open(lo, hi) == 0))
}

/// The ends (u2, u3) of a segment or line lie in `cells` of the slices of sectors `i`, `i + 1`.
fn check_ends(cert: &Cad3Certificate, slices: &[CheckedSlice], k: usize, i: usize, cells: &[usize; 2], a: [&Rational; 2], b: [&Rational; 2]) -> Result<(), VerifyError> {
    let (fa, fb) = (cert.sectors[i].first_cell, cert.sectors[i + 1].first_cell);
    let ca = slices[i].locate(a[0], a[1]).map(|c| fa + c);
    let cb = slices[i + 1].locate(b[0], b[1]).map(|c| fb + c);
    if ca != Some(cells[0]) || cb != Some(cells[1]) {
        return Err(invalid(format!("adjacency {k}: its ends are not in cells {} and {}", cells[0], cells[1])));
    }
    Ok(())
}

/// Step 6: every adjacency; returns the edges (a, b, DV-free).
fn check_adjacencies(cert: &Cad3Certificate, dv: &MPoly, slices: &[CheckedSlice]) -> Result<Vec<(usize, usize, bool)>, VerifyError> {
    let mut edges = Vec::new();
    let mut lines = 0usize;
    let n = cert.cells.len();
    for (k, a) in cert.adjacencies.iter().enumerate() {
        let (cells, free) = match a {
            Adjacency3::Slice { cells, sector, slice_adjacency } => {
                let sl = slices.get(*sector).ok_or_else(|| invalid(format!("adjacency {k}: no sector {sector}")))?;
                let first = cert.sectors[*sector].first_cell;
                let e = sl.edges.get(*slice_adjacency).ok_or_else(|| invalid(format!("adjacency {k}: no slice adjacency {slice_adjacency}")))?;
                if [first + e.0, first + e.1] != *cells {
                    return Err(invalid(format!("adjacency {k}: not slice adjacency {slice_adjacency} of sector {sector}")));
                }
                (*cells, sl.dv_free[*slice_adjacency])
            }
            Adjacency3::Segment { cells, critical, u1, u2, u3 } => {
                let (tl, tr) = sector_samples(cert, k, *critical, u1)?;
                let (x, y) = (bounded_rat(u2, "segment u2")?, bounded_rat(u3, "segment u3")?);
                if !root_free_on(&along_u1(dv, &x, &y), &tl, &tr) {
                    return Err(invalid(format!("adjacency {k}: the segment meets the DV")));
                }
                check_ends(cert, slices, k, *critical, cells, [&x, &y], [&x, &y])?;
                (*cells, true)
            }
            Adjacency3::Line { cells, critical, u1, from, to } => {
                lines += 1;
                if lines > MAX_LINES {
                    return Err(malformed(format!("more than {MAX_LINES} line adjacencies: above the checker's limit")));
                }
                let (tl, tr) = sector_samples(cert, k, *critical, u1)?;
                let f = [bounded_rat(&from[0], "line from")?, bounded_rat(&from[1], "line from")?];
                let t = [bounded_rat(&to[0], "line to")?, bounded_rat(&to[1], "line to")?];
                let a = [tl, f[0].clone(), f[1].clone()];
                let b = [tr, t[0].clone(), t[1].clone()];
                let along = UPoly::from_mpoly(&dv.along_segment(&a, &b), 0).map_err(|e| invalid(format!("adjacency {k}: {e}")))?;
                if !root_free_on(&along, &Rational::from(0), &Rational::from(1)) {
                    return Err(invalid(format!("adjacency {k}: the line meets the DV")));
                }
                check_ends(cert, slices, k, *critical, cells, [&f[0], &f[1]], [&t[0], &t[1]])?;
                (*cells, true)
            }
        };
        if cells[0] >= n || cells[1] >= n {
            return Err(invalid(format!("adjacency {k}: no such cell")));
        }
        edges.push((cells[0], cells[1], free));
    }
    Ok(edges)
}

/// Step 6b: counts carried over DV-free adjacencies (`count_via`): each must name a DV-free
/// edge from the cell to a cell whose count is proven (by its slice, or by such an edge, in any
/// order), with the same count. Returns the proven counts by cell.
fn carried_counts(cert: &Cad3Certificate, slices: &[CheckedSlice], edges: &[(usize, usize, bool)]) -> Result<Vec<Option<usize>>, VerifyError> {
    let mut counts: Vec<Option<usize>> = cert.cells.iter().map(|c| slices[c.sector].counts[c.slice_cell]).collect();
    let mut pending: Vec<usize> = (0..cert.cells.len()).filter(|&i| cert.cells[i].count_via.is_some()).collect();
    while !pending.is_empty() {
        let before = pending.len();
        pending.retain(|&i| {
            let k = cert.cells[i].count_via.unwrap_or(usize::MAX);
            let Some(&(a, b, free)) = edges.get(k) else { return true };
            let other = if a == i { b } else { a };
            if !free || (a != i && b != i) || other == i {
                return true;
            }
            match counts[other] {
                Some(n) if Some(n) == cert.cells[i].count => {
                    counts[i] = Some(n);
                    false
                }
                _ => true,
            }
        });
        if pending.len() == before {
            return Err(invalid(format!(
                "cell {}: its count_via does not name a DV-free adjacency to a cell with the same proven count",
                pending[0]
            )));
        }
    }
    Ok(counts)
}

/// Step 7: regions. Returns (regions by count, certified cells).
fn check_regions(cert: &Cad3Certificate, counts: &[Option<usize>], edges: &[(usize, usize, bool)]) -> Result<(std::collections::BTreeMap<usize, usize>, usize), VerifyError> {
    for (k, &(a, b, free)) in edges.iter().enumerate() {
        if !free {
            continue;
        }
        if let (Some(x), Some(y)) = (counts[a], counts[b]) {
            if x != y {
                return Err(invalid(format!("adjacency {k} joins cells with {x} and {y} poses across no DV: inconsistent")));
            }
        }
    }
    let mut region_of = vec![usize::MAX; counts.len()];
    let mut by = std::collections::BTreeMap::new();
    for (r, reg) in cert.regions.iter().enumerate() {
        if reg.id != r || reg.cells.is_empty() {
            return Err(invalid(format!("region {r}: wrong id or empty")));
        }
        for &id in &reg.cells {
            if id >= counts.len() || region_of[id] != usize::MAX {
                return Err(invalid(format!("region {r}: cell {id} missing or in two regions")));
            }
            if counts[id] != Some(reg.count) {
                return Err(invalid(format!("region {r}: cell {id} has no certified count {}", reg.count)));
            }
            region_of[id] = r;
        }
        *by.entry(reg.count).or_insert(0usize) += 1;
    }
    // connectivity of every region at once: union-find over the edges inside regions
    let mut parent: Vec<usize> = (0..counts.len()).collect();
    for &(a, b, _) in edges {
        if region_of[a] != usize::MAX && region_of[a] == region_of[b] {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra] = rb;
        }
    }
    for (r, reg) in cert.regions.iter().enumerate() {
        let root = find(&mut parent, reg.cells[0]);
        if reg.cells.iter().any(|&c| find(&mut parent, c) != root) {
            return Err(invalid(format!("region {r} is not connected by the checked adjacencies")));
        }
    }
    let certified = counts.iter().filter(|c| c.is_some()).count();
    if counts.iter().zip(&region_of).any(|(c, r)| c.is_some() && *r == usize::MAX) {
        return Err(invalid("a certified cell is in no region"));
    }
    Ok((by, certified))
}

/// The root of x's class in a union-find forest (path halving).
fn find(p: &mut [usize], mut x: usize) -> usize {
    while p[x] != x {
        p[x] = p[p[x]];
        x = p[x];
    }
    x
}

/// Step 8: bounds on the connected components of the open box minus the DV, per count. Each
/// component is open, so it holds a point of some open cell, and then all of that cell (cells
/// are connected and avoid the DV); cells joined by a DV-free adjacency are in one component.
/// So the classes of the certified cells of count k under the DV-free edges number at least the
/// components with k poses, and one such cell proves there is at least one. Only valid when
/// every cell is certified (an undecided cell could be a component of its own).
fn component_bounds(counts: &[Option<usize>], edges: &[(usize, usize, bool)]) -> Option<std::collections::BTreeMap<usize, usize>> {
    if counts.iter().any(|c| c.is_none()) {
        return None;
    }
    let mut parent: Vec<usize> = (0..counts.len()).collect();
    for &(a, b, free) in edges {
        if free {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra] = rb;
        }
    }
    let mut classes: std::collections::BTreeMap<usize, std::collections::BTreeSet<usize>> = Default::default();
    for (i, c) in counts.iter().enumerate() {
        let root = find(&mut parent, i);
        classes.entry(c.unwrap_or(0)).or_default().insert(root);
    }
    Some(classes.into_iter().map(|(k, v)| (k, v.len())).collect())
}

/// Checks a `rps3/cad/3` certificate; Ok carries a one-line summary.
pub fn verify(v: &Value) -> Result<String, VerifyError> {
    let cert: Cad3Certificate = super::input::typed(v, "3D decomposition certificate")?;
    if cert.schema != CAD3_SCHEMA {
        return Err(malformed(format!("schema {:?} is not {CAD3_SCHEMA}", cert.schema)));
    }
    if cert.vars != ["u1", "u2", "u3"] {
        return Err(invalid("vars must be [\"u1\", \"u2\", \"u3\"]"));
    }
    let bx: Vec<Rational> = cert.bbox.iter().map(|s| bounded_rat(s, "box")).collect::<Result<_, _>>()?;
    if bx.iter().any(|b| *b <= 0) || (0..3).any(|k| bx[2 * k] >= bx[2 * k + 1]) {
        return Err(invalid("the box must be positive bounds lo < hi on each axis"));
    }
    let ubox: [Rational; 6] = std::array::from_fn(|i| Rational::from(&bx[i] * &bx[i]));
    // RPS3_VERIFY_STEPS=1 prints each step's wall-clock time to stderr (for docs/performance.md)
    let timed = std::env::var_os("RPS3_VERIFY_STEPS").is_some();
    let clock = std::time::Instant::now();
    let step = |name: &str| {
        if timed {
            eprintln!("[{:8.2} s] {name}", clock.elapsed().as_secs_f64());
        }
    };
    let (dv, factors) = verified_dv_factors(v, &cert)?;
    step("DV certificate verified");
    let raw = recomputed_u3_projection(&factors, &ubox);
    step("u3-projection recomputed");
    let level2 = check_level2(&cert, &raw)?;
    let level1 = level1_of(&level2, &ubox)?;
    step("level 2 checked, level 1 computed");
    let mut degrees1: Vec<usize> = level1.iter().map(|g| g.degree().unwrap_or(0)).collect();
    degrees1.sort_unstable();
    if cert.projection.level1_degrees != degrees1 {
        return Err(invalid(format!(
            "projection: the recomputed level-1 degrees are {degrees1:?}, the file says {:?}",
            cert.projection.level1_degrees
        )));
    }
    let basis = check_basis(&cert, &level1)?;
    step("basis checked");
    let crit = check_critical_values(&cert, &basis, &ubox[0], &ubox[1])?;
    step("critical values checked");
    let slices = check_sectors(v, &cert, &dv, &level2, &crit, &ubox)?;
    step("sector slices checked");
    let edges = check_adjacencies(&cert, &dv, &slices)?;
    step("adjacencies checked");
    let counts = carried_counts(&cert, &slices, &edges)?;
    let (by, certified) = check_regions(&cert, &counts, &edges)?;
    let by: Vec<String> = by.iter().map(|(n, k)| format!("{k} with {n} poses")).collect();
    let components = match component_bounds(&counts, &edges) {
        Some(b) => {
            let parts: Vec<String> = b.iter().map(|(n, &m)| if m == 1 { format!("exactly 1 with {n} poses") } else { format!("1 to {m} with {n} poses") }).collect();
            format!("; connected components of the open box minus the DV: {}", parts.join(", "))
        }
        None => String::new(),
    };
    let design = super::input::read_design(v)?;
    Ok(format!(
        "3D decomposition of OM{} ({}; DV from its verified certificate; projection recomputed): {} critical rho1 values, {} sectors, {} open cells ({certified} certified, {} undecided), {} adjacencies, {} regions ({}){components}",
        cert.om,
        super::input::design_text(&design),
        crit.len(),
        slices.len(),
        cert.cells.len(),
        cert.cells.len() - certified,
        edges.len(),
        cert.regions.len(),
        by.join(", ")
    ))
}
