//! Tests of `cert`: the typed contract: JSON Schemas against the committed certificates, one claim snapshot per kind.
//! One binary per module (fewer links than one per file); each file below is one area.

mod claims_snapshot;
mod schemas;
