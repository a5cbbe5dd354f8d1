//! The independent checker of certificates. It may use `poly`, `interval`, `robot` and `cert`,
//! never `solve`, `elim` or `cad`: a bug in a producer must not be able to vouch for itself.
//! Each certificate kind has its own file; [`verify_value`] dispatches on the `schema` field.

pub mod aspect_walls;
pub mod aspects;
pub mod slice;
pub mod cad3;
pub mod dkp;
pub mod dkp_reduced;
pub mod dv;
pub mod exact;
pub mod input;
pub mod named_poses;
pub mod path;
pub mod range;
pub mod workspace_slice;
pub mod cusp_tubes;

use std::path::Path;

/// Why a certificate was not accepted.
#[derive(Clone, Debug, PartialEq)]
pub enum VerifyError {
    /// Not readable or not of the expected form (exit code 2).
    Malformed(String),
    /// Well-formed, but a check failed: the claim is not proven (exit code 1).
    Invalid(String),
}

impl std::fmt::Display for VerifyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VerifyError::Malformed(m) => write!(f, "malformed: {m}"),
            VerifyError::Invalid(m) => write!(f, "invalid: {m}"),
        }
    }
}

/// Verifies a parsed certificate of any known schema; Ok carries a one-line summary of what was
/// proven. The one dispatch: on the full schema string, to the checker of that kind.
pub fn verify_value(v: &serde_json::Value) -> Result<String, VerifyError> {
    input::check_limits(v)?;
    let schema = v
        .get("schema")
        .and_then(|s| s.as_str())
        .ok_or_else(|| VerifyError::Malformed("no \"schema\" field".into()))?;
    use crate::cert;
    match schema {
        cert::DKP_SCHEMA | cert::DKP_SCHEMA_V5 => verify_dkp(v),
        cert::aspects::ASPECTS_SCHEMA_V1 | cert::aspects::ASPECTS_SCHEMA_V2 => aspects::verify(v),
        cert::aspect_walls::ASPECT_WALLS_SCHEMA => aspect_walls::verify(v),
        cert::path::PATH_SCHEMA => path::verify(v),
        cert::path::SEPARATION_SCHEMA => path::verify_separation(v),
        cert::dv::DV_SCHEMA => dv::verify(v),
        cert::slice::SLICE_SCHEMA => slice::verify(v),
        range::SCHEMA => range::verify(v),
        cert::cad3::CAD3_SCHEMA => cad3::verify(v),
        cert::workspace_slice::WORKSPACE_SLICE_SCHEMA => workspace_slice::verify(v),
        cert::cusp_tubes::CUSP_TUBES_SCHEMA => cusp_tubes::verify(v),
        s if s.starts_with("rps3/cad/") => Err(VerifyError::Malformed(format!(
            "schema {s:?}: a description, not a certificate (rps3/cad/1 sweeps, rps3/cad/2 3D descriptions): write a checkable 3D decomposition with rps3 cad --out (rps3/cad/3)"
        ))),
        s => Err(dkp::superseded(s).unwrap_or_else(|| VerifyError::Malformed(format!("unknown certificate schema {s:?}")))),
    }
}

/// A DKP certificate of either current schema (a cell of a slice carries one of them).
pub fn verify_dkp(v: &serde_json::Value) -> Result<String, VerifyError> {
    match v.get("schema").and_then(|s| s.as_str()) {
        Some(crate::cert::DKP_SCHEMA_V5) => dkp_reduced::verify(v),
        _ => dkp::verify(v),
    }
}

/// Reads and verifies a certificate file.
pub fn verify_file(path: &Path) -> Result<String, VerifyError> {
    verify_value(&input::read_certificate(path)?)
}
