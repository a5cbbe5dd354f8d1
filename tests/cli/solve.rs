//! `rps3 solve` from the outside: JSON shape, certificates, bad input, undecided on the DV.
use std::process::Command;

fn rps3(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().unwrap();
    (o.status.code().unwrap_or(-1), String::from_utf8_lossy(&o.stdout).into(), String::from_utf8_lossy(&o.stderr).into())
}

#[test]
fn json_output_for_table1_om1() {
    let (code, out, _) = rps3(&["solve", "--rho", "3.90,3.24,3.24", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "certified");
    assert_eq!(v["rho"], serde_json::json!(["3.90", "3.24", "3.24"]));
    assert_eq!(v["om1"]["count"], 8);
    assert_eq!(v["om2"]["count"], 8);
    assert_eq!(v["total"], 16);
    let p = &v["om1"]["poses"][0];
    assert!(p["q"].as_array().unwrap().len() == 4 && p["box"].as_array().unwrap().len() == 4);
    assert_eq!(p["q"][0], 0.0, "OM1 has q1 = 0");
}

#[test]
fn certificates_written_and_verified() {
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join("c.json");
    let (code, _, _) = rps3(&["solve", "--rho", "2.5,3,3.5", "--cert", base.to_str().unwrap()]);
    assert_eq!(code, 0);
    for om in [1, 2] {
        let f = dir.path().join(format!("c-om{om}.json"));
        let (code, out, _) = rps3(&["verify", f.to_str().unwrap()]);
        assert_eq!(code, 0, "{out}");
    }
}

#[test]
fn bad_rho_gets_one_line_error_and_exit_2() {
    for bad in ["-1,3,3", "0,3,3", "nan,3,3", "inf,3,3", "abc,3,3", "3,3", "3,3,3,3", "", "3,,3", "1e999999,3,3"] {
        let (code, out, err) = rps3(&["solve", "--rho", bad]);
        assert_eq!(code, 2, "{bad:?}: {out}{err}");
        assert_eq!(err.trim().lines().count(), 1, "{bad:?}: {err}");
        assert!(!err.contains("panicked"), "{bad:?}: {err}");
    }
    for (g, h) in [("0", "1"), ("1", "-2"), ("x", "1")] {
        let (code, _, err) = rps3(&["solve", "--rho", "3,3,3", "--g", g, "--h", h]);
        assert_eq!(code, 2, "{err}");
    }
    let (code, _, _) = rps3(&["solve", "--rho", "3,3,3", "--om", "3"]);
    assert_eq!(code, 2);
}

#[test]
fn on_the_discriminant_variety_the_answer_is_undecided_never_wrong() {
    // u = (16, 4, 4) is a rational point of the OM2 discriminant variety: its quartic factor
    // u1^2 u2^2 - u1^2 u2 u3 + u1^2 u3^2 - u1 u2^2 u3 - u1 u2 u3^2 - 9 u1 u2 u3 + u2^2 u3^2
    // vanishes there (checked exactly below), so two real solutions merge.
    let (u1, u2, u3) = (16i64, 4i64, 4i64);
    let f = u1 * u1 * u2 * u2 - u1 * u1 * u2 * u3 + u1 * u1 * u3 * u3 - u1 * u2 * u2 * u3 - u1 * u2 * u3 * u3 - 9 * u1 * u2 * u3 + u2 * u2 * u3 * u3;
    assert_eq!(f, 0);
    let (code, out, _) = rps3(&["solve", "--rho", "4,2,2", "--om", "2", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    if code == 3 {
        assert_eq!(v["status"], "undecided");
        assert!(v["om2"]["reason"].as_str().unwrap().contains("singular"));
        assert!(v["om2"]["unresolved_total"].as_u64().unwrap() > 0);
    } else {
        // A certified answer must come with a certificate the checker accepts.
        assert_eq!(code, 0);
        let dir = tempfile::tempdir().unwrap();
        let c = dir.path().join("c.json");
        assert_eq!(rps3(&["solve", "--rho", "4,2,2", "--om", "2", "--cert", c.to_str().unwrap()]).0, 0);
        assert_eq!(rps3(&["verify", c.to_str().unwrap()]).0, 0);
    }
    // Just off the variety the count is certified.
    let (code, out, _) = rps3(&["solve", "--rho", "4.000001,2,2", "--om", "2", "--json"]);
    assert_eq!(code, 0, "{out}");
}
