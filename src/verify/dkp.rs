//! Verification of DKP certificates (lead; being built).
use super::VerifyError;

pub fn verify(_v: &serde_json::Value) -> Result<String, VerifyError> {
    Err(VerifyError::Malformed("DKP checker being built".into()))
}
