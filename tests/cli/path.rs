//! `rps3 path` and `rps3 verify` on path certificates from the command line: exit codes and
//! one-line errors.
use std::process::Command;

fn rps3(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().expect("run rps3");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

#[test]
fn bad_waypoints_are_usage_errors_with_one_line() {
    for via in ["P9,P1", "P5,P1", "3:0.5:0.5:0.5,P1", "3:0.9:0.9,P1", "3:abc:0,P1", "3:0.1:0.1:0.1:0.1,P1", "P1"] {
        let (code, _, err) = rps3(&["path", "--om", "1", "--via", via]);
        assert_eq!(code, 2, "--via {via}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "--via {via}: {err}");
        assert!(err.starts_with("rps3: error:"), "{err}");
    }
}

#[test]
fn straight_crossing_exits_1_and_explicit_clean_path_exits_0() {
    let (code, _, err) = rps3(&["path", "--om", "1", "--via", "P1,P4", "--no-detour"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("crosses det A = 0"), "{err}");
    // Two explicit points near the disk centre at z = 3 (det A < 0 there in OM1, see the slice
    // figure): a short straight segment, certified; JSON output parses and reports the sign.
    let (code, out, err) = rps3(&["path", "--om", "1", "--via", "3:0:0,3:0.1:0.05", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["det_a_sign"], -1);
    assert_eq!(v["closed"], false);
    assert_eq!(v["distinct_solutions"], 0);
}

#[test]
fn verify_accepts_the_stored_path_certificates_and_rejects_a_tampered_one() {
    let dir = env!("CARGO_MANIFEST_DIR");
    for f in ["path_om1.json", "path_om2.json"] {
        let (code, out, err) = rps3(&["verify", &format!("{dir}/certs/{f}")]);
        assert_eq!(code, 0, "{f}: {out}{err}");
        assert!(out.contains("valid"), "{out}");
    }
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(format!("{dir}/certs/path_om2.json")).unwrap()).unwrap();
    v["segments"][1]["signs"][0] = serde_json::Value::from(-1);
    let tmp = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(tmp.path(), serde_json::to_string(&v).unwrap()).unwrap();
    let (code, _, err) = rps3(&["verify", tmp.path().to_str().unwrap()]);
    assert_eq!(code, 1, "{err}");
}

/// `--prove-separated`: P1 | P4 (OM1) and P5 | P8 (OM2) are proven and printed; other pairs are
/// usage errors.
#[test]
fn prove_separated_p1_p4_p5_p8_and_rejects_other_pairs() {
    let bin = env!("CARGO_BIN_EXE_rps3");
    for (om, via, from) in [("1", "P4,P1", "from P4 to P1"), ("2", "P8,P5", "from P8 to P5")] {
        let out = std::process::Command::new(bin).args(["path", "--om", om, "--via", via, "--prove-separated", "--json"]).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["separated"], true);
        assert_eq!(v["om"], om.parse::<u64>().unwrap());
        let s = v["verifier"].as_str().unwrap();
        assert!(s.contains(from) && s.contains("meets det A = 0"), "{s}");
    }
    for args in [["path", "--om", "2", "--via", "P5,P6", "--prove-separated"], ["path", "--om", "1", "--via", "P1,P2", "--prove-separated"], ["path", "--om", "1", "--via", "P5,P8", "--prove-separated"]] {
        let out = std::process::Command::new(bin).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}
