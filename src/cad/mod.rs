//! Cylindrical algebraic decompositions of joint space with a certified DKP count per cell.
//!
//! - [`sample`]: rational sample points (rational rho with rho^2 in a given interval);
//! - [`slice`]: the 2D CAD of a slice rho_i = r w.r.t. the DV slice curve and the box edges,
//!   DKP counts per open cell, adjacencies and regions;
//! - [`cusp_curves`]: the cusp curves with exact projection polynomials, points per slice;
//! - [`overlay`]: both modes on one map (a slice decomposed for both DV curves, pairs of counts);
//! See docs/cad.md for what is proven and how.

pub mod sample;
pub mod slice;
pub mod doc;
pub mod locate;

pub use slice::{decompose, SliceCad, SliceSpec};
pub mod bivariate;
pub mod project3d;
pub mod cad3d;
pub mod doc3d;
pub mod cusps;
pub mod dvcache;
pub mod plot;
pub mod overlay;
pub mod cusp_curves;
pub mod cusp_tubes;

use crate::poly::MPoly;
use crate::robot::dkp_system;
use crate::solve::SolveOptions;

/// Wall-clock seconds of the phases of [`slice_with_counts_timed`] (for benchmarks and reports).
#[derive(Clone, Debug, Default)]
pub struct SliceTimings {
    /// The exact DV of the OM: parsed from the embedded DV certificate (`dvcache`).
    pub dv: f64,
    /// Restriction of the DV to the slice.
    pub slice: f64,
    /// The CAD itself: projection, root isolation, samples, adjacencies.
    pub decompose: f64,
    /// The certified DKP solves at the cell samples (`crate::solve`).
    pub counts: f64,
    /// Singular-point candidates (only when asked for).
    pub cusps: f64,
}

/// The slice CAD of the robot `spec.design` with certified counts; also returns the DV polynomial
/// P(u1, u2, u3) it was sliced from (computed by `crate::elim`).
pub fn slice_with_counts(spec: &SliceSpec, tries: usize) -> Result<(SliceCad, MPoly), String> {
    slice_with_counts_timed(spec, tries).map(|(c, p, _)| (c, p))
}

/// [`slice_with_counts`] and the time of each phase.
pub fn slice_with_counts_timed(spec: &SliceSpec, tries: usize) -> Result<(SliceCad, MPoly, SliceTimings), String> {
    let mut t = SliceTimings::default();
    let clock = std::time::Instant::now();
    let proven = dvcache::proven_dv(&spec.design, spec.om)?;
    let dv = &proven.dv;
    t.dv = clock.elapsed().as_secs_f64();
    let clock = std::time::Instant::now();
    let s = dvcache::slice_poly(dv, spec.fixed, &spec.rho);
    t.slice = clock.elapsed().as_secs_f64();
    let clock = std::time::Instant::now();
    let mut cad = decompose(spec, &s)?;
    t.decompose = clock.elapsed().as_secs_f64();
    let clock = std::time::Instant::now();
    cad.count(&dkp_system(&spec.design, spec.om), &SolveOptions::default(), tries);
    t.counts = clock.elapsed().as_secs_f64();
    Ok((cad, dv.poly.clone(), t))
}
