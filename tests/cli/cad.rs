//! `rps3 slice` / `locate` / `cad` command lines: bad input is a one-line error with exit 2.
use std::process::Command;

fn rps3(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        vec!["slice", "--om", "3", "--rho1", "3"],
        vec!["slice", "--om", "1", "--rho1=-3"],
        vec!["slice", "--om", "1", "--rho1", "abc"],
        vec!["slice", "--om", "1"],
        vec!["slice", "--om", "1", "--rho1", "3", "--rho2", "2"],
        vec!["slice", "--om", "1", "--rho1", "3", "--box", "1,2,3"],
        vec!["slice", "--om", "1", "--rho1", "3", "--box", "2,1,1,2"],
        vec!["locate", "--om", "1", "--rho", "3,2"],
        vec!["locate", "--om", "1", "--rho", "3,2,1", "--decomposition", "/nonexistent.json"],
        vec!["cad", "--om", "1", "--box", "1,2,3,4"],
        vec!["cad", "--om", "2", "--budget", "0"],
        vec!["cad", "--om", "2", "--sweep", "0"],
    ] {
        let (code, _, err) = rps3(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn slice_out_then_locate_and_verify() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.json");
    let p = path.to_str().unwrap();
    let (code, out, err) = rps3(&["slice", "--om", "2", "--rho1", "3", "--out", p]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("regions by count"), "{out}");
    // (3, 3.628, 3.114): msolve counts 8 poses in OM2 (tests/data/dkp_msolve_counts.csv)
    let (code, out, err) = rps3(&["locate", "--om", "2", "--rho", "3,3.628,3.114", "--decomposition", p, "--json"]);
    assert_eq!(code, 0, "{out}{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["location"]["count"], 8);
    // another slice is refused
    let (code, _, _) = rps3(&["locate", "--om", "2", "--rho", "2,3,3", "--decomposition", p]);
    assert_eq!(code, 2);
    let (code, out, err) = rps3(&["verify", p]);
    assert_eq!(code, 0, "{out}{err}");
    // the RootFinding[Parametric]-style answers in the document
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let cells = doc["cells"].as_array().unwrap();
    let with: Vec<u64> = doc["cells_with_solutions"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap()).collect();
    let expect: Vec<u64> = cells.iter().filter(|c| c["count"].as_u64().unwrap() > 0).map(|c| c["id"].as_u64().unwrap()).collect();
    assert_eq!(with, expect);
    assert!(!with.is_empty());
    for c in cells {
        // one sample pose per certified pose
        assert_eq!(c["sample_poses"].as_array().unwrap().len() as u64, c["count"].as_u64().unwrap(), "{}", c["id"]);
        assert!(c["description"].as_str().unwrap().contains("u2 "), "{}", c["description"]);
        // each sample pose is (the centre of a certified box around) a unit quaternion
        for p in c["sample_poses"].as_array().unwrap() {
            let q: f64 = p["quaternion"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap().powi(2)).sum();
            assert!((q - 1.0).abs() < 1e-2, "{q}");
        }
    }
}
