//! Outward-rounded interval arithmetic: the only place where rounding directions are chosen.
//!
//! - `f64iv`: a fast f64 interval; every operation rounds to nearest and then moves one ulp
//!   outward (`next_down` / `next_up`), which encloses the exact result (see the file's notes).
//! - further files (MPFR intervals, the common trait, polynomial and gradient evaluation over
//!   boxes) are added by the interval module's owner.

pub mod f64iv;

pub use f64iv::F64I;
