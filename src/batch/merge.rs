//! Joining shard folders into one: every row of the input exactly once, certificates copied,
//! summaries rebuilt (identical to an unsharded run), and optionally every certificate re-checked
//! by the independent verifier (`crate::verify`), including that its claim equals the row's count.

use super::record::*;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Why a merge failed.
#[derive(Clone, Debug, PartialEq)]
pub enum MergeError {
    /// Folders that do not fit together, incomplete or overlapping shards, I/O (exit 2).
    Input(String),
}

/// What a merge did.
#[derive(Clone, Debug, Default)]
pub struct MergeReport {
    pub rows: usize,
    pub shards: usize,
    pub certificates: usize,
    /// Certificates checked (with `verify`) and the failures, one line each.
    pub verified: usize,
    pub failures: Vec<String>,
    pub certified: usize,
    pub undecided: usize,
    pub errors: usize,
}

fn inp(m: impl Into<String>) -> MergeError {
    MergeError::Input(m.into())
}

fn copy_atomic(from: &Path, to: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    crate::cert::write_text_atomic(to, &text)
}

/// " (and N more)" after a truncated list of rows.
fn and_more(more: usize) -> String {
    if more > 0 {
        format!(" (and {more} more)")
    } else {
        String::new()
    }
}

/// Merges `dirs` into `out`; `verify` re-checks every certificate.
pub fn merge_batches(dirs: &[PathBuf], out: &Path, verify: bool) -> Result<MergeReport, MergeError> {
    if dirs.is_empty() {
        return Err(inp("give at least one batch folder"));
    }
    let mut manifests = Vec::new();
    for d in dirs {
        let m: Manifest = crate::cert::read_json(&d.join("manifest.json"))
            .map_err(|e| inp(format!("{} is not a batch folder: {e}", d.display())))?;
        manifests.push(m);
    }
    let m0 = manifests[0].clone();
    for (d, m) in dirs.iter().zip(&manifests) {
        if m.input_hash != m0.input_hash || m.rows_total != m0.rows_total || m.oms != m0.oms || m.certs != m0.certs {
            return Err(inp(format!(
                "{} and {} come from different batches (input, --om or --no-certs differ)",
                dirs[0].display(),
                d.display()
            )));
        }
    }
    if out.join("manifest.json").exists() {
        return Err(inp(format!("{} already holds a batch; merge into a new folder", out.display())));
    }
    // Every row of every shard, with where it came from.
    let mut rows: BTreeMap<usize, (RowRecord, usize)> = BTreeMap::new();
    for (i, (d, m)) in dirs.iter().zip(&manifests).enumerate() {
        let [k, n] = m.shard;
        let mut missing = Vec::new();
        for r in (0..m.rows_total).filter(|r| n > 0 && r % n == k - 1) {
            match read_row(d, r) {
                None => missing.push(r),
                Some(rec) => {
                    if let Some((_, j)) = rows.get(&r) {
                        return Err(inp(format!(
                            "row {r} is in both {} and {} (overlapping shards)",
                            dirs[*j].display(),
                            d.display()
                        )));
                    }
                    rows.insert(r, (rec, i));
                }
            }
        }
        if !missing.is_empty() {
            return Err(inp(format!(
                "{} (shard {k}/{n}) is incomplete: rows {:?}{} have no result; finish it with rps3 batch --resume",
                d.display(),
                &missing[..missing.len().min(5)],
                and_more(missing.len().saturating_sub(5))
            )));
        }
    }
    let absent: Vec<usize> = (0..m0.rows_total).filter(|r| !rows.contains_key(r)).collect();
    if !absent.is_empty() {
        return Err(inp(format!(
            "rows {:?}{} of {} are in none of the folders (a shard is missing)",
            &absent[..absent.len().min(5)],
            and_more(absent.len().saturating_sub(5)),
            m0.rows_total
        )));
    }

    for d in [out.to_path_buf(), rows_dir(out), certs_dir(out)] {
        std::fs::create_dir_all(&d).map_err(|e| inp(format!("cannot create {}: {e}", d.display())))?;
    }
    let mut report = MergeReport { rows: rows.len(), shards: dirs.len(), ..Default::default() };
    let jobs: Vec<(PathBuf, String, usize)> = rows
        .values()
        .flat_map(|(rec, i)| {
            rec.oms.iter().filter_map(move |o| o.cert.clone().map(|c| (dirs[*i].clone(), c, o.real_solutions)))
        })
        .collect();
    for (d, c, _) in &jobs {
        copy_atomic(&d.join(c), &out.join(c)).map_err(inp)?;
    }
    report.certificates = jobs.len();
    for (rec, _) in rows.values() {
        crate::cert::write_json_atomic(&row_path(out, rec.row), rec).map_err(inp)?;
    }
    if verify {
        let failures: Vec<String> = jobs
            .par_iter()
            .filter_map(|(_, c, want)| check_certificate(&out.join(c), *want).err().map(|e| format!("{c}: {e}")))
            .collect();
        report.verified = jobs.len();
        report.failures = failures;
    }
    let mut all: Vec<RowRecord> = rows.into_values().map(|(r, _)| r).collect();
    let (c, u, e) = status_counts(&all);
    report.certified = c;
    report.undecided = u;
    report.errors = e;
    let manifest = Manifest { shard: [1, 1], ..m0 };
    crate::cert::write_json_atomic(&out.join("manifest.json"), &manifest).map_err(inp)?;
    write_summaries(out, &manifest.oms, &mut all).map_err(inp)?;
    Ok(report)
}

/// Verifies one certificate file and that it proves `want` real solutions.
pub fn check_certificate(path: &Path, want: usize) -> Result<String, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read: {e}"))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("not JSON: {e}"))?;
    let msg = crate::verify::verify_value(&v).map_err(|e| e.to_string())?;
    let claimed = v.pointer("/claim/real_solutions").and_then(|x| x.as_u64());
    if claimed != Some(want as u64) {
        return Err(format!("the certificate proves {claimed:?} real solutions, the summary says {want}"));
    }
    Ok(msg)
}
