//! cargo-fuzz target `verify_cusp_tubes`: the cusp tube checker on any JSON (property in `fuzz/props.rs`).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    props::verify_kind_bytes(props::Kind::CuspTubes, data);
});
