//! Point location in a stored slice decomposition (a `rps3/slice/1` document), without solving.
//!
//! The proof is exact: with u = rho^2 of the free legs, the x-column is found by comparing u_x
//! with the isolating intervals of the critical values (each interval holds exactly one root of
//! the projection polynomial Q; inside an interval the sign of Q at u_x against its signs at the
//! ends decides the side, bisecting as needed); the cell in the column is the number of roots of
//! f(u_x, y) in (ylo, u_y), counted by exact isolation, with f(u_x, u_y) != 0.

use super::doc::RHO_NAMES;
use super::slice::{at_x, count_inside};
use crate::poly::parse_poly;
use crate::poly::upoly::UPoly;
use crate::robot::parse_positive_rational;
use rug::Rational;
use serde_json::Value;
use std::cmp::Ordering;

/// Where a point is.
#[derive(Clone, Debug, PartialEq)]
pub enum Location {
    /// In open cell `cell` (column, index), with its count (None if undecided).
    Cell { cell: usize, column: usize, index: usize, count: Option<usize>, region: Option<usize> },
    /// On the critical line of critical value `critical` (not an open cell).
    CriticalLine { critical: usize },
    /// On the DV slice curve (f = 0 at the point).
    OnCurve { column: usize },
    /// Outside the open box.
    OutsideBox,
}

/// The location and the exact facts that prove it (one line each).
#[derive(Clone, Debug)]
pub struct Located {
    pub location: Location,
    pub proof: Vec<String>,
}

fn field<'a>(v: &'a Value, k: &str) -> Result<&'a Value, String> {
    v.get(k).ok_or_else(|| format!("decomposition has no field {k:?}"))
}
fn rat(v: &Value) -> Result<Rational, String> {
    let s = v.as_str().ok_or("expected a rational as a string")?;
    s.parse::<Rational>().map_err(|e| format!("bad rational {s:?}: {e}"))
}

/// Locates the joint position `rho` (three lengths) in document `doc`.
pub fn locate(doc: &Value, rho: &[Rational; 3]) -> Result<Located, String> {
    let fixed_name = field(doc, "fixed")?.as_str().ok_or("bad \"fixed\"")?;
    let fixed = RHO_NAMES.iter().position(|n| *n == fixed_name).ok_or("bad \"fixed\"")?;
    let r_fixed = rat(field(doc, fixed_name)?)?;
    if rho[fixed] != r_fixed {
        return Err(format!("{fixed_name} = {} but the decomposition is the slice {fixed_name} = {r_fixed}", rho[fixed]));
    }
    let free: Vec<usize> = (0..3).filter(|&i| i != fixed).collect();
    let vars_v = field(doc, "vars")?.as_array().ok_or("bad \"vars\"")?;
    let vars: Vec<&str> = vars_v.iter().filter_map(|v| v.as_str()).collect();
    if vars.len() != 2 {
        return Err("bad \"vars\"".into());
    }
    let f = parse_poly(field(doc, "slice_poly")?.as_str().ok_or("bad slice_poly")?, &vars).map_err(|e| e.to_string())?;
    let qpoly = UPoly::parse(field(doc, "projection")?.as_str().ok_or("bad projection")?, "x").map_err(|e| e.to_string())?;
    let bx: Vec<Rational> = field(doc, "box")?.as_array().ok_or("bad box")?.iter().map(rat).collect::<Result<_, _>>()?;
    if bx.len() != 4 {
        return Err("bad box".into());
    }
    let ux = Rational::from(&rho[free[0]] * &rho[free[0]]);
    let uy = Rational::from(&rho[free[1]] * &rho[free[1]]);
    let sq = |r: &Rational| Rational::from(r * r);
    let (xl, xh, yl, yh) = (sq(&bx[0]), sq(&bx[1]), sq(&bx[2]), sq(&bx[3]));
    let mut proof = Vec::new();
    if !(xl < ux && ux < xh && yl < uy && uy < yh) {
        return Ok(Located { location: Location::OutsideBox, proof: vec!["the point is not in the open box".into()] });
    }
    proof.push(format!("{} = {ux}, {} = {uy} (exact squares)", vars[0], vars[1]));
    // column
    let crit = field(doc, "critical")?.as_array().ok_or("bad critical")?;
    let column = match interval_of(crit, &qpoly, &ux, &mut proof)? {
        Ok(c) => c,
        Err(k) => {
            proof.push(format!("Q({ux}) = 0: the point is on critical line {k}"));
            return Ok(Located { location: Location::CriticalLine { critical: k }, proof });
        }
    };
    proof.push(format!(
        "{} is right of {} critical value(s) and left of the others (exact comparisons with their isolating intervals and signs of Q)",
        vars[0], column
    ));
    let g = at_x(&f, &ux);
    if g.sign_at(&uy) == Ordering::Equal {
        proof.push(format!("f({ux}, {uy}) = 0"));
        return Ok(Located { location: Location::OnCurve { column }, proof });
    }
    let index = count_inside(&g, &yl, &uy);
    proof.push(format!("f({ux}, {}) != 0 and f({ux}, y) has {index} real root(s) in ({yl}, {uy}) (exact isolation)", vars[1]));
    let cols = field(doc, "columns")?.as_array().ok_or("bad columns")?;
    let col = cols.get(column).ok_or("column missing")?;
    let ids = field(col, "cells")?.as_array().ok_or("bad cells")?;
    let total = count_inside(&g, &yl, &yh);
    if total + 1 != ids.len() {
        return Err(format!("the fibre has {total} roots but column {column} has {} cells: inconsistent decomposition", ids.len()));
    }
    let cell = ids.get(index).and_then(|v| v.as_u64()).ok_or("cell missing")? as usize;
    let cells = field(doc, "cells")?.as_array().ok_or("bad cells")?;
    let count = cells.get(cell).and_then(|c| c.get("count")).and_then(|c| c.as_u64()).map(|c| c as usize);
    let region = field(doc, "regions")?
        .as_array()
        .and_then(|rs| rs.iter().find(|r| r.get("cells").and_then(|c| c.as_array()).map_or(false, |c| c.iter().any(|x| x.as_u64() == Some(cell as u64)))))
        .and_then(|r| r.get("id")).and_then(|i| i.as_u64()).map(|i| i as usize);
    Ok(Located { location: Location::Cell { cell, column, index, count, region }, proof })
}

