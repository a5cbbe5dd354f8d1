//! Tests of `robot`: the model: identities with the facts of model.md, Table 1.
//! One binary per module (fewer links than one per file); each file below is one area.

mod identities;
mod table1;
