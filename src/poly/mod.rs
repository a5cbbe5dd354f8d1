//! Exact polynomials over Q (coefficients are `rug::Rational`; "over Z" means every denominator
//! is 1, see `MPoly::primitive_part`).
//!
//! - `mpoly`: sparse multivariate polynomials, the work horse of the model and the elimination.
//! - `parse`: the text syntax `3*q2^2*z - 1/2` (`**` accepted too), printer and parser round-trip.
//! - `matrix`: determinants of small polynomial matrices.

pub mod mpoly;
pub mod parse;
pub mod matrix;
pub mod upoly;

pub use mpoly::{MPoly, Monomial};
pub use parse::{parse_poly, ParseError};
pub use matrix::det;
