//! What a batch writes: one result file per row (`rows/<row>.json`), the manifest of the run,
//! and the summaries assembled from the row files, sorted by row.
//!
//! The summaries hold no timing and nothing that depends on the number of jobs, the shard or the
//! order in which rows finished: `summary.csv` and `summary.jsonl` of a run are byte-identical for
//! `--jobs 1` and `--jobs 8`, and the merge of the shards of a run equals the unsharded run.
//! Times go to `timing.csv` (row, milliseconds), which is not comparable between runs.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The answer of one operation mode at one row.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OmResult {
    pub om: u8,
    /// "certified" or "undecided".
    pub status: String,
    pub real_solutions: usize,
    pub poses: usize,
    /// Poses with a certified det A > 0 / det A < 0 (the rest, if any, were not decided).
    pub det_pos: usize,
    pub det_neg: usize,
    /// Certificate path relative to the batch folder, when written.
    pub cert: Option<String>,
    /// Why the answer is undecided.
    pub reason: Option<String>,
    /// When the count comes from a verified 3D decomposition (`rps3 batch --decomposition`)
    /// instead of a solve: the file and the open cell the point is in (det A signs are then not
    /// known: the CSV leaves them empty).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub located: Option<String>,
}

/// The result file of one row.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RowRecord {
    pub row: usize,
    pub id: Option<String>,
    /// The row's design (its g, h columns or the batch's --g/--h).
    #[serde(default = "one")]
    pub g: String,
    #[serde(default = "one")]
    pub h: String,
    pub rho: [String; 3],
    /// "certified" (every OM certified), "undecided" (some OM undecided) or "error" (bad row).
    pub status: String,
    pub oms: Vec<OmResult>,
    pub error: Option<String>,
    /// Wall time of the row's solves (not part of the summaries).
    pub time_ms: f64,
}

/// The manifest of a batch folder: what was asked, so that `--resume` and `merge` can refuse
/// folders that do not belong together.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub schema: String,
    pub input: String,
    /// FNV-1a 64 of the input file's bytes, hex.
    pub input_hash: String,
    pub rows_total: usize,
    /// [K, N]: this folder holds the rows with row % N == K - 1.
    pub shard: [usize; 2],
    pub oms: Vec<u8>,
    pub certs: bool,
    /// The verified 3D decompositions (`--decomposition`) that answer points in their open cells.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub decompositions: Vec<String>,
    /// The batch's design (--g, --h) for rows without g and h; absent for g = h = 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design: Option<[String; 2]>,
}

fn one() -> String {
    "1".into()
}

pub const MANIFEST_SCHEMA: &str = "rps3/batch-manifest/1";

pub fn rows_dir(dir: &Path) -> PathBuf {
    dir.join("rows")
}
pub fn certs_dir(dir: &Path) -> PathBuf {
    dir.join("certs")
}
pub fn row_path(dir: &Path, row: usize) -> PathBuf {
    rows_dir(dir).join(format!("{row}.json"))
}
pub fn cert_rel_path(row: usize, om: u8) -> String {
    format!("certs/{row}_om{om}.json")
}

/// FNV-1a 64-bit: a stable fingerprint of the input (not a security hash).
pub fn fnv1a64(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    format!("{h:016x}")
}

/// Reads a row file; `None` if missing or unreadable (a row to redo).
pub fn read_row(dir: &Path, row: usize) -> Option<RowRecord> {
    let text = std::fs::read_to_string(row_path(dir, row)).ok()?;
    let r: RowRecord = serde_json::from_str(&text).ok()?;
    (r.row == row).then_some(r)
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The summary CSV: one line per row, columns
/// `row,id,g,h,rho1,rho2,rho3,status,` then per OM `omK_status,omK_real_solutions,omK_poses,omK_det_pos,omK_det_neg`, then `message`.
pub fn summary_csv(oms: &[u8], rows: &[RowRecord]) -> String {
    let mut s = String::from("row,id,g,h,rho1,rho2,rho3,status");
    for k in oms {
        s += &format!(",om{k}_status,om{k}_real_solutions,om{k}_poses,om{k}_det_pos,om{k}_det_neg");
    }
    s += ",message\n";
    for r in rows {
        s += &format!("{},{},{},{},{},{},{},{}", r.row, csv_field(r.id.as_deref().unwrap_or("")), csv_field(&r.g), csv_field(&r.h), csv_field(&r.rho[0]), csv_field(&r.rho[1]), csv_field(&r.rho[2]), r.status);
        let mut msg = r.error.clone().unwrap_or_default();
        for k in oms {
            match r.oms.iter().find(|o| o.om == *k) {
                Some(o) => {
                    let note = match (&o.located, &o.reason) {
                        (Some(cell), _) => {
                            s += &format!(",{},{},{},,", o.status, o.real_solutions, o.poses);
                            Some(format!("OM{k}: {cell}"))
                        }
                        (None, why) => {
                            s += &format!(",{},{},{},{},{}", o.status, o.real_solutions, o.poses, o.det_pos, o.det_neg);
                            why.as_ref().map(|w| format!("OM{k}: {w}"))
                        }
                    };
                    if let Some(note) = note {
                        if !msg.is_empty() {
                            msg += "; ";
                        }
                        msg += &note;
                    }
                }
                None => s += ",,,,,",
            }
        }
        s += &format!(",{}\n", csv_field(&msg));
    }
    s
}

/// The summary as JSON lines: each row record without its time.
pub fn summary_jsonl(rows: &[RowRecord]) -> String {
    let mut s = String::new();
    for r in rows {
        let mut v = serde_json::to_value(r).unwrap_or(serde_json::Value::Null);
        if let Some(o) = v.as_object_mut() {
            o.remove("time_ms");
        }
        s += &v.to_string();
        s.push('\n');
    }
    s
}

pub fn timing_csv(rows: &[RowRecord]) -> String {
    let mut s = String::from("row,time_ms\n");
    for r in rows {
        s += &format!("{},{:.3}\n", r.row, r.time_ms);
    }
    s
}

/// Writes summary.csv, summary.jsonl and timing.csv atomically, rows sorted by index.
pub fn write_summaries(dir: &Path, oms: &[u8], rows: &mut [RowRecord]) -> Result<(), String> {
    rows.sort_by_key(|r| r.row);
    crate::cert::write_text_atomic(&dir.join("summary.csv"), &summary_csv(oms, rows))?;
    crate::cert::write_text_atomic(&dir.join("summary.jsonl"), &summary_jsonl(rows))?;
    crate::cert::write_text_atomic(&dir.join("timing.csv"), &timing_csv(rows))
}

/// Removes temporary files a killed run may have left (names `.<file>.tmp<pid>`).
pub fn remove_stale_temps(dir: &Path) {
    for d in [dir.to_path_buf(), rows_dir(dir), certs_dir(dir)] {
        if let Ok(rd) = std::fs::read_dir(&d) {
            for e in rd.flatten() {
                let n = e.file_name().to_string_lossy().to_string();
                if n.starts_with('.') && n.contains(".tmp") {
                    let _ = std::fs::remove_file(e.path());
                }
            }
        }
    }
}

/// Counts of a set of rows: (certified, undecided, error).
pub fn status_counts(rows: &[RowRecord]) -> (usize, usize, usize) {
    let c = |s: &str| rows.iter().filter(|r| r.status == s).count();
    (c("certified"), c("undecided"), c("error"))
}
