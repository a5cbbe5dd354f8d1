//! The 3D decomposition certificate (`rps3/cad/3`): a cylindrical decomposition of the open box
//! of joint space (squared lengths u1, u2, u3) into open 3D cells, each with a certified DKP
//! count, written by `rps3 cad --out` and re-checked by `rps3 verify` (src/verify/cad3.rs).
//!
//! Claim: let P be the DV of the mode and design (from the embedded, verified `dv_certificate`)
//! and the projection the one the checker recomputes from P's factors (level 2 in (u1, u2),
//! level 1 in u1; `projection` lists it for readers and must equal it). Every real root of the
//! level-1 polynomials in the open u1-range lies in exactly one of the `critical` intervals
//! (each a root of its `basis` polynomial, isolated); over each open u1-interval between two
//! consecutive critical values the level-2 polynomials are delineable, so each open cell of the
//! sector's sample slice (an embedded `rps3/slice/1` certificate at rho1 = `sample_rho1`, the
//! same DV) sweeps one open 3D cell avoiding the DV, with the sample cell's certified count.
//! Adjacencies are proven (inside a sector: the slice's; across a critical value: a segment in
//! u1 at fixed (u2, u3) free of the DV). Regions are unions of cells of one count joined by
//! proven adjacencies: each is connected. The planes u1 = critical value are not decomposed.

use super::dv::DvCertificate;
use super::slice::SliceCertificate;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const CAD3_SCHEMA: &str = "rps3/cad/3";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Cad3Certificate {
    pub schema: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    pub g: String,
    pub h: String,
    /// The open box of the lengths: [lo1, hi1, lo2, hi2, lo3, hi3] (rho, not u = rho^2).
    #[serde(rename = "box")]
    pub bbox: [String; 6],
    /// ["u1", "u2", "u3"]: the decomposition is in the squared lengths.
    pub vars: [String; 3],
    /// The DV and its proof; the checker verifies it and derives everything from its factors.
    pub dv_certificate: DvCertificate,
    pub projection: Projection3,
    /// Pairwise coprime square-free polynomials in u1, as integer coefficients from degree 0 up,
    /// whose roots are the level-1 roots: every level-1 polynomial is a constant times a
    /// product of some of them.
    pub critical_basis: Vec<Vec<String>>,
    /// The critical u1 values in the open u1-range, increasing, pairwise disjoint intervals.
    pub critical: Vec<CriticalValue>,
    /// One per open u1-interval: sectors.len() == critical.len() + 1.
    pub sectors: Vec<Sector3>,
    pub cells: Vec<Cell3>,
    pub adjacencies: Vec<Adjacency3>,
    pub regions: Vec<Region3>,
    /// What is proven and what is not, in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub claims: Option<String>,
    /// Wall-clock seconds per step of the producer, for people.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub timings: Option<Vec<Timing>>,
}

/// The projection: level 2 as polynomials in (u1, u2), level 1 by its degrees (for readers). The
/// checker recomputes the u3-projection of the DV's factors, checks that each of its square-free
/// parts is a constant times a product of distinct `level2` polynomials (exact division; every
/// listed polynomial used), computes level 1 from `level2` itself and refuses the file if its
/// degrees differ from `level1_degrees` (sorted). Level 1 is not written: OM1's has degree 418
/// and 5,000-bit coefficients; `critical_basis` carries its roots.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Projection3 {
    pub level2: Vec<String>,
    pub level1_degrees: Vec<usize>,
}

/// A critical value: the only root in the open (lo, hi) of `critical_basis[basis]`, and of no
/// other basis polynomial; lo == hi for a rational root (the basis polynomial vanishes there).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CriticalValue {
    pub basis: usize,
    pub lo: String,
    pub hi: String,
    /// Decimal rho1 = sqrt(u1), for people.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho1_approx: Option<f64>,
}

/// One open u1-interval and the slice at its sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sector3 {
    /// A rational length with sample_rho1^2 strictly between the two critical intervals.
    pub sample_rho1: String,
    /// Id of the 3D cell swept by the slice's cell 0; slice cell k sweeps cell first_cell + k.
    pub first_cell: usize,
    /// The slice certificate at rho1 = sample_rho1 over the (rho2, rho3) box, without its own
    /// `dv_certificate` (the decomposition's is used).
    pub slice: SliceCertificate,
}

/// A 3D open cell (redundant with the sectors, for readers and `rps3 locate`; checked).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Cell3 {
    pub id: usize,
    pub sector: usize,
    pub slice_cell: usize,
    pub count: Option<usize>,
    /// Absent when the count is the slice cell's certified one. Else the index of a DV-free
    /// adjacency (a segment, or a slice path) to a cell with a count: the sample's own DKP
    /// solve was undecided, and a connected set avoiding the DV has one count.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub count_via: Option<usize>,
    /// The sample lengths (rho1, rho2, rho3): the sector's sample and the slice cell's sample.
    pub sample: [String; 3],
}

/// Why two 3D cells touch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Adjacency3 {
    /// Adjacency `slice_adjacency` of sector `sector`'s slice, swept over the sector.
    Slice { cells: [usize; 2], sector: usize, slice_adjacency: usize },
    /// The segment {(t, u2, u3) : t in [u1[0], u1[1]]} (the squared samples of sectors
    /// `critical` and `critical + 1`) is free of the DV and joins the two cells.
    Segment { cells: [usize; 2], critical: usize, u1: [String; 2], u2: String, u3: String },
    /// The straight segment from (u1[0], from) to (u1[1], to) (squared lengths; u1: the squared
    /// samples of sectors `critical` and `critical + 1`) is free of the DV and joins the two
    /// cells: for cells thinner than their drift across the critical value.
    Line { cells: [usize; 2], critical: usize, u1: [String; 2], from: [String; 2], to: [String; 2] },
}

/// Cells of one count joined through proven adjacencies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Region3 {
    pub id: usize,
    pub count: usize,
    pub cells: Vec<usize>,
    /// Bounding box of the cells' samples in rho (decimal, for people).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sample_box: Option<[f64; 6]>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    pub step: String,
    pub seconds: f64,
}
