//! Tests of `cli`: the binary: each subcommand, bad input, the README tour, progress, the set-up script.
//! One binary per module (fewer links than one per file); each file below is one area.

mod bad_input_matrix;
mod cad;
mod ci_setup_script;
mod model;
mod path;
mod progress;
mod readme_tour;
mod solve;
