//! cargo-fuzz target `poly_parse`: the property lives in `fuzz/props.rs` (shared with tests/).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    if let Ok(s) = std::str::from_utf8(data) { props::poly_roundtrip_skipping_big_powers(s); }
});
