//! The workspace side: aspects (singularity-free components in the paper's projection
//! (z, q2, q3) with the chart fixed), basic regions of a slice, and certified non-singular
//! assembly-mode changing trajectories. See docs/workspace.md for what each part proves.
//!
//! - [`lift`]: projection coordinates and the lift w = +sqrt(1 - q2^2 - q3^2);
//! - [`segment`]: certified sign of det A along a straight segment (interval bisection in t);
//! - [`endpoint`]: Krawczyk boxes around named DKP solutions in the projection space;
//! - [`named`]: Table 1's P1..P8 recomputed by the certified solver;
//! - [`roadmap`]: detours around det A = 0 on a grid roadmap;
//! - [`path`]: the planner and the `rps3/path/1` certificate;
//! - [`separation`]: the walls proving that no non-singular path joins P1 and P4 (OM1), P5 and
//!   P8 (OM2); [`separation_plot`]: the figure of the OM2 wall;
//! - [`aspect_cover`]: subdivision trees for `rps3/aspects/1` (upper bounds on the number of
//!   aspects; checked by `verify::aspects`).

pub mod endpoint;
pub mod lift;
pub mod named;
pub mod path;
pub mod roadmap;
pub mod segment;
pub mod plot;
pub mod aspects;
pub mod aspect_cover;
pub mod aspect_count;
pub mod slice;
pub mod separation;
pub mod aspect_walls;
pub mod characteristic;
pub mod slice_cert;
pub mod separation_plot;
