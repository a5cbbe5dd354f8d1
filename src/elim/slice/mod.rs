//! Slices of the discriminant variety: one leg length fixed at a rational value.
//!
//! With rho_i = r fixed, u_i = r^2 is substituted into P(u1, u2, u3); the slice is the exact
//! bivariate polynomial in the two remaining squared lengths (u_j, u_k), j < k, made primitive.
//! Curves in (rho_j, rho_k) are obtained by u = rho^2 (see [`Slice::in_rho`]).

pub mod cusps;
pub mod cusp_cert;
pub mod preimage;

use super::dv::{Dv, U_NAMES};
use crate::poly::MPoly;
use rug::Rational;

/// The DV restricted to rho_{fixed+1} = r.
#[derive(Clone, Debug)]
pub struct Slice {
    /// 0, 1 or 2: which leg length is fixed.
    pub fixed: usize,
    /// The fixed leg length rho (not squared).
    pub rho: Rational,
    /// Names of the two remaining variables, e.g. ["u2", "u3"].
    pub vars: [&'static str; 2],
    /// The slice polynomial in (u_j, u_k): primitive over Z.
    pub poly: MPoly,
    /// The slices of the DV's irreducible factors (each primitive; they may factor further).
    pub factors: Vec<MPoly>,
}

/// Restricts a polynomial in (u1, u2, u3) to u_fixed = value, as a polynomial in the other two.
pub fn restrict(p: &MPoly, fixed: usize, value: &Rational) -> MPoly {
    let q = p.eval_var(fixed, value);
    let keep: Vec<usize> = (0..3).filter(|&i| i != fixed).collect();
    // map old index -> new index (the fixed variable no longer occurs)
    let map: Vec<usize> = (0..3).map(|i| keep.iter().position(|&k| k == i).unwrap_or(0)).collect();
    MPoly::from_terms(2, q.terms().map(|(e, c)| (map_exps(e, fixed, &map), c.clone())))
}

fn map_exps(e: &[u32], fixed: usize, map: &[usize]) -> Vec<u32> {
    let mut out = vec![0u32; 2];
    for (i, &k) in e.iter().enumerate() {
        if i != fixed {
            out[map[i]] += k;
        }
    }
    out
}

/// The slice rho_{fixed+1} = rho of a DV (rho > 0 is the caller's business; any rational works).
pub fn slice(dv: &Dv, fixed: usize, rho: &Rational) -> Slice {
    assert!(fixed < 3, "fixed must be 0, 1 or 2");
    let u = Rational::from(rho * rho);
    let poly = restrict(&dv.poly, fixed, &u);
    let poly = if poly.is_zero() { poly } else { poly.primitive_part() };
    let factors = dv
        .factors
        .iter()
        .map(|f| {
            let s = restrict(f, fixed, &u);
            if s.is_zero() { s } else { s.primitive_part() }
        })
        .collect();
    let names: Vec<&'static str> = (0..3).filter(|&i| i != fixed).map(|i| U_NAMES[i]).collect();
    Slice { fixed, rho: rho.clone(), vars: [names[0], names[1]], poly, factors }
}

/// The slice rho1 = r.
pub fn slice_rho1(dv: &Dv, r: &Rational) -> Slice {
    slice(dv, 0, r)
}

impl Slice {
    /// The slice polynomial in (rho_j, rho_k): u -> rho^2.
    pub fn in_rho(&self) -> MPoly {
        MPoly::from_terms(2, self.poly.terms().map(|(e, c)| (vec![2 * e[0], 2 * e[1]], c.clone())))
    }
    /// Names of the variables of [`Slice::in_rho`].
    pub fn rho_vars(&self) -> [String; 2] {
        self.vars.map(|v| v.replace('u', "rho"))
    }
}
