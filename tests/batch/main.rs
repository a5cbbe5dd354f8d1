//! Tests of `batch`: batch jobs: the CLI with resume, answers from a decomposition, other designs.
//! One binary per module (fewer links than one per file); each file below is one area.

mod cli;
mod decomposition;
mod designs;
