//! rps3: a certified computation engine for the kinematics of the 3-RPS parallel robot.
//!
//! The module tree reads like the pipeline (see `docs/` and the README):
//! exact polynomials and outward-rounded intervals at the bottom, the robot model on top of them,
//! then root isolation, elimination, the certified DKP solver, the CAD and the workspace, and the
//! outside faces (certificates, the independent verifier, batch jobs, reports, CLI) last.
//! `verify` depends only on `poly`, `interval`, `robot` and `cert`: a bug in a producer cannot
//! vouch for itself.

pub mod poly;
pub mod interval;
pub mod robot;
pub mod roots;
pub mod elim;
pub mod solve;
pub mod cad;
pub mod workspace;
pub mod cert;
pub mod verify;
pub mod batch;
pub mod report;
pub mod cli;
