//! Elimination, in three rooms and two shared tools:
//!
//! - [`dv`]: the discriminant variety (DV) of the 3-RPS direct kinematic problem as an exact
//!   polynomial in u_i = rho_i^2, in the style of Moroz et al., with its proof ([`dv::proof`],
//!   [`dv::membership`]) and its certificate ([`dv::cert`]);
//! - [`slice`]: the DV with one leg length fixed, its cusps ([`slice::cusps`],
//!   [`slice::cusp_cert`]) and the poses above them ([`slice::preimage`]);
//! - [`user`]: a general engine for a user's own polynomial systems, with its own Groebner bases
//!   ([`user::gb`]), sampling ([`user::sample`]), proofs ([`user::proof`]) and factorisation
//!   ([`user::factor`]);
//! - shared by `dv` and `user`: [`implicit`] (modular implicitization of the image of a sampled
//!   variety) and [`factor`] (certified irreducibility over Q by specialisation).
//!
//! Arithmetic modulo word-size primes is `poly::primes` and `poly::modp`. See `docs/dv.md` for
//! what is proven and how.

pub mod implicit;
pub mod factor;
pub mod dv;
pub mod slice;
pub mod user;

pub use dv::{discriminant_variety, discriminant_variety_for, Dv};
