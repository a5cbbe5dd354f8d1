//! Tests of `poly`: exact polynomial arithmetic, parsing, resultants.
//! One binary per module (fewer links than one per file); each file below is one area.

mod arith;
mod parse;
mod resultant;
