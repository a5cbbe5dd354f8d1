//! Cusp tube certificates (`rps3/cusp-tubes/1`): the cusp curves of the DV in joint space as
//! chains of certified boxes (issue 15, item 4).
//!
//! A tube follows one branch of the *cusp system* G = (F1 - u1, N, D, kappa) in the unknowns
//! x = (z, three quaternion coordinates), kappa = grad D . k with k a fixed column of adj(J), J
//! the Jacobian of (F1, F2, F3, N) (see `elim::slice::cusp_cert`): on D = 0, k spans ker J, and
//! kappa = 0 says that the fibre of the DKP has a solution of multiplicity >= 3 there (the cusp
//! condition of model.md). Each box holds a u1-interval and an x-box on which a Krawczyk test
//! with u1 as an interval parameter succeeds: for every u1 in the interval, G has exactly one
//! zero in the x-box, and J_G is nonsingular there, so the zero moves continuously with u1.
//! Consecutive boxes share an end of their u1-intervals, and a point Krawczyk test at that u1
//! in the intersection of their x-boxes proves that they hold the same zero: the tube is one
//! continuous curve of real cusp poses. Its image (u1, u2, u3), u2 = F2 + sqrt3 F3 and
//! u3 = F2 - sqrt3 F3, is a curve of the DV's cusp locus with a real pose above every point.
//!
//! The checker (`verify::cusp_tubes`) rebuilds G from (g, h, om) and the column, re-runs every
//! test with outward f64 intervals, and recomputes the enclosures the claim states.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub const CUSP_TUBES_SCHEMA: &str = "rps3/cusp-tubes/1";

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CuspTubesCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    #[schemars(range(min = 1, max = 2))]
    pub om: u8,
    pub tubes: Vec<CuspTube>,
    pub claim: CuspTubesClaim,
}

/// One branch of cusp poses, its boxes in increasing u1.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CuspTube {
    /// The column j of adj(J) that is the kernel vector k (0..=3).
    #[schemars(range(min = 0, max = 3))]
    pub kernel_column: usize,
    pub boxes: Vec<TubeBox>,
}

/// Every number is an exact rational written as a string; the checker requires each to be an
/// f64 value exactly (they come from f64 computations).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TubeBox {
    /// [lo, hi] of u1 = rho1^2 (lo < hi; lo is the previous box's hi).
    pub u1: [String; 2],
    /// The box of (z, q) per coordinate.
    pub x: [[String; 2]; 4],
    /// The Krawczyk point (inside `x`); the preconditioner is the f64 inverse of J_G there,
    /// which the checker computes itself (any matrix is sound: the test decides).
    pub centre: [String; 4],
    /// For every box but a tube's first: the point (inside both this x-box and the previous
    /// one) of the Krawczyk test at u1 = `u1[0]` that joins the two.
    pub link: Option<[String; 4]>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CuspTubesClaim {
    pub tubes: Vec<TubeClaim>,
}

/// What one tube proves: for every u1 in `u1`, a real pose with D = 0 and kappa = 0 whose
/// (u2, u3) lies in `u2` x `u3` (hulls of the boxes' enclosures, which the checker recomputes
/// and requires inside these).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TubeClaim {
    pub u1: [String; 2],
    pub boxes: usize,
    pub u2: [String; 2],
    pub u3: [String; 2],
}
