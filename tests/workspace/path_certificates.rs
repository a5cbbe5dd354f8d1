//! Certified non-singular assembly-mode changing trajectories (the paper's main claim):
//! the stored certificates are accepted by the independent checker, tampered ones are rejected,
//! and paths that meet det A = 0 are reported as crossing.

use rps3::robot::{dkp_system, inverse_kinematics, Design, Om};
use rps3::verify::{verify_value, VerifyError};
use rps3::workspace::lift::{lift_f64, segment_point};
use rps3::workspace::path::{plan_path, PathError, PathOptions, WaypointSpec};
use rps3::workspace::segment::DetA;
use serde_json::Value;

fn load(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(name);
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn named(v: &[&str]) -> Vec<WaypointSpec> {
    v.iter().map(|s| WaypointSpec::Named(s.to_string())).collect()
}

#[test]
fn stored_certificates_are_accepted() {
    for (file, om, labels) in [("path_om1.json", 1, ["P1", "P2", "P3"]), ("path_om2.json", 2, ["P5", "P6", "P7"])] {
        let v = load(file);
        let summary = verify_value(&v).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(summary.contains("3 distinct DKP solutions"), "{summary}");
        assert!(summary.contains("closed"), "{summary}");
        assert_eq!(v["om"], om);
        let got: Vec<&str> = v["waypoints"].as_array().unwrap().iter().filter(|w| !w["solution_box"].is_null()).map(|w| w["label"].as_str().unwrap()).collect();
        assert_eq!(&got[..3], &labels, "{file}");
        assert_eq!(got.first(), got.last(), "{file}: the loop returns to its start");
    }
}

/// Applies `f` to a copy of the certificate and expects the checker to reject it.
fn rejected(v: &Value, f: impl FnOnce(&mut Value)) -> VerifyError {
    let mut w = v.clone();
    f(&mut w);
    verify_value(&w).expect_err("tampered certificate accepted")
}

#[test]
fn tampered_certificates_are_rejected() {
    let v = load("path_om1.json");
    // One changed number in a waypoint (the start moves out of its solution box).
    let e = rejected(&v, |w| w["waypoints"][0]["point"][0] = Value::String("3".into()));
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // One changed sign.
    let e = rejected(&v, |w| w["segments"][0]["signs"][0] = Value::from(-1));
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // A claim of the other sign everywhere.
    let e = rejected(&v, |w| {
        w["claim"]["det_a_sign"] = Value::from(-1);
        for s in w["segments"].as_array_mut().unwrap() {
            for x in s["signs"].as_array_mut().unwrap() {
                *x = Value::from(-1);
            }
        }
    });
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // Pieces merged: keep only the end points of the longest segment: one piece too wide to prove.
    let widest = v["segments"].as_array().unwrap().iter().enumerate().max_by_key(|(_, s)| s["signs"].as_array().unwrap().len()).unwrap().0;
    let e = rejected(&v, |w| {
        w["segments"][widest]["breaks"] = serde_json::json!(["0", "1"]);
        w["segments"][widest]["signs"] = serde_json::json!([1]);
    });
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // A detour waypoint moved onto the straight line P1 -> P2, which crosses det A = 0.
    let e = rejected(&v, |w| {
        let p1 = w["waypoints"][0]["point"].clone();
        w["waypoints"][1]["point"] = p1;
    });
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // A break moved out of order.
    let e = rejected(&v, |w| w["segments"][0]["breaks"][1] = Value::String("2".into()));
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // A solution box shrunk away from the solution (Krawczyk must fail or the point leave it).
    let e = rejected(&v, |w| {
        let c = w["waypoints"][0]["point"][1].clone();
        w["waypoints"][0]["solution_box"][1] = serde_json::json!([c, c]);
    });
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // Overclaiming.
    let e = rejected(&v, |w| w["claim"]["distinct_solutions"] = Value::from(4));
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    let e = rejected(&v, |w| w["claim"]["closed"] = Value::from(false));
    assert!(matches!(e, VerifyError::Invalid(_)), "{e}");
    // Unreadable structure.
    let e = rejected(&v, |w| w["segments"][0]["breaks"][1] = Value::String("one half".into()));
    assert!(matches!(e, VerifyError::Malformed(_)), "{e}");
    let e = rejected(&v, |w| w.as_object_mut().unwrap().remove("segments").map(|_| ()).unwrap());
    assert!(matches!(e, VerifyError::Malformed(_)), "{e}");
}

#[test]
fn straight_p1_p4_is_reported_as_crossing() {
    let opts = PathOptions { detour: false, ..Default::default() };
    match plan_path(&Design::unit(), Om::One, &named(&["P1", "P4"]), &opts) {
        Err(PathError::Crossing(m)) => assert!(m.contains("crosses det A = 0"), "{m}"),
        other => panic!("expected a proven crossing, got {other:?}"),
    }
    // Without detours the paper's P1 -> P2 straight segment also meets det A = 0 (hence the
    // paper's intermediate point).
    match plan_path(&Design::unit(), Om::One, &named(&["P1", "P2"]), &opts) {
        Err(PathError::Crossing(_)) | Err(PathError::Undecided(_)) => {}
        other => panic!("expected P1 -> P2 straight to fail, got {other:?}"),
    }
}

#[test]
fn a_pose_with_negative_det_a_cannot_be_joined() {
    // The other pose of the same joint position near z = -3 has det A < 0 (solver, certified).
    let rho = ["39/10", "81/25", "81/25"].map(|s| s.parse::<rug::Rational>().unwrap());
    let out = rps3::solve::solve_om(&Design::unit(), Om::One, &rho, &Default::default());
    let neg = out.poses.iter().find(|p| p.det_a_sign == Some(-1)).expect("a det A < 0 pose");
    let proj = rps3::workspace::lift::project(Om::One, &neg.unknowns);
    let specs = vec![WaypointSpec::Named("P1".into()), WaypointSpec::Explicit(proj)];
    match plan_path(&Design::unit(), Om::One, &specs, &PathOptions::default()) {
        Err(PathError::Crossing(m)) => assert!(m.contains("opposite certified signs"), "{m}"),
        other => panic!("expected opposite signs, got {other:?}"),
    }
}

/// The certificate against a slower obvious method: dense f64 sampling of det A along every
/// segment has the claimed sign everywhere, and the joint-space image is a closed loop through the
/// Table 1 joint position at each named waypoint.
#[test]
fn certified_path_agrees_with_dense_sampling_and_closes_in_joint_space() {
    let v = load("path_om1.json");
    let sys = dkp_system(&Design::unit(), Om::One);
    let det = DetA::new(&sys);
    let pts: Vec<[f64; 3]> = v["waypoints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| std::array::from_fn(|k| w["point"][k].as_str().unwrap().parse::<rug::Rational>().unwrap().to_f64()))
        .collect();
    for k in 0..pts.len() - 1 {
        for i in 0..=2000 {
            let p = segment_point(&pts[k], &pts[k + 1], i as f64 / 2000.0);
            assert!(det.value_f64(&p).unwrap() > 0.0, "segment {k} sample {i}");
        }
    }
    let rho_star = [3.9, 3.24, 3.24];
    for (w, p) in v["waypoints"].as_array().unwrap().iter().zip(&pts) {
        if w["solution_box"].is_null() {
            continue;
        }
        let r = inverse_kinematics(&Design::unit(), Om::One, &lift_f64(Om::One, p).unwrap());
        for i in 0..3 {
            assert!((r[i] - rho_star[i]).abs() < 1e-9, "{}: rho = {r:?}", w["label"]);
        }
    }
    assert_eq!(pts.first(), pts.last());
}

#[test]
fn named_poses_match_table1() {
    use rps3::workspace::named::{resolve, TABLE1};
    let fixture: Value = serde_json::from_str(include_str!("../fixtures/table1.json")).unwrap();
    for p in TABLE1.iter() {
        let key = if p.om == Om::One { "om1" } else { "om2" };
        let printed: Vec<f64> = fixture[key]["poses"][p.name].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert_eq!(printed, p.unknowns.to_vec(), "{}: code table differs from the fixture", p.name);
        let n = resolve(&Design::unit(), p.om, p.name).unwrap();
        // Printed to two decimals (P6's 0.586 to three); P4 is 0.0065 off in one coordinate, a
        // little more than rounding explains, still unambiguous (the next pose is far away).
        assert!(n.distance_to_printed < 0.01, "{}: {} from the printed values", p.name, n.distance_to_printed);
    }
}

/// Every path certificate in certs/ (trajectories and separation walls) is accepted by the
/// checker `rps3 verify` uses.
#[test]
fn every_stored_path_certificate_is_accepted() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        if name.starts_with("path_") && name.ends_with(".json") {
            rps3::verify::verify_file(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
            n += 1;
        }
    }
    assert!(n >= 3, "expected the two loops and the P1 | P4 wall, found {n}");
}
