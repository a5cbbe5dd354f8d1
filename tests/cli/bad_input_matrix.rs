//! Bad input through the binary, one kind per test: each must end with the documented exit code
//! (2 usage or bad input, 1 invalid certificate) and a clear one-line error on stderr, never a
//! panic or a backtrace.
use std::path::{Path, PathBuf};
use std::process::Command;

fn rps3(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().expect("run rps3");
    (
        out.status.code().expect("rps3 ended by a signal"),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Asserts the exit code, no panic, and exactly one line on stderr naming the problem.
fn assert_one_line_error(args: &[&str], code: i32, mentions: &str) {
    let (c, _out, err) = rps3(args);
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "{args:?} panicked: {err}");
    assert_eq!(c, code, "{args:?}: exit code {c}, stderr {err:?}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{args:?}: want one error line, got {err:?}");
    assert!(lines[0].starts_with("rps3: error: "), "{args:?}: {err:?}");
    assert!(lines[0].to_lowercase().contains(&mentions.to_lowercase()), "{args:?}: {:?} does not mention {mentions:?}", lines[0]);
}

fn solve_rho(rho: &str, mentions: &str) {
    assert_one_line_error(&["solve", "--rho", rho, "--om", "1"], 2, mentions);
}

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn cert_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1.json")).unwrap()
}

fn verify_text(text: &str, code: i32, mentions: &str) {
    let d = tmp();
    let p = write(d.path(), "c.json", text);
    assert_one_line_error(&["verify", p.to_str().unwrap()], code, mentions);
}

fn edited_cert(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(&cert_text()).unwrap();
    edit(&mut v);
    serde_json::to_string(&v).unwrap()
}

// ---- rho ----
#[test]
fn rho_negative() {
    solve_rho("-3.9,3.24,3.24", "positive");
}
#[test]
fn rho_zero() {
    solve_rho("0,3.24,3.24", "positive");
}
#[test]
fn rho_nan() {
    solve_rho("NaN,3.24,3.24", "rho1");
}
#[test]
fn rho_inf() {
    solve_rho("3.9,inf,3.24", "rho2");
}
#[test]
fn rho_huge_exponent() {
    solve_rho("3.9,3.24,1e999999", "rho3");
}
#[test]
fn rho_non_numeric() {
    solve_rho("three,3.24,3.24", "rho1");
}
#[test]
fn rho_two_lengths() {
    solve_rho("3.9,3.24", "three");
}
#[test]
fn rho_four_lengths() {
    solve_rho("3.9,3.24,3.24,1", "three");
}
#[test]
fn rho_empty_component() {
    solve_rho("3.9,,3.24", "rho2");
}
#[test]
fn rho_trailing_garbage() {
    solve_rho("3.9x,3.24,3.24", "rho1");
}
#[test]
fn rho_zero_denominator() {
    solve_rho("39/0,3.24,3.24", "denominator");
}

// ---- design ----
#[test]
fn g_negative() {
    assert_one_line_error(&["solve", "--rho", "3.9,3.24,3.24", "--om", "1", "--g", "-1"], 2, "g");
}
#[test]
fn h_zero() {
    assert_one_line_error(&["solve", "--rho", "3.9,3.24,3.24", "--om", "1", "--h", "0"], 2, "h");
}
#[test]
fn g_non_numeric() {
    assert_one_line_error(&["solve", "--rho", "3.9,3.24,3.24", "--om", "1", "--g", "one"], 2, "g");
}

// ---- operation mode ----
#[test]
fn unknown_om_solve() {
    assert_one_line_error(&["solve", "--rho", "3.9,3.24,3.24", "--om", "3"], 2, "--om");
}

