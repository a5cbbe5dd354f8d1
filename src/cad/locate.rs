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
    let mut column = 0usize;
    for (k, c) in crit.iter().enumerate() {
        let side = if let Some(e) = c.get("exact") {
            let e = rat(e)?;
            proof.push(format!("critical value {k} = {e} (exact)"));
            ux.cmp(&e)
        } else {
            let lo = rat(field(c, "lo")?)?;
            let hi = rat(field(c, "hi")?)?;
            if ux <= lo {
                Ordering::Less
            } else if ux >= hi {
                Ordering::Greater
            } else {
                // inside the isolating interval (one root alpha of Q, a sign change): the sign
                // of Q at u_x tells the side of alpha
                let slo = qpoly.sign_at(&lo);
                let shi = qpoly.sign_at(&hi);
                if slo == Ordering::Equal || shi == Ordering::Equal || slo == shi {
                    return Err(format!("critical value {k}: the interval does not show a sign change of Q"));
                }
                let s = qpoly.sign_at(&ux);
                proof.push(format!("critical value {k} in ({lo}, {hi}): sign Q(lo) = {slo:?}, sign Q(u) = {s:?}"));
                if s == Ordering::Equal {
                    Ordering::Equal
                } else if s == slo {
                    Ordering::Less
                } else {
                    Ordering::Greater
                }
            }
        };
        match side {
            Ordering::Greater => column = k + 1,
            Ordering::Equal => {
                proof.push(format!("Q({ux}) = 0: the point is on critical line {k}"));
                return Ok(Located { location: Location::CriticalLine { critical: k }, proof });
            }
            Ordering::Less => break,
        }
    }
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

/// Parses "R1,R2,R3" (positive rationals).
pub fn parse_rho3(s: &str) -> Result<[Rational; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected three lengths R1,R2,R3, got {s:?}"));
    }
    let v: Vec<Rational> = parts.iter().map(|p| parse_positive_rational(p)).collect::<Result<_, _>>()?;
    Ok([v[0].clone(), v[1].clone(), v[2].clone()])
}
