//! `rps3 batch` with designs: rows with their own g and h (CSV columns, JSONL fields) and the
//! batch's --g/--h.
//!
//! Claims tested: one batch over the 288 msolve rows of 12 designs (tests/data/designs_msolve.csv,
//! equations derived independently by scripts/xcheck/msolve_designs.py) gives msolve's pose counts
//! in both modes, and every row's certificate verifies and names its design; the batch's --g/--h
//! applies to rows without g and h and a row's own design wins; --resume with another design is
//! refused; bad designs are per-row errors.

use std::path::Path;
use std::process::Command;

fn rps3() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rps3"))
}

fn split(line: &str) -> Vec<String> {
    line.split(',').map(String::from).collect()
}

/// The summary rows as maps column name -> value.
fn summary(dir: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(dir.join("summary.csv")).expect("summary.csv");
    let mut lines = text.lines();
    let header = split(lines.next().expect("header"));
    lines.map(|l| header.iter().cloned().zip(split(l)).collect()).collect()
}

#[test]
fn a_batch_over_twelve_designs_gives_msolves_counts() {
    let data = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/designs_msolve.csv")).unwrap();
    let rows: Vec<Vec<String>> = data.lines().skip(1).map(split).collect();
    assert_eq!(rows.len(), 288);
    let t = tempfile::tempdir().unwrap();
    let mut input = String::from("id,g,h,rho1,rho2,rho3\n");
    for (i, r) in rows.iter().enumerate() {
        input += &format!("p{i},{},{},{},{},{}\n", r[0], r[1], r[2], r[3], r[4]);
    }
    let inp = t.path().join("designs.csv");
    std::fs::write(&inp, input).unwrap();
    let out = t.path().join("out");
    let st = rps3().args(["batch", "--quiet", "--input"]).arg(&inp).arg("--out").arg(&out).status().unwrap();
    assert_eq!(st.code(), Some(0), "every row certified");
    let got = summary(&out);
    assert_eq!(got.len(), 288);
    let mut designs = std::collections::BTreeSet::new();
    for (r, s) in rows.iter().zip(&got) {
        assert_eq!((&s["g"], &s["h"]), (&r[0], &r[1]), "the summary names the row's design");
        assert_eq!(s["om1_poses"], r[5], "OM1 at {r:?}: {s:?}");
        assert_eq!(s["om2_poses"], r[6], "OM2 at {r:?}: {s:?}");
        designs.insert((r[0].clone(), r[1].clone()));
    }
    assert_eq!(designs.len(), 12);
    // the certificates of a few rows of other designs verify and state their design
    for (row, r) in rows.iter().enumerate().filter(|(_, r)| r[1] != "1").step_by(29) {
        let cert = out.join(format!("certs/{row}_om1.json"));
        let o = rps3().arg("verify").arg(&cert).output().unwrap();
        let text = String::from_utf8_lossy(&o.stdout);
        assert_eq!(o.status.code(), Some(0), "{text}");
        assert!(text.contains(&format!("g = {}, h = {}", r[0], r[1])), "{text}");
    }
}

#[test]
fn the_batch_design_applies_to_rows_without_one_and_resume_keeps_it() {
    let t = tempfile::tempdir().unwrap();
    // (1, 2) at rho = (3, 2, 5/2) and its multiple (2, 4) at 2 rho: equal counts (scaling law);
    // the first row takes --g 1 --h 2, the second its own design, the third a bad one.
    let inp = t.path().join("p.jsonl");
    std::fs::write(&inp, "{\"rho\": [3, 2, 2.5]}\n{\"rho\": [6, 4, 5], \"g\": 2, \"h\": \"4\"}\n{\"rho\": [3, 3, 3], \"h\": \"-1\"}\n").unwrap();
    let out = t.path().join("o");
    let run = |extra: &[&str]| rps3().args(["batch", "--quiet", "--no-certs", "--input"]).arg(&inp).arg("--out").arg(&out).args(extra).output().unwrap();
    let o = run(&["--g", "1", "--h", "2"]);
    assert_eq!(o.status.code(), Some(2), "a malformed row: exit 2");
    let s = summary(&out);
    assert_eq!((&s[0]["g"][..], &s[0]["h"][..]), ("1", "2"));
    assert_eq!((&s[1]["g"][..], &s[1]["h"][..]), ("2", "4"));
    for om in ["om1", "om2"] {
        assert_eq!(s[0][&format!("{om}_status")], "certified");
        assert_eq!(s[0][&format!("{om}_poses")], s[1][&format!("{om}_poses")], "scaling law, {om}");
    }
    // OM1 of (1, 2) at (3, 2, 5/2) has no pose, the unit robot has 4 there
    assert_eq!(s[0]["om1_poses"], "0");
    assert_eq!(s[2]["status"], "error");
    assert!(s[2]["message"].contains("h:"), "{:?}", s[2]);
    let o = run(&["--resume"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--g or --h") && err.lines().count() == 1, "{err}");
    assert_eq!(run(&["--resume", "--g", "1", "--h", "2"]).status.code(), Some(2), "same design: resumed (the bad row stays an error)");
}
