//! The checker rejects tampered certificates, and `rps3 verify` maps the outcome to exit codes
//! (0 valid, 1 invalid, 2 unreadable or malformed).
use rps3::verify::{verify_value, VerifyError};
use serde_json::Value;
use std::process::Command;

fn table1_om1() -> Value {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn assert_invalid(v: &Value, what: &str) {
    match verify_value(v) {
        Err(VerifyError::Invalid(_)) | Err(VerifyError::Malformed(_)) => {}
        Ok(s) => panic!("{what}: tampered certificate accepted: {s}"),
    }
}

#[test]
fn untouched_certificate_is_valid() {
    assert!(verify_value(&table1_om1()).is_ok());
}

#[test]
fn changed_solution_box_endpoint_is_rejected() {
    let mut v = table1_om1();
    // shrink a solution box so that it no longer holds its Krawczyk image / covered leaves
    let c = v["solutions"][0]["center"][1].as_str().unwrap().to_string();
    v["solutions"][0]["box"][1][0] = Value::String(c);
    assert_invalid(&v, "solution box endpoint");
}

#[test]
fn dropped_leaf_is_rejected() {
    let mut v = table1_om1();
    let t = v["tree"].as_array_mut().unwrap();
    t.pop();
    assert_invalid(&v, "dropped leaf");
}

#[test]
fn changed_rho_is_rejected() {
    let mut v = table1_om1();
    v["rho"][0] = Value::String("391/100".into());
    assert_invalid(&v, "rho");
}

#[test]
fn changed_count_is_rejected() {
    let mut v = table1_om1();
    v["claim"]["poses"] = Value::from(7);
    assert_invalid(&v, "poses");
    let mut v = table1_om1();
    v["claim"]["real_solutions"] = Value::from(14);
    assert_invalid(&v, "real_solutions");
}

#[test]
fn swapped_operation_mode_is_rejected() {
    let mut v = table1_om1();
    v["om"] = Value::from(2);
    assert_invalid(&v, "om only");
    let mut v = table1_om1();
    v["om"] = Value::from(2);
    v["unknowns"] = serde_json::json!(["z", "q1", "q2", "q3"]);
    assert_invalid(&v, "om and unknowns");
}

#[test]
fn dropped_solution_pair_is_rejected() {
    let mut v = table1_om1();
    let sols = v["solutions"].as_array_mut().unwrap();
    sols.truncate(sols.len() - 2);
    v["claim"]["real_solutions"] = Value::from(14);
    v["claim"]["poses"] = Value::from(7);
    assert_invalid(&v, "dropped solution pair");
}

#[test]
fn changed_exclusion_equation_is_rejected() {
    let v = table1_om1();
    let t = v["tree"].as_array().unwrap();
    // a leaf excluded by G3 - c over its narrowed box (m7) is in general not excluded by
    // G1 - a (m5): try m7 leaves until one such change is caught
    let idx: Vec<usize> = t.iter().enumerate().filter(|(_, s)| s.as_str() == Some("m7")).map(|(i, _)| i).collect();
    assert!(!idx.is_empty());
    let mut rejected = false;
    for &i in idx.iter().take(50) {
        let mut w = v.clone();
        w["tree"][i] = Value::String("m5".into());
        if verify_value(&w).is_err() {
            rejected = true;
            break;
        }
    }
    assert!(rejected, "no m7 -> m5 change was caught");
}

#[test]
fn narrowed_leaf_without_narrowing_is_rejected() {
    // the same test without the narrowing (x7 instead of m7) fails on the unnarrowed box
    let v = table1_om1();
    let t = v["tree"].as_array().unwrap();
    let idx: Vec<usize> = t.iter().enumerate().filter(|(_, s)| s.as_str() == Some("m7")).map(|(i, _)| i).collect();
    let caught = idx.iter().take(50).any(|&i| {
        let mut w = v.clone();
        w["tree"][i] = Value::String("x7".into());
        verify_value(&w).is_err()
    });
    assert!(caught, "no m7 -> x7 change was caught");
}

fn reduced_om1() -> Value {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1_reduced.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// The superseded schemas (1 and 2: four unknowns, 4: the reduced form with an array tree) are
/// refused by name, as malformed (exit 2), with what replaces them; whatever the file holds.
#[test]
fn superseded_schemas_are_refused_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [("rps3/dkp/1", "rps3/dkp/3", table1_om1()), ("rps3/dkp/2", "rps3/dkp/3", table1_om1()), ("rps3/dkp/4", "rps3/dkp/5", reduced_om1())];
    for (old, new, mut v) in cases {
        v["schema"] = Value::String(old.into());
        let why = format!("{old} is a superseded schema; re-solve to get {new}");
        assert_eq!(verify_value(&v), Err(VerifyError::Malformed(why.clone())));
        // schema 4 wrote the tree as an array: refused for the schema, not for the array
        if old == "rps3/dkp/4" {
            v["tree"] = serde_json::json!(v["tree"].as_str().unwrap().split(' ').collect::<Vec<_>>());
            assert_eq!(verify_value(&v), Err(VerifyError::Malformed(why.clone())));
        }
        let f = dir.path().join("old.json");
        std::fs::write(&f, serde_json::to_string(&v).unwrap()).unwrap();
        let (code, _, err) = rps3(&["verify", f.to_str().unwrap()]);
        assert_eq!(code, 2, "{old}: {err}");
        assert_eq!(err.lines().count(), 1, "one-line error: {err}");
        assert!(err.contains(&why), "{old}: {err}");
    }
}

/// The leaf kinds of the first schema (`x<e>` natural, `c<e>` centred, `n:` Krawczyk
/// exclusion, without narrowing) are still schema-3 leaves. The Table 1 certificate writes none,
/// so they are checked on a domain enlarged above z = 17/4 (allowed: the domain must only hold
/// |z| <= min rho + h), where E = 3 z^2 + Q(q) - (a + 2b) excludes every box.
#[test]
fn unnarrowed_leaves_are_checked_in_schema_3() {
    let base = table1_om1();
    let high = |leaf: [&str; 4]| {
        let mut v = base.clone();
        v["domain"][0][1] = Value::String("33/4".into());
        let mut t = vec!["s0:17/4".to_string()];
        t.extend(base["tree"].as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_string()));
        // the high part z in [17/4, 33/4] cut in four along z and q2
        t.extend(["s0:25/4", "s1:0", leaf[0], leaf[1], "s1:0", leaf[2], leaf[3]].map(str::to_string));
        v["tree"] = serde_json::json!(t);
        v
    };
    // row 0 of Y selects E (the second equation of the Krawczyk system): K_0 misses the box
    let kraw = "n:0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
    let v = high(["x4", "c4", kraw, "x4"]);
    let s = verify_value(&v).expect("x4, c4 and n: leaves above the z range");
    assert!(s.contains(&format!("exactly 16 real solutions = 8 poses ({} leaves checked)", 1024 + 4)), "{s}");
    // N does not exclude these boxes (they hold points of the unit sphere), nor Krawczyk with
    // Y = 0 (K = y lies in the box)
    for bad in [["x3", "c4", kraw, "x4"], ["x4", "c3", kraw, "x4"], ["x4", "c4", "n:0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0", "x4"]] {
        match verify_value(&high(bad)) {
            Err(VerifyError::Invalid(m)) => assert!(m.contains("does not hold on its box"), "{bad:?}: {m}"),
            other => panic!("{bad:?}: {other:?}"),
        }
    }
}

