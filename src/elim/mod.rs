//! Elimination: the discriminant variety (DV) of the 3-RPS direct kinematic problem, its slices
//! and cusps, in the style of Moroz et al.
//!
//! - [`implicit`]: modular implicitization of the image of a sampled variety;
//! - [`dv`]: the DV of an operation mode as an exact polynomial in u_i = rho_i^2;
//! - [`factor`]: certified irreducibility over Q by specialisation;
//! - [`slice`]: the DV with one leg length fixed;
//! - [`proof`]: exact checks that the DV vanishes on the critical variety.
//! See `docs/dv.md` for what is proven and how.

pub mod implicit;
pub mod factor;
pub mod dv;
pub mod slice;
pub mod proof;
pub mod cert;
pub mod cusps;
pub mod preimage;
pub mod user;
pub mod user_gb;
pub mod user_sample;
pub mod user_proof;
pub mod user_factor;
pub mod membership;
pub mod cusp_cert;

pub use dv::{discriminant_variety, discriminant_variety_for, Dv};
