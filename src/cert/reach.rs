//! The reach certificate (`rps3/reach/1`): "no pose in this operation mode, because legs i and
//! j cannot both close", |rho_i - rho_j| > |A_i A_j| + |b_i b_j| (written by `rps3 solve` for
//! lengths beyond the search's range; checked exactly by `verify::range`).

use super::dkp::DkpClaim;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const REACH_SCHEMA: &str = "rps3/reach/1";

/// The exact certificate of "no pose at all in this operation mode" for joint lengths at which
/// legs `legs` (1-based) cannot both close: |rho_i - rho_j| > |A_i A_j| + |b_i b_j|.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ReachCertificate {
    pub schema: String,
    /// The design and the lengths, exact positive numbers in any form `rps3 solve` reads
    /// (`3.24`, `81/25`, `1e300`).
    pub g: String,
    pub h: String,
    pub rho: [String; 3],
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    /// The two legs (1-based) that cannot both close.
    pub legs: [usize; 2],
    /// Always 0 real solutions, 0 poses.
    pub claim: DkpClaim,
}

impl ReachCertificate {
    /// Legs as 0-based indices.
    pub fn leg_indices(&self) -> (usize, usize) {
        (self.legs[0] - 1, self.legs[1] - 1)
    }
}
