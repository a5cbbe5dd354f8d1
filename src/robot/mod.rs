//! The 3-RPS robot: geometry, the two operation modes, the direct kinematic problem (DKP) as a
//! square polynomial system in original and rational form, det A (the Jacobian determinant D)
//! with its sign convention, det B, and the inverse kinematics. Knows nothing of solving.
//!
//! Everything is *derived in code* from the geometry (see `docs/math.md`, "The model"):
//! - [`geometry`]: A_i, b_i (circumradii g, h, sqrt3 exact as a ring variable s), the paper's
//!   quaternion rotation matrix, B_i = P + R b_i, the revolute-plane constraints solved for x, y
//!   (the third one reduces to a multiple of q1 q4, which defines the operation modes);
//! - [`system`]: the squared leg lengths f_i, the rational form F1 = f1, F2 = (f2 + f3)/2,
//!   F3 = (f2 - f3)/(2 sqrt3), N, D = det Jacobian, the leg-sum identity, [`Params`], [`det_b`];
//! - [`chart`]: the one sign convention for det A (the paper's chart);
//! - [`kinematics`]: f64 poses and the inverse kinematics rho_i = ||A_i - B_i||;
//! - [`parse`]: exact reading of user-given lengths;
//! - [`algebra`]: the small exact operations the derivation uses.

pub mod algebra;
pub mod chart;
pub mod geometry;
pub mod kinematics;
pub mod parse;
pub mod reach;
pub mod system;

pub use chart::{chart_order, chart_orientation, chart_orientation_exact, chart_representative};
pub use geometry::Design;
pub use kinematics::{inverse_kinematics, normalize_unknowns, pose, Pose};
pub use parse::parse_positive_rational;
pub use system::{det_b, dkp_system, z_abs_bound, original_names, original_system, params, reduce_mod_unit, DkpSystem, Om, OriginalSystem, Params};
