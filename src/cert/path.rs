//! Path certificates (`rps3/path/1`: a closed or open path of poses along which det A keeps
//! one sign) and separation certificates (`rps3/path/separation/1`: a wall that every path
//! between two DKP solutions of one joint position must cross, so det A = 0 on it).
//!
//! Path claim: the piecewise-linear path in (z, q2, q3) through `waypoints` (the fourth unknown
//! lifted by `lift`) has det A of sign `claim.det_a_sign` everywhere: every piece between
//! consecutive `breaks` of a segment carries an enclosure of D that excludes 0
//! (`verify::path`); named waypoints carry a box with exactly one DKP solution at `rho`.
//! Separation claim (`claim`, a fixed text per mode): the wall's sign proofs cell by cell, the
//! inside box inside the wall and the outside box outside it.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const PATH_SCHEMA: &str = "rps3/path/1";
pub const SEPARATION_SCHEMA: &str = "rps3/path/separation/1";

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PathCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    /// Always ["z", "q2", "q3"] (descriptive: absent, or checked to be this).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<[String; 3]>,
    /// How the fourth unknown is recovered (descriptive: absent, or checked to be the mode's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lift: Option<String>,
    /// Joint position of the named waypoints (exact), when there are any.
    pub rho: Option<[String; 3]>,
    pub waypoints: Vec<WaypointCert>,
    pub segments: Vec<SegmentCert>,
    pub claim: PathClaim,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WaypointCert {
    pub label: String,
    /// (z, q2, q3), exact rationals.
    pub point: [String; 3],
    /// For named waypoints: [lo, hi] per coordinate of a box that holds exactly one DKP solution
    /// at `rho` (Krawczyk), and contains `point`.
    pub solution_box: Option<[[String; 2]; 3]>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SegmentCert {
    pub from: usize,
    pub to: usize,
    /// 0 = t_0 < t_1 < ... < t_m = 1, exact rationals.
    pub breaks: Vec<String>,
    /// Sign of det A on [t_i, t_{i+1}].
    pub signs: Vec<i8>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PathClaim {
    /// det A keeps this sign along the whole path (including the solution boxes).
    pub det_a_sign: i8,
    /// The path ends where it starts.
    pub closed: bool,
    /// Number of pairwise distinct DKP solutions of `rho` the path visits (solution boxes).
    pub distinct_solutions: usize,
}


/// A separation certificate.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SeparationCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    /// The joint position of both solutions, exact rationals.
    pub rho: [String; 3],
    /// The DKP solution inside the wall and the one outside it.
    pub inside: NamedBox,
    pub outside: NamedBox,
    pub wall: Wall,
    /// The mode's fixed claim text (descriptive: absent, or checked to be the mode's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub claim: Option<String>,
}

/// A box holding exactly one DKP solution (Krawczyk), with a point of it and its label
/// (a Table 1 name is proven by the checker, never read on trust).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NamedBox {
    pub label: String,
    /// (z, q2, q3) (OM1) or (z, q2, q3) with q1 lifted (OM2), exact rationals.
    pub point: [String; 3],
    pub solution_box: [[String; 2]; 3],
}

/// The wall: OM1's surface of revolution in the scaled stereographic chart, or OM2's graph.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(untagged)]
pub enum Wall {
    Graph(GraphWall),
    Revolution(RevolutionWall),
}

/// OM1: m = sigma(Z)^2, sigma piecewise linear through `knots` [Z, sigma], with the apex and
/// the singular point handled by their own blow-ups.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RevolutionWall {
    /// Descriptive: absent, or checked to be the mode's text.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<String>,
    pub knots: Vec<[String; 2]>,
    pub apex: Apex,
    pub singular_point: SingularPoint,
    pub t_max: String,
    pub max_depth: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Apex {
    pub mu: String,
    pub rho0: String,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SingularPoint {
    pub point: [String; 3],
    pub kappa: String,
    pub du: String,
    pub dt: String,
}

/// OM2: z = r (delta - q1 + (w + 1) sigma(t)), sigma piecewise linear through `knots` [t, sigma].
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GraphWall {
    pub kind: GraphKind,
    /// Descriptive: absent, or checked to be the mode's text.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<String>,
    pub delta: String,
    pub knots: Vec<[String; 2]>,
    pub max_depth: u32,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum GraphKind {
    Graph,
}
