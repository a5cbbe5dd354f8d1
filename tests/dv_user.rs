//! The DV of a user's own parametric system (golden test: x^3 - a x + b -> 4 a^3 - 27 b^2).
use rps3::elim::user::{parse_system, user_dv};
use rps3::poly::parse_poly;

#[test]
fn cubic_golden_and_quadratic() {
    let sys = parse_system("# golden\nunknowns: x\nparameters: a, b\nequations:\nx^3 - a*x + b\n").unwrap();
    let dv = user_dv(&sys).unwrap();
    assert_eq!(dv.poly, parse_poly("4*a^3 - 27*b^2", &["a", "b"]).unwrap().primitive_part());
    let sys = parse_system("unknowns: x\nparameters: p, q\nequations: x^2 + p*x = -q").unwrap();
    assert_eq!(user_dv(&sys).unwrap().poly, parse_poly("p^2 - 4*q", &["p", "q"]).unwrap().primitive_part());
}

#[test]
fn bad_systems_are_rejected() {
    assert!(parse_system("unknowns: x\nparameters: a\nequations:\nx^2 - a\nx - 1").is_err());
    assert!(parse_system("unknowns: x\nparameters: x\nequations:\nx^2").is_err());
    assert!(parse_system("parameters: a\nequations:\nx^2").is_err());
    let two = parse_system("unknowns: x, y\nparameters: a\nequations:\nx^2 + y^2 - a\nx - y").unwrap();
    assert!(user_dv(&two).is_err(), "several unknowns are not supported and must say so");
}

#[test]
fn cli_reads_a_system_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cubic.txt");
    std::fs::write(&path, "unknowns: x\nparameters: a, b\nequations:\nx^3 - a*x + b\n").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["dv", "--system", path.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = parse_poly(v["poly"].as_str().unwrap(), &["a", "b"]).unwrap();
    assert_eq!(p, parse_poly("4*a^3 - 27*b^2", &["a", "b"]).unwrap().primitive_part());
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["dv", "--om", "1", "--rho1", "-2"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["cusps", "--om", "1", "--rho1", "x"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&bad.stderr).lines().count(), 1);
}
