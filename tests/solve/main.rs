//! Tests of `solve`: the certified DKP: Table 1, msolve agreement, other designs, degenerate inputs, high precision, the reduced search.
//! One binary per module (fewer links than one per file); each file below is one area.

mod degenerate_inputs;
mod designs;
mod highprec;
mod reduced;
mod table1;
mod vs_msolve;
