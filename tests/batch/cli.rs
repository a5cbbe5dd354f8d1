//! `rps3 batch` and `rps3 merge` as a user runs them: real processes, real files.
//!
//! Claims tested: the summaries do not depend on --jobs; four shards merged equal one run (and
//! merge --verify accepts every certificate); a run killed with SIGKILL mid-way and resumed equals
//! an uninterrupted run, nothing lost or duplicated; malformed rows are reported per row and the
//! others are solved; an empty input is a one-line usage error (exit 2).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn rps3() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rps3"))
}

fn run(args: &[&str]) -> Output {
    rps3().args(args).output().expect("start rps3")
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// `n` joint positions with two decimals, from a fixed LCG (around the Table 1 points, so both
/// 8-pose and fewer-pose regions occur).
fn points_csv(n: usize) -> String {
    let mut x: u64 = 0x2545F4914F6CDD1D;
    let mut next = |lo: u64, span: u64| {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (x >> 33) % span
    };
    let mut out = String::from("rho1,rho2,rho3\n");
    for _ in 0..n {
        let (a, b, c) = (next(250, 200), next(250, 150), next(250, 150));
        out += &format!("{}.{:02},{}.{:02},{}.{:02}\n", a / 100, a % 100, b / 100, b % 100, c / 100, c % 100);
    }
    out
}

fn write_input(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write input");
    p
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("read {}: {e}", p.display()))
}

fn summary_rows(dir: &Path) -> Vec<String> {
    read(&dir.join("summary.csv")).lines().skip(1).map(String::from).collect()
}

fn certs_of(dir: &Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(dir.join("certs"))
        .expect("certs dir")
        .flatten()
        .map(|e| (e.file_name().to_string_lossy().to_string(), read(&e.path())))
        .collect();
    v.sort();
    v
}

