//! `rps3 model`: the JSON output (snapshot, and parsed back against the library), the text
//! output, and the usage errors (exit code 2, one line).

use rps3::poly::parse_poly;
use rps3::robot::{dkp_system, Design, Om};
use std::process::Command;

fn rps3(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn model_om1_json_snapshot() {
    let (code, out, err) = rps3(&["model", "--om", "1", "--json"]);
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!(out);
}

#[test]
fn json_parses_back_to_the_library_system() {
    for (om, g, h) in [(Om::One, "1", "1"), (Om::Two, "1", "1"), (Om::Two, "2", "3/5"), (Om::One, "0.5", "1e-1")] {
        let n = om.number().to_string();
        let (code, out, err) = rps3(&["model", "--om", &n, "--g", g, "--h", h, "--json"]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["om"].as_u64(), Some(om.number() as u64));
        let names: Vec<&str> = v["unknowns"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
        assert_eq!(names, om.unknowns());
        let design = Design::new(
            rps3::robot::parse_positive_rational(g).unwrap(),
            rps3::robot::parse_positive_rational(h).unwrap(),
        )
        .unwrap();
        let sys = dkp_system(&design, om);
        let eqs = v["equations"].as_array().unwrap();
        assert_eq!(eqs.len(), 4);
        for (e, p) in eqs.iter().zip(sys.equations()) {
            assert_eq!(parse_poly(e.as_str().unwrap(), &names).unwrap(), p);
        }
        assert_eq!(parse_poly(v["det_a"].as_str().unwrap(), &names).unwrap(), sys.jac_det);
        assert_eq!(parse_poly(v["singularity"].as_str().unwrap(), &names).unwrap(), sys.singularity_chart());
    }
}

#[test]
fn text_output_lists_the_system() {
    let (code, out, _) = rps3(&["model", "--om", "2"]);
    assert_eq!(code, 0);
    assert!(out.contains("unknowns: z, q1, q2, q3"));
    assert!(out.contains("N = 0:  q1^2 + q2^2 + q3^2 - 1"));
    assert!(out.contains("37 terms, degree 9"));
}

#[test]
fn bad_input_is_a_usage_error() {
    for args in [
        &["model", "--om", "3"][..],
        &["model", "--om", "0"],
        &["model", "--om", "x"],
        &["model"],
        &["model", "--om", "1", "--g", "0"],
        &["model", "--om", "1", "--g", "-1"],
        &["model", "--om", "1", "--h", "nan"],
        &["model", "--om", "1", "--h", "inf"],
        &["model", "--om", "1", "--g", "abc"],
        &["model", "--om", "1", "--g", ""],
        &["model", "--om", "1", "--h", "1/0"],
    ] {
        let (code, out, err) = rps3(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert!(!err.is_empty());
    }
    // Our own errors are exactly one line.
    let (_, _, err) = rps3(&["model", "--om", "1", "--g", "nan"]);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("rps3: error: --g"));
}
