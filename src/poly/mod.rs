//! Exact polynomials over Q (coefficients are `rug::Rational`; "over Z" means every denominator
//! is 1, see `MPoly::primitive_part`).
//!
//! - `mpoly`: sparse multivariate polynomials, the work horse of the model and the elimination.
//! - `ops`: ring operations and the `std::ops` traits (`+ - *` on owned and borrowed values).
//! - `division`: exact division (lex leading terms) and reduction modulo a monic polynomial.
//! - `resultant`: resultants and discriminants by the subresultant PRS.
//! - `gcd`: multivariate gcd (recursive subresultant) and square-free parts.
//! - `parse`: the text syntax `3*q2^2*z - 1/2` (`**` accepted too), printer and parser
//!   round-trip, and `NamedPoly` for serde.
//! - `matrix`: determinants of small polynomial matrices (Bareiss), Sylvester matrices.

pub mod mpoly;
pub mod ops;
pub mod division;
pub mod resultant;
pub mod gcd;
pub mod parse;
pub mod matrix;
pub mod upoly;
pub mod modgcd;
pub mod primes;
pub mod modp;
pub mod modres;

pub use mpoly::{MPoly, Monomial};
pub use parse::{parse_poly, NamedPoly, ParseError};
pub use matrix::det;
