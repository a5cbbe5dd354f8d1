//! Cylindrical algebraic decompositions of joint space with a certified DKP count per cell.
//!
//! - [`sample`]: rational sample points (rational rho with rho^2 in a given interval);
//! - [`slice`]: the 2D CAD of a slice rho_i = r w.r.t. the DV slice curve and the box edges,
//!   DKP counts per open cell, adjacencies and regions;
//! See docs/cad.md for what is proven and how.

pub mod sample;
pub mod slice;
pub mod doc;
pub mod locate;

pub use slice::{decompose, SliceCad, SliceSpec};
pub mod cusps;
pub mod plot;

use crate::poly::MPoly;
use crate::robot::{dkp_system, Design};
use crate::solve::SolveOptions;

/// The slice CAD of the unit robot with certified counts; also returns the DV polynomial
/// P(u1, u2, u3) it was sliced from (computed by `crate::elim`).
pub fn slice_with_counts(spec: &SliceSpec, tries: usize) -> Result<(SliceCad, MPoly), String> {
    let dv = crate::elim::discriminant_variety(spec.om)?;
    let s = crate::elim::slice::slice(&dv, spec.fixed, &spec.rho);
    let mut cad = decompose(spec, &s.poly)?;
    cad.count(&dkp_system(&Design::unit(), spec.om), &SolveOptions::default(), tries);
    Ok((cad, dv.poly))
}
