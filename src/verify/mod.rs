//! The independent checker of certificates. It may use `poly`, `interval`, `robot` and `cert`,
//! never `solve`, `elim` or `cad`: a bug in a producer must not be able to vouch for itself.
//! Each certificate kind has its own file; [`verify_value`] dispatches on the `schema` field.

pub mod aspects;
pub mod cad;
pub mod dkp;
pub mod dkp_reduced;
pub mod dv;
pub mod exact;
pub mod input;
pub mod named_poses;
pub mod path;
pub mod range;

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
/// proven.
pub fn verify_value(v: &serde_json::Value) -> Result<String, VerifyError> {
    input::check_limits(v)?;
    let schema = v
        .get("schema")
        .and_then(|s| s.as_str())
        .ok_or_else(|| VerifyError::Malformed("no \"schema\" field".into()))?;
    match schema.split('/').nth(1) {
        Some("dkp") => dkp::verify(v),
        Some("aspects") => aspects::verify(v),
        Some("path") => path::verify(v),
        Some("dv") => dv::verify(v),
        Some("cad") | Some("slice") => cad::verify(v),
        Some("reach") => range::verify(v),
        _ => Err(VerifyError::Malformed(format!("unknown certificate schema {schema:?}"))),
    }
}

/// Reads and verifies a certificate file.
pub fn verify_file(path: &Path) -> Result<String, VerifyError> {
    verify_value(&input::read_certificate(path)?)
}