#[test]
fn tampered_centred_leaves_are_rejected() {
    let v = table1_om1();
    let idx: Vec<usize> =
        v["tree"].as_array().unwrap().iter().enumerate().filter(|(_, t)| t.as_str().unwrap().starts_with('q')).map(|(i, _)| i).collect();
    assert!(idx.len() > 10, "the Table 1 certificate has centred leaves");
    // the centre moved far outside the box: the form no longer excludes
    let caught_center = idx.iter().take(40).any(|&i| {
        let mut w = v.clone();
        let t = w["tree"][i].as_str().unwrap().to_string();
        let (head, _) = t.split_once(':').unwrap();
        w["tree"][i] = Value::String(format!("{head}:0,1,1,1"));
        verify_value(&w).is_err()
    });
    assert!(caught_center, "no moved centre was caught");
    // another equation (G1 <-> G3) that does not exclude the box
    let caught_eq = idx.iter().take(40).any(|&i| {
        let mut w = v.clone();
        let t = w["tree"][i].as_str().unwrap().to_string();
        let swapped = if t.starts_with("q7") { t.replacen("q7", "q5", 1) } else { t.replacen("q5", "q7", 1) };
        w["tree"][i] = Value::String(swapped);
        verify_value(&w).is_err()
    });
    assert!(caught_eq, "no swapped equation was caught");
    // an equation index that does not exist, and a malformed centre
    let mut w = v.clone();
    let t = w["tree"][idx[0]].as_str().unwrap().to_string();
    w["tree"][idx[0]] = Value::String(format!("q9:{}", t.split_once(':').unwrap().1));
    assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))));
    let mut w = v.clone();
    w["tree"][idx[0]] = Value::String("q5:1,2,3".into());
    assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))));
}

#[test]
fn shrunk_domain_is_rejected() {
    let mut v = table1_om1();
    v["domain"][0][1] = Value::String("3".into());
    assert_invalid(&v, "domain z bound below min rho + h");
}

fn rps3(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().unwrap();
    (o.status.code().unwrap_or(-1), String::from_utf8_lossy(&o.stdout).into(), String::from_utf8_lossy(&o.stderr).into())
}

#[test]
fn verify_exit_codes() {
    let dir = tempfile::tempdir().unwrap();
    let good = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1.json");
    let (code, out, _) = rps3(&["verify", good]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("valid"));

    let mut v = table1_om1();
    v["claim"]["poses"] = Value::from(9);
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, serde_json::to_string(&v).unwrap()).unwrap();
    let (code, _, err) = rps3(&["verify", bad.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert_eq!(err.lines().count(), 1, "one-line error: {err}");

    let junk = dir.path().join("junk.json");
    std::fs::write(&junk, "{ not json").unwrap();
    assert_eq!(rps3(&["verify", junk.to_str().unwrap()]).0, 2);
    let truncated = dir.path().join("trunc.json");
    let text = std::fs::read_to_string(good).unwrap();
    std::fs::write(&truncated, &text[..text.len() / 2]).unwrap();
    assert_eq!(rps3(&["verify", truncated.to_str().unwrap()]).0, 2);
    let mut w = table1_om1();
    w["schema"] = Value::String("rps3/dkp/99".into());
    let wrong = dir.path().join("wrong.json");
    std::fs::write(&wrong, serde_json::to_string(&w).unwrap()).unwrap();
    assert_eq!(rps3(&["verify", wrong.to_str().unwrap()]).0, 2);
    assert_eq!(rps3(&["verify", "/nonexistent/cert.json"]).0, 2);
}
