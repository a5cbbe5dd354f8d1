//! `rps3 batch --decomposition FILE`: a verified 3D decomposition answers the points in its open
//! cells (no solve), the others are solved. Checked here with the committed OM2 certificate:
//! the located counts equal the solver's on 120 random points; the rows say where each answer
//! comes from; a tampered decomposition is refused before any row (exit 1), a slice certificate
//! is not a decomposition (exit 2), and `--resume` with another decomposition is refused.
use std::path::Path;
use std::process::Command;

fn rps3() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rps3"))
}

fn om2_cert() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("certs/cad3_om2.json").display().to_string()
}

fn points(dir: &Path) -> std::path::PathBuf {
    let mut s = 0xba7c4_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let mut text = String::from("rho1,rho2,rho3\n");
    for _ in 0..120 {
        text += &format!("{}/100,{}/100,{}/100\n", 101 + next() % 398, 2 + next() % 597, 2 + next() % 597);
    }
    // outside the decomposition's box (rho1 > 5): solved
    text += "11/2,3,3\n";
    let p = dir.join("points.csv");
    std::fs::write(&p, text).unwrap();
    p
}

fn summary(dir: &Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    text.lines().skip(1).map(|l| split_csv(l)).collect()
}

/// Splits one CSV line (quoted fields may hold commas).
fn split_csv(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    for ch in line.chars() {
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            c => cur.push(c),
        }
    }
    out.push(cur);
    out
}

#[test]
fn located_counts_equal_the_solver_and_rows_say_where_they_come_from() {
    let dir = tempfile::tempdir().unwrap();
    let input = points(dir.path());
    let (with, without) = (dir.path().join("with"), dir.path().join("without"));
    let run = |out: &Path, extra: &[&str]| {
        let st = rps3().args(["batch", "--om", "2", "--no-certs", "--quiet", "--input"]).arg(&input).arg("--out").arg(out).args(extra).status().unwrap();
        assert_eq!(st.code(), Some(0));
    };
    let cert = om2_cert();
    run(&with, &["--decomposition", &cert]);
    run(&without, &[]);
    let (a, b) = (summary(&with), summary(&without));
    assert_eq!(a.len(), 121);
    let mut located = 0;
    for (x, y) in a.iter().zip(&b) {
        // columns: row,id,g,h,rho1,rho2,rho3,status,om2_status,om2_real,om2_poses,om2_det_pos,om2_det_neg,message
        assert_eq!(x[8], "certified", "{x:?}");
        assert_eq!(x[10], y[10], "decomposition and solver disagree: {x:?} {y:?}");
        if x[13].contains("from the decomposition") {
            located += 1;
            assert!(x[11].is_empty() && x[12].is_empty(), "det A signs are not known from a decomposition: {x:?}");
        }
    }
    assert!(located >= 110, "only {located} of 121 rows answered from the decomposition");
    assert!(!a[120][13].contains("from the decomposition"), "the point outside the box is solved: {:?}", a[120]);
    let manifest = std::fs::read_to_string(with.join("manifest.json")).unwrap();
    assert!(manifest.contains("cad3_om2.json"), "{manifest}");
    // resuming with another set of decompositions is refused
    let st = rps3().args(["batch", "--om", "2", "--no-certs", "--quiet", "--resume", "--input"]).arg(&input).arg("--out").arg(&with).status().unwrap();
    assert_eq!(st.code(), Some(2));
}

#[test]
fn tampered_or_wrong_kind_decompositions_are_refused_before_any_row() {
    let dir = tempfile::tempdir().unwrap();
    let input = points(dir.path());
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(om2_cert()).unwrap()).unwrap();
    let c = v["cells"][0]["count"].as_u64().unwrap();
    v["cells"][0]["count"] = serde_json::Value::from(if c == 4 { 8 } else { 4 });
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let out = rps3().args(["batch", "--om", "2", "--quiet", "--input"]).arg(&input).arg("--out").arg(dir.path().join("o1")).arg("--decomposition").arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not verify"));
    assert!(!dir.path().join("o1").exists(), "no row may be written from a refused decomposition");
    let slice = Path::new(env!("CARGO_MANIFEST_DIR")).join("certs/slice_rho1_3_om2.json");
    let out = rps3().args(["batch", "--om", "2", "--quiet", "--input"]).arg(&input).arg("--out").arg(dir.path().join("o2")).arg("--decomposition").arg(&slice).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a 3D decomposition"));
}
