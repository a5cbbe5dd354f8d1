//! Certificates: the serde types, their JSON form and the reading and writing of files.
//! Producers fill them in, `crate::verify` re-checks them without trusting the producer.
//! One file per certificate kind: its serde types (unknown fields refused), its schema string
//! and its claim. The format is documented in docs/certificates.md; docs/schema/ holds one JSON
//! Schema per kind (dkp-3 and dkp-5 by hand, the others generated from these types:
//! tests/cert/schemas.rs).

pub mod dkp;
pub mod dkp_reduced;
pub mod aspects;
pub mod aspect_walls;
pub mod path;
pub mod dv;
pub mod slice;
pub mod cad3;
pub mod reach;
pub mod workspace_slice;
pub mod cusp_tubes;

pub use dkp::{DkpCertificate, DkpClaim, DkpSolutionBox, TreeToken, DKP_SCHEMA};
pub use dkp_reduced::{DkpCert, LineSolution, ReducedDkpCertificate, ReducedSolutionBox, TreeTokens, DKP_SCHEMA_V5};

use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;

/// Reads a JSON file into `T`, with a one-line error that names the file.
pub fn read_json<T: DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{} is not a valid certificate: {e}", path.display()))
}

/// Writes `v` as pretty JSON, atomically (temporary file in the same folder, then rename), so a
/// reader never sees a half-written certificate.
pub fn write_json_atomic<T: Serialize>(path: &Path, v: &T) -> Result<(), String> {
    let text = serde_json::to_string_pretty(v).map_err(|e| format!("cannot encode JSON: {e}"))?;
    write_text_atomic(path, &(text + "\n"))
}

/// True when `path` names a gzip file (`.gz`): certificates are then written compressed.
pub fn is_gzip_path(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "gz")
}

/// Atomic text write: temporary file + rename; gzip-compressed when the name ends in `.gz`.
pub fn write_text_atomic(path: &Path, text: &str) -> Result<(), String> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().ok_or_else(|| format!("not a file path: {}", path.display()))?;
    let tmp = dir.join(format!(".{}.tmp{}", name.to_string_lossy(), std::process::id()));
    let bytes = if is_gzip_path(path) {
        use std::io::Write;
        let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        e.write_all(text.as_bytes()).and_then(|_| e.finish()).map_err(|e| format!("cannot compress {}: {e}", path.display()))?
    } else {
        text.as_bytes().to_vec()
    };
    std::fs::write(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot rename to {}: {e}", path.display()))
}
