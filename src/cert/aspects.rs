//! The aspects certificates (`rps3/aspects/1`: stereographic chart, pose or chart space;
//! `rps3/aspects/2`: cube charts of the paper's chart).
//!
//! Claim: {det A != 0} of operation mode `om` for the design (g, h), in `space`, has at most
//! `claim.at_most` connected components. Proof: `trees`, adaptive subdivisions of the charts'
//! root boxes whose leaves the checker proves one by one (`verify::aspects`) and whose pieces
//! it joins itself; `classes` lists the classes it must find. The certificate carries nothing
//! else, so that no claim sits in the file unchecked.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const ASPECTS_SCHEMA_V1: &str = "rps3/aspects/1";
pub const ASPECTS_SCHEMA_V2: &str = "rps3/aspects/2";

/// An aspects certificate; `C` is the class row of its schema ([`ChartClass`] for schema 1,
/// [`CubeClass`] for schema 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AspectsCertificate<C> {
    pub schema: String,
    /// The design, exact positive rationals written as strings.
    pub g: String,
    pub h: String,
    /// 1 (q1 = 0) or 2 (q4 = 0).
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    pub space: Space,
    /// What the trees' coordinates mean: the schema's fixed text (checked when present).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<String>,
    /// One tree per sub-chart, in the schema's token language (3 trees in schema 1, 15 in 2).
    pub trees: Vec<String>,
    /// The classes of joined pieces the checker must find (checked when present).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub classes: Option<Vec<C>>,
    pub claim: AspectsClaim,
}

/// Schema 1.
pub type ChartCoverCertificate = AspectsCertificate<ChartClass>;
/// Schema 2.
pub type CubeCoverCertificate = AspectsCertificate<CubeClass>;

/// Which space the bound is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Space {
    /// The pose space of the mode: z times the rotations, q ~ -q (a projective plane).
    Pose,
    /// The paper's chart: z times the open hemisphere (chart coordinate > 0).
    Chart,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AspectsClaim {
    /// An upper bound on the number of connected components.
    pub at_most: u64,
}

/// One class of joined pieces of a schema-1 cover.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ChartClass {
    /// Sign of E (= sign of D in the chart) at the sample.
    pub sign: i8,
    pub pieces: usize,
    /// A point of the class: (sub-chart, coordinates), converted to (z, A, B).
    pub sample_zab: [f64; 3],
}

/// One class of joined pieces of a cube-chart cover.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CubeClass {
    /// Sign of D on the class.
    pub sign: i8,
    pub pieces: usize,
    /// A pose of the class near a piece: (z, qa, qb, w), |q| = 1.
    pub sample: [f64; 4],
    /// The tree and leaf index of that piece.
    pub leaf: [usize; 2],
}
