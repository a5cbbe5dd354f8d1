//! cargo-fuzz target `verify_workspace_slice`: the workspace slice checker on any JSON (property in `fuzz/props.rs`).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../props.rs"]
mod props;

fuzz_target!(|data: &[u8]| {
    props::verify_kind_bytes(props::Kind::WorkspaceSlice, data);
});
