//! The README's "A tour of the CLI" block and every example of docs/cli.md are run, so the
//! documentation cannot drift from the tool:
//!
//! - each command line of those ```sh blocks runs (`sh -c`, the built binary first on PATH) in
//!   one temporary folder per document, in order, so later lines see the files earlier ones
//!   wrote; the inputs they need are created there first (`pts.csv`, `points.csv`,
//!   `points.jsonl`, a copy of the chart certificates `certs/aspects_om*_chart.json` and the OM2 cusp tubes and of
//!   `docs/report`, and the shard folders a `merge` line joins when no earlier line made them);
//! - each must exit 0, or the code its comment documents (`# exit 1: ...`);
//! - commands whose comment says `long` (aspects, the exact 3D decomposition, the cusp curves,
//!   the demo: 5 to 40 s each) are started and given LONG_START; if they end by then their code
//!   is checked, otherwise they are stopped: their arguments were accepted (a usage error exits
//!   at once). The demo itself runs to the end in tests/report/demo.rs;
//! - the `cargo run` line (the README's demo entry point) is not run here: it is the demo;
//! - a docs/cli.md line that is word for word a README line already run is not run again;
//! - every ```text block of docs/cli.md under "## rps3 X" is the output of `rps3 X --help`
//!   (`RPS3_WRITE_CLI_HELP=1 cargo test --release --test cli readme_tour::` rewrites them).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const LONG_START: Duration = Duration::from_secs(3);

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(repo().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The ```sh blocks of a markdown text (all of them, or the first after `heading`).
fn sh_blocks(md: &str, heading: Option<&str>) -> Vec<String> {
    let text = match heading {
        Some(h) => &md[md.find(h).unwrap_or_else(|| panic!("heading {h:?}"))..],
        None => md,
    };
    let blocks: Vec<String> = text.split("```sh\n").skip(1).map(|b| b[..b.find("```").expect("closed block")].to_string()).collect();
    match heading {
        Some(_) => blocks.into_iter().take(1).collect(),
        None => blocks,
    }
}

/// A documented command: the shell text, the exit code it documents, whether it is long.
#[derive(Debug)]
struct Example {
    line: String,
    shell: String,
    code: i32,
    long: bool,
}

fn examples(blocks: &[String]) -> Vec<Example> {
    let mut out = Vec::new();
    for line in blocks.iter().flat_map(|b| b.lines()) {
        let (shell, comment) = match line.find(" #") {
            Some(i) => (line[..i].trim(), line[i + 2..].trim()),
            None => (line.trim(), ""),
        };
        if !shell.contains("rps3 ") || shell.starts_with("cargo ") {
            continue;
        }
        let code = comment
            .split("exit ")
            .nth(1)
            .and_then(|r| r.chars().next())
            .and_then(|c| c.to_digit(10))
            .map_or(0, |d| d as i32);
        out.push(Example { line: line.to_string(), shell: shell.to_string(), code, long: comment.contains("long") });
    }
    out
}

fn copy_dir(from: &Path, to: &Path, keep: &dyn Fn(&str) -> bool) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().into_string().unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(&name), keep);
        } else if keep(&name) {
            std::fs::copy(e.path(), to.join(&name)).unwrap();
        }
    }
}

/// The inputs the examples read.
fn make_inputs(dir: &Path) {
    let rows = [("3.90", "3.24", "3.24"), ("3.79", "3.24", "3.24"), ("3", "3.24", "3.5"), ("3.7", "3.1", "3.5"), ("81/25", "3.24", "3.5e0"), ("2.5", "3", "3.2")];
    let mut csv = String::from("id,rho1,rho2,rho3\n");
    let mut jsonl = String::new();
    for (k, (a, b, c)) in rows.iter().enumerate() {
        csv += &format!("p{k},{a},{b},{c}\n");
        jsonl += &format!("{{\"id\": \"p{k}\", \"rho\": [\"{a}\", \"{b}\", \"{c}\"]}}\n");
    }
    for name in ["pts.csv", "points.csv"] {
        std::fs::write(dir.join(name), &csv).unwrap();
    }
    std::fs::write(dir.join("points.jsonl"), jsonl).unwrap();
    let certs = dir.join("certs");
    std::fs::create_dir_all(&certs).unwrap();
    for f in ["aspects_om1_chart.json", "aspects_om2_chart.json", "cusp_tubes_om2.json"] {
        std::fs::copy(repo().join("certs").join(f), certs.join(f)).unwrap();
    }
    copy_dir(&repo().join("docs/report"), &dir.join("docs/report"), &|_| true);
}

fn rps3_dir() -> PathBuf {
    Path::new(env!("CARGO_BIN_EXE_rps3")).parent().unwrap().to_path_buf()
}

fn shell(dir: &Path, text: &str) -> Command {
    let path = format!("{}:{}", rps3_dir().display(), std::env::var("PATH").unwrap_or_default());
    let mut c = Command::new("sh");
    // TMPDIR: what a stopped long command leaves behind goes away with the folder
    c.arg("-c").arg(text).current_dir(dir).env("PATH", path).env("TMPDIR", dir).stdin(Stdio::null());
    c
}

/// The shard folders a merge line joins, made from pts.csv when no earlier line made them.
fn make_shards(dir: &Path, shell_text: &str) {
    let words: Vec<&str> = shell_text.split_whitespace().collect();
    let Some(i) = words.iter().position(|w| *w == "merge") else { return };
    let shards: Vec<&str> = words[i + 1..].iter().take_while(|w| !w.starts_with("--")).copied().collect();
    for (k, s) in shards.iter().enumerate() {
        if !dir.join(s).exists() {
            let cmd = format!("rps3 batch --input pts.csv --out {s} --shard {}/{} --quiet", k + 1, shards.len());
            let o = shell(dir, &cmd).output().unwrap();
            assert!(o.status.success(), "{cmd}: {}", String::from_utf8_lossy(&o.stderr));
        }
    }
}

/// Runs one example; Err describes a disagreement with the documentation.
fn run(dir: &Path, e: &Example) -> Result<&'static str, String> {
    make_shards(dir, &e.shell);
    let mut child = shell(dir, &e.shell).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().map_err(|x| x.to_string())?;
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|x| x.to_string())? {
            break Some(s);
        }
        if e.long && t0.elapsed() > LONG_START {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let Some(status) = status else { return Ok("started (documented as long, stopped)") };
    let mut err = String::new();
    if let Some(mut s) = child.stderr.take() {
        use std::io::Read;
        let _ = s.read_to_string(&mut err);
    }
    match status.code() {
        Some(c) if c == e.code => Ok("ran"),
        other => Err(format!("`{}`: exit {other:?}, documented {}; stderr: {}", e.line, e.code, err.lines().last().unwrap_or(""))),
    }
}

/// Runs the examples of one document; a command already run for an earlier document (the same
/// text) is not run again.
fn run_all(doc: &str, blocks: &[String], done: &mut Vec<String>) {
    let ex = examples(blocks);
    assert!(ex.len() >= 10, "{doc}: {} commands found", ex.len());
    let t = tempfile::tempdir().unwrap();
    make_inputs(t.path());
    let mut failures = Vec::new();
    for e in &ex {
        if done.contains(&e.shell) {
            eprintln!("{doc}: ran above: {}", e.shell);
            continue;
        }
        done.push(e.shell.clone());
        let t0 = Instant::now();
        match run(t.path(), e) {
            Ok(what) => eprintln!("{doc}: {what} in {:.1} s: {}", t0.elapsed().as_secs_f64(), e.shell),
            Err(m) => failures.push(m),
        }
    }
    assert!(failures.is_empty(), "{doc} disagrees with the tool:\n{}", failures.join("\n"));
}

#[test]
fn every_command_of_the_readme_tour_and_of_docs_cli_runs() {
    let mut done = Vec::new();
    run_all("README.md", &sh_blocks(&read("README.md"), Some("## A tour of the CLI")), &mut done);
    run_all("docs/cli.md", &sh_blocks(&read("docs/cli.md"), None), &mut done);
}

/// The ```text block of each "## rps3 X" section and the output of `rps3 X --help`.
#[test]
fn docs_cli_help_texts_are_the_tools() {
    let md = read("docs/cli.md");
    let mut fresh = String::new();
    let mut rest = md.as_str();
    let mut stale = Vec::new();
    let mut sections = 0;
    while let Some(i) = rest.find("\n## rps3 ") {
        let name_end = rest[i + 9..].find('\n').unwrap() + i + 9;
        let sub = rest[i + 9..name_end].trim().to_string();
        let Some(t) = rest[name_end..].find("```text\n").map(|t| t + name_end + 8) else { break };
        let end = rest[t..].find("```").unwrap() + t;
        let o = Command::new(env!("CARGO_BIN_EXE_rps3")).args([sub.as_str(), "--help"]).output().unwrap();
        let help = String::from_utf8(o.stdout).unwrap();
        if rest[t..end] != help {
            stale.push(sub.clone());
        }
        fresh.push_str(&rest[..t]);
        fresh.push_str(&help);
        rest = &rest[end..];
        sections += 1;
    }
    fresh.push_str(rest);
    assert!(sections >= 15, "{sections} subcommand sections");
    if std::env::var_os("RPS3_WRITE_CLI_HELP").is_some() {
        std::fs::write(repo().join("docs/cli.md"), &fresh).unwrap();
    }
    assert!(stale.is_empty(), "docs/cli.md help texts differ from `rps3 X --help` for {stale:?}: RPS3_WRITE_CLI_HELP=1 cargo test --release --test cli readme_tour::");
}
