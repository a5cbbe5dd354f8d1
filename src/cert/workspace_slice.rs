//! Certified basic regions of a workspace slice z = z0 (`rps3/workspace/slice/1`): the paper's
//! section 2.4 picture of one slice, as a proof.
//!
//! In the stereographic chart (s, t) of the slice (unit disk; `workspace::characteristic`) the
//! certificate gives the singular polynomial D_s and the characteristic polynomial K_s, a grid of
//! `grid` x `grid` closed cells of [-1, 1]^2, and regions: each the 4-connected union of the
//! cells wholly inside the open disk on which D_s and K_s have its two certified signs, grown from
//! one sample cell. Each region carries a DKP certificate at a rational joint position near its
//! sample pose's image, and joins are straight segments of the chart along which D_s keeps one
//! sign (so their ends lie in one aspect).
//!
//! The checker (`verify::workspace_slice`) re-derives everything the claim rests on: D_s from the
//! geometry (an exact identity at nodes), K_s by the exact identity DV(rho^2) (1 + m)^(4d) =
//! c D_s^2 K_s (c > 0) at nodes (the DV from its embedded, verified certificate), every cell's
//! signs by outward-rounded intervals, every region by its own flood fill, every count by the
//! DKP checker, every join by interval bisection, the symmetry and the separating rays exactly
//! and by intervals, and the claim's numbers from those.

use super::dv::DvCertificate;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const WORKSPACE_SLICE_SCHEMA: &str = "rps3/workspace/slice/1";

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSliceCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    /// The slice's height (exact rational).
    pub z: String,
    /// Cells per axis of [-1, 1]^2 in the chart (s, t): a power of two from 8 to 1024 (dyadic
    /// cell edges -1 + 2 j / grid).
    pub grid: usize,
    /// D_s(s, t) = det A(z, q(s, t)) (1 + s^2 + t^2)^9 (checked, not trusted).
    pub singular: String,
    /// K_s(s, t): DV(rho^2(z, q(s, t))) (1 + s^2 + t^2)^(4d) = c D_s^2 K_s with c > 0 (checked).
    pub characteristic: String,
    /// The DV of this mode and design (or of an integer multiple of the design).
    pub dv_certificate: DvCertificate,
    pub regions: Vec<SliceRegionProof>,
    pub joins: Vec<RegionJoin>,
    pub claim: WorkspaceSliceClaim,
}

/// One certified region: grown by the checker from `sample_cell` over 4-adjacent cells with the
/// same certified signs; its count is that of the DKP certificate.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SliceRegionProof {
    pub id: usize,
    /// The cell (j along s, k along t) whose centre is the sample pose.
    pub sample_cell: [usize; 2],
    #[schemars(range(min = -1, max = 1))]
    pub det_a_sign: i8,
    /// Sign of K_s on the region, which is that of the DV at the joint images of its poses.
    #[schemars(range(min = -1, max = 1))]
    pub characteristic_sign: i8,
    /// Number of cells of the region.
    pub cells: usize,
    /// The exact joint position of the DKP certificate: the DV has the region's sign on the box
    /// spanned by rho^2 and the sample pose's squared lengths, so the count there is the region's.
    pub rho: [String; 3],
    /// Poses of this mode at rho (the DKP certificate's claim).
    pub poses: usize,
    /// The DKP certificate at rho (`rps3/dkp/3` or `/5`), checked by the DKP checker.
    pub certificate: serde_json::Value,
}

/// A polyline of the chart from the sample of `regions[0]` to that of `regions[1]` (exact
/// points, the ends being the two sample cell centres), along which D_s has the regions' common
/// det A sign: the two regions lie in one aspect (a DKP count may change along it, where it
/// crosses K_s = 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RegionJoin {
    pub regions: [usize; 2],
    pub points: Vec<[String; 2]>,
}

/// What is proven; every number is recomputed by the checker and must be equal.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSliceClaim {
    /// Cells wholly inside the open disk.
    pub disk_cells: usize,
    /// Of those, cells on which D_s and K_s both have a certified sign.
    pub certified_cells: usize,
    /// Cells of the listed regions.
    pub region_cells: usize,
    /// Distinct basic regions (connected components of {D_s K_s != 0} in the open disk) the
    /// listed regions lie in, at least: regions of other signs or counts, or whose flood fills
    /// through all cells not of opposite certified sign never meet.
    pub basic_regions_at_least: usize,
    /// Classes of signs separated by three rays: D_s and K_s are invariant under the rotation by
    /// 120 degrees of (s, t) (checked exactly), and on the half-axis `ray` (and so on its two
    /// rotations) no point of the open disk has the class's signs; so each basic region of the
    /// class lies in one of the three open sectors.
    pub separating_stars: Vec<RayStar>,
    /// Regions joined into one aspect (slice of a component of det A != 0) by the joins: sorted
    /// lists of region ids, sorted by their first id; each region in exactly one list.
    pub aspect_groups: Vec<Vec<usize>>,
}

/// A star of three rays (the half-axis from the origin to the circle point `ray` = (s, t), one
/// of (0, -1), (0, 1), (-1, 0), (1, 0), and its rotations by 120 and 240 degrees) that no basic
/// region of signs `class` = [det A sign, K_s sign] crosses.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RayStar {
    pub class: [i8; 2],
    pub ray: [i8; 2],
}
