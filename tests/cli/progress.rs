//! Progress (cli/progress.rs) is drawn on stderr only when it is a terminal, and never with
//! `--quiet`: piped runs keep stderr free of it, runs under a pseudo-terminal (`script`) show the
//! steps. The demo is not run here (tests/report/demo.rs runs it, piped).

use std::path::Path;
use std::process::Command;

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_rps3")
}

/// Commands that draw progress, with the text of one of their steps; run in `dir`.
fn cases(dir: &Path) -> Vec<(Vec<String>, &'static str)> {
    std::fs::write(dir.join("pts.csv"), "rho1,rho2,rho3\n3.9,3.24,3.24\n3,3.24,3.5\n").unwrap();
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    vec![
        (s(&["slice", "--om", "2", "--rho1", "3"]), "done: OM2: DV slice"),
        (s(&["dv", "--om", "2"]), "done: OM2: discriminant variety"),
        (s(&["cad", "--om", "1", "--sweep", "1"]), "ETA"),
        (s(&["batch", "--input", "pts.csv", "--out", "run", "--om", "1"]), "ETA"),
    ]
}

#[test]
fn piped_stderr_gets_no_progress() {
    let t = tempfile::tempdir().unwrap();
    for (args, step) in cases(t.path()) {
        let o = Command::new(bin()).args(&args).current_dir(t.path()).output().unwrap();
        assert!(o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!err.contains(step) && !err.contains("done:") && !err.contains('\r'), "{args:?} drew progress into a pipe: {err}");
    }
}

/// Runs `rps3 ARGS` under a pseudo-terminal with `script`; None when `script` is missing.
fn on_a_terminal(dir: &Path, args: &[String]) -> Option<String> {
    let cmd = std::iter::once(bin().to_string()).chain(args.iter().cloned()).collect::<Vec<_>>().join(" ");
    let o = Command::new("script").args(["-qec", &format!("{cmd} >/dev/null"), "/dev/null"]).current_dir(dir).output().ok()?;
    assert!(o.status.success(), "{cmd}: {}", String::from_utf8_lossy(&o.stdout));
    Some(String::from_utf8_lossy(&o.stdout).into_owned())
}

#[test]
fn a_terminal_shows_the_steps_unless_quiet() {
    let t = tempfile::tempdir().unwrap();
    for (args, step) in cases(t.path()) {
        let _ = std::fs::remove_dir_all(t.path().join("run"));
        let Some(shown) = on_a_terminal(t.path(), &args) else {
            eprintln!("`script` (util-linux) not installed: the terminal half of this test is skipped");
            return;
        };
        assert!(shown.contains(step), "{args:?} on a terminal: no {step:?} in {shown:?}");
        let _ = std::fs::remove_dir_all(t.path().join("run"));
        let quiet: Vec<String> = args.iter().cloned().chain(["--quiet".to_string()]).collect();
        let shown = on_a_terminal(t.path(), &quiet).unwrap();
        assert!(!shown.contains(step) && !shown.contains("done:"), "{quiet:?} on a terminal drew {shown:?}");
    }
}
