//! Both operation modes on one map (issue 15, item 8): a slice rho_i = r decomposed with respect
//! to both modes' DV curves at once (the product of the two slice polynomials), so that every
//! open cell avoids both and carries the pair of certified counts (OM1, OM2) and their total, the
//! number of poses of the robot (0, 4, 8, 12 or 16).
//!
//! Each count is a certified DKP solve at the cell's sample, one per mode (the same solver and
//! certificates as `rps3 slice`); the cells are exact (the product curve's CAD). Not written as a
//! certificate kind: the per-mode slice certificates (`rps3 slice --om K --out`) are the
//! checkable form, and `rps3 locate` with both modes' 3D decompositions gives the pair at a point
//! from two verified certificates.

use super::dvcache::{proven_dv, slice_poly};
use super::slice::{decompose_product, regions_by_count, SliceCad, SliceSpec};
use crate::robot::{dkp_system, Design, Om};
use crate::solve::SolveOptions;
use rug::Rational;

/// A region of the overlay: a connected union of cells (through the decomposition's adjacencies)
/// with one pair of counts.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OverlayRegion {
    pub id: usize,
    pub om1: usize,
    pub om2: usize,
    pub total: usize,
    pub cells: Vec<usize>,
}

/// The overlay of one slice.
#[derive(Clone, Debug)]
pub struct OverlaySlice {
    /// The decomposition of the product curve, each cell's `count` the total of both modes.
    pub cad: SliceCad,
    /// Per cell: the certified counts of OM1 and OM2 (None: undecided).
    pub pairs: Vec<[Option<usize>; 2]>,
    pub regions: Vec<OverlayRegion>,
    /// Adjacent cells joined by a curve-free path with different counts (none expected).
    pub inconsistencies: Vec<String>,
}

impl OverlaySlice {
    pub fn undecided(&self) -> Vec<usize> {
        self.pairs.iter().enumerate().filter(|(_, p)| p[0].is_none() || p[1].is_none()).map(|(i, _)| i).collect()
    }
}

/// The overlay of the slice `fixed` = `rho` (0, 1, 2 for rho1, rho2, rho3) in `bbox` of the two
/// free lengths, for `design`.
pub fn overlay_slice(design: &Design, fixed: usize, rho: &Rational, bbox: [Rational; 4], tries: usize) -> Result<OverlaySlice, String> {
    let curve = |om| proven_dv(design, om).map(|p| slice_poly(&p.dv, fixed, rho));
    let curves = [curve(Om::One)?, curve(Om::Two)?];
    let spec = SliceSpec { om: Om::One, design: design.clone(), fixed, rho: rho.clone(), bbox };
    let mut one = decompose_product(&spec, &curves)?;
    let mut two = one.clone();
    two.spec.om = Om::Two;
    let opts = SolveOptions::default();
    one.count(&dkp_system(design, Om::One), &opts, tries);
    two.count(&dkp_system(design, Om::Two), &opts, tries);
    let pairs: Vec<[Option<usize>; 2]> = one.cells.iter().zip(&two.cells).map(|(a, b)| [a.count, b.count]).collect();
    // regions of equal pairs: the pair coded as one number (counts are at most 8 per mode)
    let codes: Vec<Option<usize>> = pairs.iter().map(|p| Some(17 * p[0]? + p[1]?)).collect();
    let (regions, _) = regions_by_count(&codes, &one.joins());
    let regions = regions.into_iter().map(|r| OverlayRegion { id: r.id, om1: r.count / 17, om2: r.count % 17, total: r.count / 17 + r.count % 17, cells: r.cells }).collect();
    let mut inconsistencies: Vec<String> = one.inconsistencies.iter().map(|s| format!("OM1: {s}")).collect();
    inconsistencies.extend(two.inconsistencies.iter().map(|s| format!("OM2: {s}")));
    let mut cad = one;
    for (c, p) in cad.cells.iter_mut().zip(&pairs) {
        c.count = match p {
            [Some(a), Some(b)] => Some(a + b),
            _ => None,
        };
    }
    cad.build_regions();
    Ok(OverlaySlice { cad, pairs, regions, inconsistencies })
}
