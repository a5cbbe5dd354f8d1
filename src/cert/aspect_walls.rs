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
    pub pose_join: PoseJoin,
    pub claim: AspectWallsClaim,
}

/// Exact witness poses (z, q2, q3, q4): rationals with q2^2 + q3^2 + q4^2 = 1 exactly and
/// q4 > 0 (points of the chart).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WallWitnesses {
    /// det A > 0, z > 0 (outside every wall).
    pub outside: [String; 4],
    /// det A > 0 inside the blob wall.
    pub inside: [String; 4],
    /// det A > 0 in each strip W (z <= 0, Re (q2 + i q3)^3 >= 0, outside the blob wall): the
    /// sectors around 0, 120 and 240 degrees, in this order.
    pub sectors: [[String; 4]; 3],
}

/// A path of poses across the chart boundary: exact points (z, q2, q3, q4) of z x S^2, joined
/// by chords of R^4 (the sphere point is the chord point scaled to norm 1), along which det A
/// keeps the sign +1 of the first point. It starts at `witnesses.sectors[0]` (a strip of the
/// chart) and ends at a point with q4 < 0 and z < 0: the antipode of a chart point with
/// det A < 0 and z < 0 (which lies in the component of the mirror image of `outside` once the
/// chart is known to have exactly `chart_at_least` components).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PoseJoin {
    pub points: Vec<[String; 4]>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AspectWallsClaim {
    pub chart_at_least: usize,
    pub pose_at_least: usize,
    /// With an upper bound of `chart_at_least` components in the chart (an `rps3/aspects/2`
    /// certificate), the pose space has at most this many (the join, its rotations by 120
    /// degrees and their mirror images glue the strips to the component outside the walls).
    pub pose_at_most_given_chart_exact: usize,
}
