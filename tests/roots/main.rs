//! Tests of `roots`: real root isolation and algebraic numbers, also at the sizes the CAD needs.
//! One binary per module (fewer links than one per file); each file below is one area.

mod algebraic;
mod isolation;
mod large_inputs;