/// The side of a point u of an isolating interval (lo, hi) of one simple root of q, from the
/// signs of q at lo and at u: Equal when u is the root, Less when u is below it.
fn side_by_sign(at_lo: Ordering, at_u: Ordering) -> Ordering {
    if at_u == Ordering::Equal {
        Ordering::Equal
    } else if at_u == at_lo {
        Ordering::Less
    } else {
        Ordering::Greater
    }
}

/// The open interval between the listed critical values (isolating intervals `lo, hi` with one
/// root of `q` each, or `exact` values) that holds `u`: `Ok(Ok(k))` for right of k of them,
/// `Ok(Err(k))` when u is critical value k. Inside an isolating interval the sign of q at u
/// against its sign at the ends decides the side (q must change sign there, checked).
fn interval_of(crit: &[Value], q: &UPoly, u: &Rational, proof: &mut Vec<String>) -> Result<Result<usize, usize>, String> {
    let mut column = 0usize;
    for (k, c) in crit.iter().enumerate() {
        let side = if let Some(e) = c.get("exact") {
            let e = rat(e)?;
            proof.push(format!("critical value {k} = {e} (exact)"));
            u.cmp(&e)
        } else {
            let lo = rat(field(c, "lo")?)?;
            let hi = rat(field(c, "hi")?)?;
            if *u <= lo {
                Ordering::Less
            } else if *u >= hi {
                Ordering::Greater
            } else {
                let slo = q.sign_at(&lo);
                let shi = q.sign_at(&hi);
                if slo == Ordering::Equal || shi == Ordering::Equal || slo == shi {
                    return Err(format!("critical value {k}: the interval does not show a sign change of Q"));
                }
                let s = q.sign_at(u);
                proof.push(format!("critical value {k} in ({lo}, {hi}): sign Q(lo) = {slo:?}, sign Q(u) = {s:?}"));
                side_by_sign(slo, s)
            }
        };
        match side {
            Ordering::Greater => column = k + 1,
            Ordering::Equal => return Ok(Err(k)),
            Ordering::Less => break,
        }
    }
    Ok(Ok(column))
}

