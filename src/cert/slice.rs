//! The slice certificate (`rps3/slice/1`): a cylindrical decomposition of one slice of joint
//! space (one leg length fixed) with a certified DKP count per open cell.
//!
//! Claim: in the open box of the two free squared lengths `vars`, the DV restricted to the
//! slice (`slice_poly`, derived by the checker from the embedded, verified `dv_certificate`)
//! cuts the box into the listed cells; each cell's count is proven by the DKP certificate at its
//! sample; `regions` are unions of cells of one count joined by proven adjacencies. Exact
//! numbers are rationals written as strings. Fields the checker does not need are optional
//! descriptions for people (a column's `id`, `sep`, `sample_u`; a cell's `column`, `index`,
//! decimal `rho` ranges, `gap`, `description`, `status`, `tries`, `sample_poses`; `cusps`,
//! `inconsistencies`): absent, nothing is lost; present, they must have their type.

use super::dv::DvCertificate;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const SLICE_SCHEMA: &str = "rps3/slice/1";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SliceCertificate {
    pub schema: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    /// The fixed leg: "rho1", "rho2" or "rho3"; its length is the field of that name.
    pub fixed: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho1: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho2: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho3: Option<String>,
    pub g: String,
    pub h: String,
    /// The open box lo < u < hi of the two free squared lengths: [lo1, hi1, lo2, hi2].
    #[serde(rename = "box")]
    pub bbox: [String; 4],
    /// The two free squared lengths, e.g. ["u2", "u3"].
    pub vars: [String; 2],
    /// The DV certificate of the same mode and design (the certificate form carries it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dv_certificate: Option<DvCertificate>,
    /// A bare DV polynomial: only in a document whose DV had no certificate at hand (no
    /// checker accepts such a document).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dv: Option<String>,
    pub slice_poly: String,
    /// The projection polynomial in x (the first free variable) whose roots are `critical`.
    pub projection: String,
    pub critical: Vec<AlgebraicValue>,
    pub columns: Vec<SliceColumn>,
    pub cells: Vec<SliceCell>,
    pub adjacencies: Vec<SliceAdjacency>,
    pub regions: Vec<SliceRegion>,
    pub cells_with_solutions: Vec<usize>,
    /// The producer's singular points of the slice curve (decimal; certified by `rps3 cusps`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cusps: Option<serde_json::Value>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inconsistencies: Option<Vec<String>>,
}

/// An algebraic number: an exact rational, or an open isolating interval of a root of the
/// polynomial named by the context.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum AlgebraicValue {
    Exact(ExactValue),
    Isolated(IsolatedRoot),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExactValue {
    pub exact: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IsolatedRoot {
    pub lo: String,
    pub hi: String,
}

/// One column: the open interval between consecutive critical values (separated by `sep`),
/// its sample and the sections (roots of the fibre) over it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SliceColumn {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sep: Option<[String; 2]>,
    pub sample_rho: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sample_u: Option<String>,
    pub sections: Vec<AlgebraicValue>,
    pub cells: Vec<usize>,
}

/// One open cell: between two consecutive sections of its column.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SliceCell {
    pub id: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub index: Option<usize>,
    /// Decimal ranges of the two free lengths (named by the free legs), for people.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho1: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho2: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho3: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap: Option<[String; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The sample lengths of the two free legs (exact; the column's `sample_rho` first).
    pub sample: [String; 2],
    pub count: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub status: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tries: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sample_poses: Option<Vec<SamplePose>>,
    /// The DKP certificate at the sample (`rps3/dkp/3` or `/5`), checked by the DKP checker.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certificate: Option<serde_json::Value>,
}

/// A pose at a cell's sample, decimal, for people (the proof is the certificate).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SamplePose {
    pub z: f64,
    pub x: f64,
    pub y: f64,
    pub quaternion: [f64; 4],
    pub det_a_sign: Option<i8>,
}

/// Two cells that touch: across a section of one column, or across a critical value along a
/// horizontal segment y free of the curve for x in [x_lo, x_hi].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum SliceAdjacency {
    Section { cells: [usize; 2], column: usize, section: usize },
    Path { cells: [usize; 2], critical: usize, x: [String; 2], y: String },
}

/// Cells of one count joined through proven adjacencies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SliceRegion {
    pub id: usize,
    pub count: usize,
    pub cells: Vec<usize>,
}
