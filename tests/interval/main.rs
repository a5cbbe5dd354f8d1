//! Tests of `interval`: outward-rounded enclosures: properties and unit cases.
//! One binary per module (fewer links than one per file); each file below is one area.

mod props;
mod units;