/// Where a joint position is in a 3D decomposition (`rps3/cad/3`).
#[derive(Clone, Debug, PartialEq)]
pub enum Location3 {
    /// In open 3D cell `cell`: the sweep of cell `slice_cell` of sector `sector`'s sample slice.
    Cell { cell: usize, sector: usize, slice_cell: usize, count: Option<usize>, region: Option<usize> },
    /// rho1^2 is critical value `critical`: on a section plane (described, not a counted cell).
    SectionPlane { critical: usize },
    /// On a critical line of the slice at the point's rho1.
    CriticalLine,
    /// On the DV (f = 0 in the slice at the point's rho1).
    OnDv,
    OutsideBox,
}

/// The 3D location and the exact facts that prove it.
#[derive(Clone, Debug)]
pub struct Located3 {
    pub location: Location3,
    pub proof: Vec<String>,
}

/// Locates the joint position `rho` in a `rps3/cad/3` certificate, without a DKP solve: the
/// rho1-interval by exact comparison of rho1^2 with the critical values (inside an isolating
/// interval, the sign of its basis polynomial at rho1^2 against its sign at the ends); then the
/// column by the roots of level 2 at u1 below u2, the index by the roots of the DV fibre
/// P(u1, u2, y) below u3 (exact root counts; their totals must be the sample slice's, the
/// delineability claim of the projection), which name the 3D cell. The DV must be the
/// committed DV of the OM. The facts used from the file are its claims: verify
/// it first (`rps3 locate --decomposition` does).
pub fn locate3(doc: &Value, rho: &[Rational; 3]) -> Result<Located3, String> {
    let cert: crate::cert::cad3::Cad3Certificate = serde_json::from_value(doc.clone()).map_err(|e| format!("not a rps3/cad/3 certificate: {e}"))?;
    locate3_in(&cert, rho)
}

