//! Verification of `path` certificates (not built yet: its owner replaces this file).
use super::VerifyError;

/// Checks a certificate of this kind; Ok carries a one-line summary.
pub fn verify(_v: &serde_json::Value) -> Result<String, VerifyError> {
    Err(VerifyError::Malformed("this certificate kind has no checker yet".into()))
}
