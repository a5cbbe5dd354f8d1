//! cargo-fuzz target `verify_aspect_walls`: the aspect wall checker on any JSON (property in `fuzz/props.rs`).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    props::verify_kind_bytes(props::Kind::AspectWalls, data);
});
