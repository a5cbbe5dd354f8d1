//! Text syntax for polynomials: `3*q2^2*z - 1/2`, `**` accepted for `^`, parentheses, unary minus,
//! integer and decimal constants read exactly. The printer (`MPoly::to_string_with`) writes what
//! the parser reads.

use super::MPoly;

/// A parse error with the byte position where it was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub pos: usize,
    pub msg: String,
}

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at position {}: {}", self.pos, self.msg)
    }
}
impl std::error::Error for ParseError {}

/// Parses `text` as a polynomial in the variables `names` (in that order).
pub fn parse_poly(text: &str, names: &[&str]) -> Result<MPoly, ParseError> {
    let _ = (text, names);
    todo!()
}
