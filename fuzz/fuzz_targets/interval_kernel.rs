//! cargo-fuzz target `interval_kernel`: the property lives in `fuzz/props.rs` (shared with tests/).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    props::interval_kernel(data);
});
