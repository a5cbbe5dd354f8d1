//! Aspect wall certificates (`rps3/aspects/walls/1`): a *lower bound* on the number of aspects of
//! OM1, in the paper's chart and in the pose space. Closed sets of the chart whose boundary lies
//! in {det A <= 0} (the blob wall around P4's component, and the three strips W along the
//! positive arcs of the chart boundary), with one exact witness pose of det A > 0 in each, and
//! one outside all of them.
//!
//! Claim: {det A != 0} has at least `claim.chart_at_least` (= 10) connected components in the
//! chart (q4 > 0) and at least `claim.pose_at_least` (= 4) in the pose space (q ~ -q, the chart
//! boundary q4 = 0 glued antipodally). The checker (`verify::aspect_walls`) re-derives det A
//! from the geometry and proves every sign; nothing here is read on trust.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const ASPECT_WALLS_SCHEMA: &str = "rps3/aspects/walls/1";

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AspectWallsCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    /// Always 1 (OM2's chart boundary is singular: its walls are the separation certificate's).
    #[schemars(range(min = 1, max = 1))]
    pub om: u8,
    /// The surface of revolution around P4's component (as in `rps3/path/separation/1`).
    pub wall: super::path::RevolutionWall,
    pub witnesses: WallWitnesses,
    pub claim: AspectWallsClaim,
}

/// Exact witness poses in the scaled stereographic chart (Z, A, B): z = sqrt5 Z,
/// (q2, q3, q4) = (2 sqrt5 A, 2 sqrt5 B, 5 - m) / (5 + m), m = A^2 + B^2 < 5.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WallWitnesses {
    /// det A > 0, z > 0 (outside every wall).
    pub outside: [String; 3],
    /// det A > 0 inside the blob wall.
    pub inside: [String; 3],
    /// det A > 0 in each strip W (z <= 0, Re (q2 + i q3)^3 >= 0, outside the blob wall): the
    /// sectors around 0, 120 and 240 degrees, in this order.
    pub sectors: [[String; 3]; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AspectWallsClaim {
    pub chart_at_least: usize,
    pub pose_at_least: usize,
}
