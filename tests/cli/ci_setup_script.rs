//! The fresh-machine path of the README's two commands: `scripts/setup.sh` (called by
//! `scripts/demo.sh` and `.ci/run`) finds missing GMP/MPFR headers and, where it cannot install
//! them, prints one line naming what to install and exits 1, before cargo builds anything (a
//! missing `mpfr.h` used to end in a gmp-mpfr-sys build-script panic).
//!
//! The machine running the tests has the headers, so a machine without them is simulated: a fake
//! C compiler that fails to preprocess exactly the headers named in FAKE_MISSING, and
//! RPS3_SETUP_NO_APT=1 for a machine where apt-get cannot be used.
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A stand-in for `cc -E -x c -`: reads the one-line probe and fails when it includes a header
/// listed in FAKE_MISSING.
fn fake_cc(dir: &Path) -> PathBuf {
    let p = dir.join("fake-cc");
    std::fs::write(
        &p,
        "#!/usr/bin/env bash\nline=$(cat)\nfor h in $FAKE_MISSING; do case \"$line\" in *\"<$h>\"*) echo \"fatal error: $h: No such file or directory\" >&2; exit 1;; esac; done\nexit 0\n",
    )
    .unwrap();
    Command::new("chmod").arg("+x").arg(&p).status().unwrap();
    p
}

fn run(script: &str, cc: &Path, missing: &str) -> (Option<i32>, String, String) {
    let out = Command::new("bash")
        .arg(root().join(script))
        .env("RPS3_SETUP_CC", cc)
        .env("FAKE_MISSING", missing)
        .env("RPS3_SETUP_NO_APT", "1")
        .output()
        .unwrap();
    (out.status.code(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn missing_mpfr_header_is_one_line_naming_the_package() {
    let dir = tempfile::tempdir().unwrap();
    let cc = fake_cc(dir.path());
    let (code, out, err) = run("scripts/setup.sh", &cc, "mpfr.h");
    assert_eq!(code, Some(1), "{out}{err}");
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.contains("libmpfr-dev") && !err.contains("libgmp-dev"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // both missing: both named
    let (code, _, err) = run("scripts/setup.sh", &cc, "gmp.h mpfr.h");
    assert_eq!(code, Some(1));
    assert!(err.contains("libgmp-dev libmpfr-dev"), "{err}");
}

#[test]
fn headers_present_means_nothing_to_do() {
    let dir = tempfile::tempdir().unwrap();
    let cc = fake_cc(dir.path());
    let (code, out, err) = run("scripts/setup.sh", &cc, "");
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(err.is_empty() && out.is_empty(), "silent when nothing is missing: {out}{err}");
}

#[test]
fn no_compiler_is_one_line_too() {
    let (code, _, err) = run("scripts/setup.sh", Path::new("/nonexistent/cc"), "");
    assert_eq!(code, Some(1));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("no C compiler"), "{err}");
}

/// The demo command stops at the set-up step (before cargo) on such a machine, with the same line.
#[test]
fn demo_command_stops_before_building() {
    let dir = tempfile::tempdir().unwrap();
    let cc = fake_cc(dir.path());
    let (code, out, err) = run("scripts/demo.sh", &cc, "mpfr.h");
    assert_eq!(code, Some(1), "{out}{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("libmpfr-dev"), "{err}");
    assert!(!err.contains("Compiling"), "cargo never started: {err}");
}

/// `.ci/run` and the demo script share the set-up step.
#[test]
fn ci_and_demo_call_the_same_setup() {
    for f in [".ci/run", "scripts/demo.sh"] {
        let text = std::fs::read_to_string(root().join(f)).unwrap();
        assert!(text.lines().any(|l| l.trim() == "bash scripts/setup.sh"), "{f} calls scripts/setup.sh");
    }
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    assert!(readme.contains("bash scripts/demo.sh"), "the README's demo command is the script");
}