// ---- certificates ----
#[test]
fn certificate_missing() {
    let d = tmp();
    let p = d.path().join("nope.json");
    assert_one_line_error(&["verify", p.to_str().unwrap()], 2, "cannot read");
}
#[test]
fn certificate_is_a_directory() {
    let d = tmp();
    assert_one_line_error(&["verify", d.path().to_str().unwrap()], 2, "cannot read");
}
#[test]
fn certificate_empty() {
    verify_text("", 2, "json");
}
#[test]
fn certificate_truncated() {
    let t = cert_text();
    verify_text(&t[..t.len() / 2], 2, "json");
}
#[test]
fn certificate_not_json() {
    verify_text("this is not a certificate\n", 2, "json");
}
#[test]
fn certificate_wrong_schema_version() {
    verify_text(&edited_cert(|v| v["schema"] = "rps3/dkp/99".into()), 2, "schema");
}
#[test]
fn certificate_unknown_schema() {
    verify_text(&edited_cert(|v| v["schema"] = "somebody/else/1".into()), 2, "schema");
}
#[test]
fn certificate_json_array() {
    verify_text("[1, 2, 3]", 2, "schema");
}
#[test]
fn certificate_string_where_number_belongs() {
    verify_text(&edited_cert(|v| v["om"] = "one".into()), 2, "malformed");
}
#[test]
fn certificate_number_where_string_belongs() {
    verify_text(&edited_cert(|v| v["rho"][0] = serde_json::json!(3.9)), 2, "malformed");
}
#[test]
fn certificate_unknown_om() {
    verify_text(&edited_cert(|v| v["om"] = serde_json::json!(7)), 2, "operation mode");
}
#[test]
fn certificate_non_positive_rho() {
    verify_text(&edited_cert(|v| v["rho"][1] = "-81/25".into()), 2, "rho2");
}
#[test]
fn certificate_tampered_count_is_invalid() {
    verify_text(&edited_cert(|v| v["claim"] = serde_json::json!({"real_solutions": 18, "poses": 9})), 1, "invalid");
}

// ---- batch (src/cli/batch.rs; docs/batch.md) ----
#[test]
fn batch_empty_input_file() {
    let d = tmp();
    let inp = write(d.path(), "p.csv", "");
    let out = d.path().join("out");
    assert_one_line_error(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"], 2, "");
}
#[test]
fn batch_header_only() {
    let d = tmp();
    let inp = write(d.path(), "p.csv", "rho1,rho2,rho3\n");
    let out = d.path().join("out");
    assert_one_line_error(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"], 2, "");
}
#[test]
fn batch_bad_header() {
    let d = tmp();
    let inp = write(d.path(), "p.csv", "a,b,c\n3.9,3.24,3.24\n");
    let out = d.path().join("out");
    assert_one_line_error(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"], 2, "");
}
#[test]
fn batch_missing_input() {
    let d = tmp();
    let inp = d.path().join("missing.csv");
    let out = d.path().join("out");
    assert_one_line_error(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"], 2, "");
}
#[test]
fn batch_malformed_rows_are_reported_per_row() {
    let d = tmp();
    let inp = write(d.path(), "p.csv", "id,rho1,rho2,rho3\nneg,-1,3.24,3.24\nnan,nan,1,1\nshort,3.9,3.24\nzero,0,0,0\n");
    let out = d.path().join("out");
    let (c, _o, err) = rps3(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet", "--om", "1"]);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(c, 2, "malformed rows give exit 2 (docs/batch.md); stderr {err:?}");
    let summary = std::fs::read_to_string(out.join("summary.csv")).expect("summary.csv is written");
    let error_rows = summary.lines().filter(|l| l.contains("error")).count();
    assert_eq!(error_rows, 4, "each malformed row has status error:\n{summary}");
}
#[test]
fn batch_malformed_jsonl_rows() {
    let d = tmp();
    let inp = write(d.path(), "p.jsonl", "{\"rho\": [1, 2]}\nnot json\n{\"rho\": [\"x\", 1, 1]}\n[1,2,3]\n");
    let out = d.path().join("out");
    let (c, _o, err) = rps3(&["batch", "--input", inp.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet", "--om", "1"]);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(c, 2, "stderr {err:?}");
    let summary = std::fs::read_to_string(out.join("summary.csv")).expect("summary.csv is written");
    assert_eq!(summary.lines().filter(|l| l.contains("error")).count(), 4, "{summary}");
}