/// [`locate3`] on the typed certificate (parse it once to locate many points).
pub fn locate3_in(cert: &crate::cert::cad3::Cad3Certificate, rho: &[Rational; 3]) -> Result<Located3, String> {
    use super::slice::roots_inside;
    let om = match cert.om {
        1 => crate::robot::Om::One,
        2 => crate::robot::Om::Two,
        _ => return Err("bad \"om\"".into()),
    };
    let parse = |s: &str| s.parse::<Rational>().map_err(|_| format!("bad number {s:?}"));
    let bx: Vec<Rational> = cert.bbox.iter().map(|s| parse(s)).collect::<Result<_, _>>()?;
    let u: Vec<Rational> = rho.iter().map(|r| Rational::from(r * r)).collect();
    let sq = |r: &Rational| Rational::from(r * r);
    if (0..3).any(|k| !(sq(&bx[2 * k]) < u[k] && u[k] < sq(&bx[2 * k + 1]))) {
        return Ok(Located3 { location: Location3::OutsideBox, proof: vec!["the point is not in the open box".into()] });
    }
    let mut proof = vec![format!("u = ({}, {}, {}) (exact squares of rho)", u[0], u[1], u[2])];
    let dv = parse_poly(&cert.dv_certificate.poly, &["u1", "u2", "u3"]).map_err(|e| e.to_string())?;
    let committed = super::dvcache::dv_poly(om)?;
    if dv.primitive_part() != committed.poly.primitive_part() {
        return Err(format!("the certificate's DV is not the committed DV of OM{}", om.number()));
    }
    let basis: Vec<UPoly> = cert
        .critical_basis
        .iter()
        .map(|c| c.iter().map(|x| x.parse::<rug::Integer>().map_err(|_| "bad basis coefficient".to_string())).collect::<Result<Vec<_>, _>>().map(UPoly::from_coeffs))
        .collect::<Result<_, _>>()?;
    let mut sector = 0usize;
    for (k, c) in cert.critical.iter().enumerate() {
        let (lo, hi) = (parse(&c.lo)?, parse(&c.hi)?);
        let b = basis.get(c.basis).ok_or("bad basis index")?;
        let side = if u[0] < lo {
            Ordering::Less
        } else if u[0] > hi {
            Ordering::Greater
        } else if lo == hi {
            Ordering::Equal
        } else {
            let (slo, s) = (b.sign_at(&lo), b.sign_at(&u[0]));
            proof.push(format!("critical value {k} in [{lo}, {hi}]: sign of basis {} at lo {slo:?}, at u1 {s:?}", c.basis));
            side_by_sign(slo, s)
        };
        match side {
            Ordering::Greater => sector = k + 1,
            Ordering::Equal => {
                proof.push(format!("rho1^2 = {} is critical value {k}", u[0]));
                return Ok(Located3 { location: Location3::SectionPlane { critical: k }, proof });
            }
            Ordering::Less => break,
        }
    }
    proof.push(format!("u1 is in open rho1-interval {sector} (exact comparisons with the {} critical values)", cert.critical.len()));
    let sec = cert.sectors.get(sector).ok_or("sector missing")?;
    let cols = &sec.slice.columns;
    // Column: the roots in the open u2-range of level 2 at u1 (the sample slice's projection is
    // level 2 at its sample, checked; over the sector the number of such roots is constant), the
    // point's column is the number of them below u2.
    let (xl, xh, yl, yh) = (sq(&bx[2]), sq(&bx[3]), sq(&bx[4]), sq(&bx[5]));
    let mut lt = UPoly::one();
    for (k, g) in cert.projection.level2.iter().enumerate() {
        let g = parse_poly(g, &["u1", "u2"]).map_err(|e| format!("projection.level2[{k}]: {e}"))?;
        let gt = UPoly::from_mpoly(&g.eval_var(0, &u[0]), 1).map_err(|e| e.to_string())?;
        if gt.is_zero() {
            return Err("a level-2 polynomial vanishes at the point's u1 (contradicts the certificate)".into());
        }
        if !gt.is_constant() {
            lt = &lt * &gt.square_free_part();
        }
    }
    let lt = lt.square_free_part();
    if !lt.is_constant() && lt.sign_at(&u[1]) == Ordering::Equal {
        proof.push(format!("u2 = {} is a root of level 2 at u1: on a critical line of the point's slice", u[1]));
        return Ok(Located3 { location: Location3::CriticalLine, proof });
    }
    let crit = roots_inside(&lt, &xl, &xh);
    if crit.len() + 1 != cols.len() {
        return Err("level 2 at the point's u1 does not have the sample slice's number of critical values (contradicts the certificate)".into());
    }
    let col = crit.into_iter().filter(|r| r.clone().cmp_rational(&u[1]) == Ordering::Less).count();
    // Index: the roots of the DV fibre P(u1, u2, y) in the open u3-range below u3.
    let fibre = dv.eval_var(1, &u[1]).eval_var(0, &u[0]);
    let fibre = UPoly::from_mpoly(&fibre, 2).map_err(|e| e.to_string())?;
    if fibre.is_zero() || fibre.sign_at(&u[2]) == Ordering::Equal {
        proof.push(format!("P({}, {}, {}) = 0", u[0], u[1], u[2]));
        return Ok(Located3 { location: Location3::OnDv, proof });
    }
    let sections = roots_inside(&fibre.square_free_part(), &yl, &yh);
    if sections.len() != cols[col].sections.len() {
        return Err("the DV fibre at the point does not have its column's number of sections (contradicts the certificate)".into());
    }
    let idx = sections.into_iter().filter(|r| r.clone().cmp_rational(&u[2]) == Ordering::Less).count();
    proof.push(format!("level 2 at u1 = {}: {} roots in the u2-range, {col} below u2: column {col} (exact)", u[0], cols.len() - 1));
    proof.push(format!("DV fibre over (u1, u2): {} roots in the u3-range, {idx} below u3, P != 0 at the point (exact)", cols[col].sections.len()));
    let slice_cell = *cols[col].cells.get(idx).ok_or("cell missing in the sample slice")?;
    let cell = sec.first_cell + slice_cell;
    let rec = cert.cells.get(cell).ok_or("3D cell missing")?;
    if rec.id != cell || rec.sector != sector {
        return Err(format!("3D cell {cell} is not listed as cell {cell} of sector {sector}"));
    }
    let region = cert.regions.iter().find(|r| r.cells.contains(&cell)).map(|r| r.id);
    proof.push(format!("column {col}, index {idx} of the sample slice rho1 = {} is slice cell {slice_cell}: 3D cell {cell}", sec.sample_rho1));
    Ok(Located3 { location: Location3::Cell { cell, sector, slice_cell, count: rec.count, region }, proof })
}

/// Parses "R1,R2,R3" (positive rationals).
pub fn parse_rho3(s: &str) -> Result<[Rational; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected three lengths R1,R2,R3, got {s:?}"));
    }
    let v: Vec<Rational> = parts.iter().map(|p| parse_positive_rational(p)).collect::<Result<_, _>>()?;
    Ok([v[0].clone(), v[1].clone(), v[2].clone()])
}
