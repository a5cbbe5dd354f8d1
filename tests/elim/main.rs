//! Tests of `elim`: discriminant varieties with their proofs, cusps, the engine for a user's systems.
//! One binary per module (fewer links than one per file); each file below is one area.

mod cusps_slice;
mod dv_certs;
mod dv_designs;
mod dv_exact;
mod dv_user;
mod dv_user_proof;
