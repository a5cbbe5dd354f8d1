//! Tests of `report`: the demo report and its figures.
//! One binary per module (fewer links than one per file); each file below is one area.

mod demo;