#[test]
fn summary_does_not_depend_on_jobs_and_shards_merge_to_the_single_run() {
    let t = tempfile::tempdir().expect("tempdir");
    let input = write_input(t.path(), "pts.csv", &points_csv(16));
    let one = t.path().join("j1");
    let two = t.path().join("j2");
    let o1 = run(&["batch", "--input", s(&input), "--out", s(&one), "--jobs", "1"]);
    let o2 = run(&["batch", "--input", s(&input), "--out", s(&two), "--jobs", "2"]);
    assert!(matches!(o1.status.code(), Some(0) | Some(3)), "{}", String::from_utf8_lossy(&o1.stderr));
    assert_eq!(o1.status.code(), o2.status.code());
    assert_eq!(read(&one.join("summary.csv")), read(&two.join("summary.csv")));
    assert_eq!(read(&one.join("summary.jsonl")), read(&two.join("summary.jsonl")));
    assert_eq!(certs_of(&one), certs_of(&two));
    let rows = summary_rows(&one);
    assert_eq!(rows.len(), 16);
    for (i, r) in rows.iter().enumerate() {
        assert!(r.starts_with(&format!("{i},")), "row order: {r}");
        // poses = real solutions / 2, and per OM 0, 4 or 8 poses (the paper's regions)
        let f: Vec<&str> = r.split(',').collect();
        for om in 0..2 {
            let base = 8 + 5 * om;
            if f[base] == "certified" {
                let real: usize = f[base + 1].parse().unwrap();
                let poses: usize = f[base + 2].parse().unwrap();
                assert_eq!(real, 2 * poses);
                assert!([0, 4, 8].contains(&poses), "{r}");
            }
        }
    }

    // Four shards, merged, equal the single run.
    let mut dirs = Vec::new();
    for k in 1..=4 {
        let d = t.path().join(format!("shard{k}"));
        let o = run(&["batch", "--input", s(&input), "--out", s(&d), "--jobs", "1", "--shard", &format!("{k}/4")]);
        assert!(matches!(o.status.code(), Some(0) | Some(3)));
        let mine = summary_rows(&d);
        assert!(mine.iter().all(|r| r.split(',').next().unwrap().parse::<usize>().unwrap() % 4 == k - 1));
        dirs.push(d);
    }
    // Missing a shard: refused, exit 2.
    let partial = t.path().join("partial");
    let o = run(&["merge", s(&dirs[0]), s(&dirs[1]), s(&dirs[2]), "--out", s(&partial)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("in none of the folders"));
    // A shard twice: refused, exit 2.
    let twice = t.path().join("twice");
    let o = run(&["merge", s(&dirs[0]), s(&dirs[0]), "--out", s(&twice)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("overlapping"));

    let merged = t.path().join("merged");
    let mut args = vec!["merge"];
    args.extend(dirs.iter().map(|d| s(d)));
    args.extend(["--out", s(&merged), "--verify"]);
    let o = run(&args);
    assert_eq!(o.status.code(), o1.status.code(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains(", 0 invalid"));
    assert_eq!(read(&merged.join("summary.csv")), read(&one.join("summary.csv")));
    assert_eq!(read(&merged.join("summary.jsonl")), read(&one.join("summary.jsonl")));
    assert_eq!(certs_of(&merged), certs_of(&one));
}

#[test]
fn killed_run_resumes_to_the_uninterrupted_result() {
    let t = tempfile::tempdir().expect("tempdir");
    let n = 240;
    let input = write_input(t.path(), "pts.csv", &points_csv(n));
    let full = t.path().join("full");
    let o = run(&["batch", "--input", s(&input), "--out", s(&full), "--jobs", "2"]);
    assert!(matches!(o.status.code(), Some(0) | Some(3)), "{}", String::from_utf8_lossy(&o.stderr));

    let cut = t.path().join("cut");
    let mut child = rps3()
        .args(["batch", "--input", s(&input), "--out", s(&cut), "--jobs", "2"])
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let rows_dir = cut.join("rows");
    let count = |d: &Path| std::fs::read_dir(d).map(|r| r.flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".json") && !e.file_name().to_string_lossy().starts_with('.')).count()).unwrap_or(0);
    let t0 = std::time::Instant::now();
    while count(&rows_dir) < n / 6 && t0.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().expect("SIGKILL"); // std sends SIGKILL on Unix
    let _ = child.wait();
    let done_before = count(&rows_dir);
    assert!(done_before < n, "the run finished before it could be killed ({done_before} rows)");
    assert!(!cut.join("summary.csv").exists(), "killed before the end: no summary yet");

    // Without --resume the folder is refused.
    let o = run(&["batch", "--input", s(&input), "--out", s(&cut)]);
    assert_eq!(o.status.code(), Some(2));

    let o = run(&["batch", "--input", s(&input), "--out", s(&cut), "--jobs", "1", "--resume"]);
    assert!(matches!(o.status.code(), Some(0) | Some(3)), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(&format!("{n} rows in shard 1/1")), "{err}");
    assert!(err.contains("resumed"), "{err}");
    assert_eq!(read(&cut.join("summary.csv")), read(&full.join("summary.csv")));
    assert_eq!(read(&cut.join("summary.jsonl")), read(&full.join("summary.jsonl")));
    assert_eq!(summary_rows(&cut).len(), n);
    assert_eq!(certs_of(&cut), certs_of(&full));
    // No temporary file survives the resume.
    for d in [cut.clone(), cut.join("rows"), cut.join("certs")] {
        assert!(std::fs::read_dir(&d).unwrap().flatten().all(|e| !e.file_name().to_string_lossy().contains(".tmp")));
    }
}

#[test]
fn malformed_rows_are_reported_and_the_rest_is_solved() {
    let t = tempfile::tempdir().expect("tempdir");
    let input = write_input(
        t.path(),
        "bad.csv",
        "id,rho1,rho2,rho3\nok,3.90,3.24,3.24\nneg,-1,3,3\nnan,nan,3,3\nshort,3,3\nzero,0,3,3\njunk,3x,3,3\n",
    );
    let out = t.path().join("o");
    let o = run(&["batch", "--input", s(&input), "--out", s(&out), "--om", "1"]);
    assert_eq!(o.status.code(), Some(2));
    let rows = summary_rows(&out);
    assert_eq!(rows.len(), 6);
    assert!(rows[0].starts_with("0,ok,1,1,3.90,3.24,3.24,certified,certified,16,8,4,4,"), "{}", rows[0]);
    for (r, want) in rows[1..].iter().zip(["must be positive", "not a positive number", "3 fields", "must be positive", "not a positive number"]) {
        assert!(r.contains(",error,") && r.contains(want), "{r}");
    }
    // JSONL: both object forms, and bad lines.
    let input = write_input(t.path(), "pts.jsonl", "{\"rho\":[3.9,3.24,\"81/25\"]}\n{\"rho1\":3.9,\"rho2\":3.24,\"rho3\":3.24,\"id\":\"x\"}\n{\"rho\":[1,2]}\nnot json\n");
    let out = t.path().join("j");
    let o = run(&["batch", "--input", s(&input), "--out", s(&out), "--om", "1", "--no-certs"]);
    assert_eq!(o.status.code(), Some(2));
    let rows = summary_rows(&out);
    assert!(rows[0].contains(",certified,16,8,") && rows[1].starts_with("1,x,") && rows[1].contains(",certified,16,8,"));
    assert!(rows[2].contains(",error,") && rows[3].contains("not JSON"));
    assert!(!out.join("certs/0_om1.json").exists());
}

#[test]
fn bad_invocations_are_one_line_usage_errors() {
    let t = tempfile::tempdir().expect("tempdir");
    let empty = write_input(t.path(), "empty.csv", "");
    let header_only = write_input(t.path(), "h.csv", "rho1,rho2,rho3\n");
    let good = write_input(t.path(), "g.csv", "rho1,rho2,rho3\n3.9,3.24,3.24\n");
    let out = t.path().join("o");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["batch", "--input", s(&empty), "--out", s(&out)], "empty"),
        (vec!["batch", "--input", s(&header_only), "--out", s(&out)], "empty"),
        (vec!["batch", "--input", "/nonexistent/x.csv", "--out", s(&out)], "cannot read"),
        (vec!["batch", "--input", s(&good), "--out", s(&out), "--shard", "0/4"], "K/N"),
        (vec!["batch", "--input", s(&good), "--out", s(&out), "--shard", "5/4"], "K/N"),
        (vec!["batch", "--input", s(&good), "--out", s(&out), "--om", "3"], "--om"),
        (vec!["batch", "--input", s(&good), "--out", s(&out), "--jobs", "0"], "--jobs"),
        (vec!["merge", "/nonexistent", "--out", s(&out)], "not a batch folder"),
    ];
    for (args, want) in cases {
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want) && err.trim().lines().count() == 1, "{args:?}: {err}");
    }
}
