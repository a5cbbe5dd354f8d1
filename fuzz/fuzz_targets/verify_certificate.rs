//! cargo-fuzz target `verify_certificate`: the property lives in `fuzz/props.rs` (shared with tests/).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    props::verify_certificate_bytes(data);
});
