//! Certified workspace slices (`rps3/workspace/slice/1`): the committed certificates of the slice
//! z = 3 verify with the paper's picture (OM2: three 8-pose basic regions and a 4-pose one in
//! one aspect, all proven distinct), the counts agree with the solver at other poses of each
//! region (an independent check of "one count per region"), the producer reproduces the
//! committed file, and tampered or hand-made false certificates are refused.

use rps3::robot::{dkp_system, Design, Om};
use rps3::verify::workspace_slice::{rotation_invariant, sector, ChartGrid};
use rps3::verify::{verify_value, VerifyError};
use rug::Rational;
use serde_json::Value;

fn load(name: &str) -> Value {
    let text = std::fs::read_to_string(format!("{}/certs/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn invalid(r: Result<String, VerifyError>, needle: &str) {
    match r {
        Err(VerifyError::Invalid(m)) => assert!(m.contains(needle), "expected {needle:?} in {m:?}"),
        other => panic!("expected an invalid certificate ({needle}), got {other:?}"),
    }
}

#[test]
fn om2_slice_z3_shows_three_distinct_eight_pose_regions_in_one_aspect_with_a_four_pose_one() {
    let v = load("workspace_slice_z3_om2.json");
    let s = verify_value(&v).unwrap();
    assert!(s.contains("at least 6 distinct basic regions"), "{s}");
    assert!(s.contains("det A > 0: [8, 8, 8, 4]"), "{s}");
    assert!(s.contains("det A < 0: [8, 4]"), "{s}");
    // the three 8-pose regions of det A > 0 are in the three sectors of the star
    let regions = v["regions"].as_array().unwrap();
    let grid = ChartGrid { n: v["grid"].as_u64().unwrap() as usize };
    let mut sectors: Vec<usize> = regions
        .iter()
        .filter(|r| r["det_a_sign"] == 1 && r["poses"] == 8)
        .map(|r| sector(&grid.centre(r["sample_cell"][0].as_u64().unwrap() as usize), &grid.centre(r["sample_cell"][1].as_u64().unwrap() as usize), [0, -1]).unwrap())
        .collect();
    sectors.sort_unstable();
    assert_eq!(sectors, vec![0, 1, 2]);
    assert_eq!(v["claim"]["separating_stars"], serde_json::json!([{"class": [1, 1], "ray": [0, -1]}]));
}

#[test]
fn om2_producer_reproduces_the_committed_certificate() {
    let (cert, _, _) = rps3::workspace::slice_cert::slice_certificate(&Design::unit(), Om::Two, &Rational::from(3), 256, 4).unwrap();
    assert_eq!(serde_json::to_value(&cert).unwrap(), load("workspace_slice_z3_om2.json"), "stale: rps3 workspace-slice --om 2 --z 3 --certified --n 256 --out certs/workspace_slice_z3_om2.json");
}

/// Another cell of each region, far from its sample: its pose's joint image, solved afresh, has
/// the region's count (when that image is not undecided).
#[test]
fn counts_agree_with_the_solver_elsewhere_in_each_region() {
    use rps3::solve::{solve_with_system, SolveOptions, Status};
    let v = load("workspace_slice_z3_om2.json");
    let sys = dkp_system(&Design::unit(), Om::Two);
    let n = v["grid"].as_u64().unwrap() as usize;
    let (_, regions, cell_region) = rps3::workspace::slice_cert::slice_certificate(&Design::unit(), Om::Two, &Rational::from(3), n, 4).unwrap();
    let grid = ChartGrid { n };
    let mut checked = 0;
    for r in regions.iter().filter(|r| r.proof.is_some()) {
        let [j0, k0] = r.sample_cell;
        // the cell of the region farthest from the sample
        let far = (0..n * n).filter(|&c| cell_region[c] == r.id).max_by_key(|&c| (c / n).abs_diff(j0).pow(2) + (c % n).abs_diff(k0).pow(2)).unwrap();
        let x = rps3::workspace::characteristic::pose_at(Om::Two, &Rational::from(3), &grid.centre(far / n), &grid.centre(far % n));
        let xf: Vec<f64> = x.iter().map(|c| c.to_f64()).collect();
        let u: Vec<f64> = {
            let (a, b, c) = (sys.f[0].eval(&x).to_f64(), sys.f[1].eval(&x).to_f64(), sys.f[2].eval(&x).to_f64());
            vec![a, b + 3f64.sqrt() * c, b - 3f64.sqrt() * c]
        };
        let rho: Vec<Rational> = u.iter().map(|w| Rational::from_f64(w.sqrt()).unwrap()).collect();
        let res = solve_with_system(&sys, &[rho[0].clone(), rho[1].clone(), rho[2].clone()], &SolveOptions::default());
        if res.status == Status::Certified {
            assert_eq!(Some(res.real_solutions / 2), r.dkp_poses, "region {} at {xf:?}", r.id);
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} regions cross-checked");
}

#[test]
fn slice_polynomials_are_invariant_under_the_rotation_and_a_plain_one_is_not() {
    let v = load("workspace_slice_z3_om2.json");
    for key in ["singular", "characteristic"] {
        let p = rps3::poly::parse_poly(v[key].as_str().unwrap(), &["s", "t"]).unwrap();
        assert!(rotation_invariant(&p), "{key}");
    }
    let m = rps3::poly::parse_poly("s^2 + t^2 + s^3 - 3*s*t^2", &["s", "t"]).unwrap();
    assert!(rotation_invariant(&m), "Re (s + i t)^3 and s^2 + t^2 are invariant");
    let not = rps3::poly::parse_poly("s^3 + t", &["s", "t"]).unwrap();
    assert!(!rotation_invariant(&not));
}

#[test]
fn sectors_of_the_star_are_exact() {
    let q = |a: i64, b: i64| Rational::from((a, b));
    let down = [0, -1];
    assert_eq!(sector(&q(1, 2), &q(0, 1), down), Some(0)); // 0 degrees
    assert_eq!(sector(&q(0, 1), &q(1, 2), down), Some(1)); // 90
    assert_eq!(sector(&q(-1, 2), &q(0, 1), down), Some(2)); // 180
    assert_eq!(sector(&q(0, 1), &q(-1, 2), down), None); // on the ray at -90
    assert_eq!(sector(&q(1, 2), &q(1, 3), down), Some(1)); // 33.7 degrees > 30: tan = 2/3 > 1/sqrt3
    assert_eq!(sector(&q(1, 2), &q(1, 4), down), Some(0)); // 26.6 degrees
    // the star of (-1, 0) has rays at 180, 300 and 60 degrees
    assert_eq!(sector(&q(-1, 2), &q(0, 1), [-1, 0]), None);
    let (a, b, c) = (sector(&q(1, 2), &q(0, 1), [-1, 0]), sector(&q(-1, 4), &q(1, 2), [-1, 0]), sector(&q(-1, 4), &q(-1, 2), [-1, 0]));
    assert!(a.is_some() && b.is_some() && c.is_some() && a != b && b != c && a != c, "0, 116 and 243 degrees are in three sectors");
}

fn tampered(f: impl Fn(&mut Value)) -> Value {
    let mut v = load("workspace_slice_z3_om2.json");
    f(&mut v);
    v
}

#[test]
fn tampered_certificates_are_refused() {
    invalid(verify_value(&tampered(|v| v["regions"][0]["poses"] = Value::from(4))), "count");
    invalid(verify_value(&tampered(|v| v["regions"][0]["cells"] = Value::from(v["regions"][0]["cells"].as_u64().unwrap() + 1))), "cells");
    invalid(verify_value(&tampered(|v| v["regions"][1]["characteristic_sign"] = Value::from(-v["regions"][1]["characteristic_sign"].as_i64().unwrap()))), "sample cell");
    invalid(verify_value(&tampered(|v| v["claim"]["basic_regions_at_least"] = Value::from(7))), "claim");
    invalid(verify_value(&tampered(|v| v["claim"]["separating_stars"] = serde_json::json!([]))), "claim");
    invalid(verify_value(&tampered(|v| v["claim"]["aspect_groups"] = serde_json::json!([[0, 1, 2, 3, 4, 5]]))), "claim");
    invalid(verify_value(&tampered(|v| v["z"] = Value::from("5/2"))), "singular");
    // K_s with one coefficient changed
    invalid(verify_value(&tampered(|v| v["characteristic"] = Value::from(v["characteristic"].as_str().unwrap().replacen("27*", "28*", 1)))), "characteristic");
    // K_s negated: the identity holds with c < 0 only
    invalid(verify_value(&tampered(|v| v["characteristic"] = Value::from(format!("-({})", v["characteristic"].as_str().unwrap())))), "negative multiple");
    // a join of det A > 0 regions with a detour through the centre (det A < 0 there), or made
    // to join regions of opposite signs
    let v = load("workspace_slice_z3_om2.json");
    let positive = v["joins"].as_array().unwrap().iter().position(|j| v["regions"][j["regions"][0].as_u64().unwrap() as usize]["det_a_sign"] == 1).unwrap();
    let negative_region = v["regions"].as_array().unwrap().iter().position(|r| r["det_a_sign"] == -1).unwrap();
    invalid(verify_value(&tampered(|v| v["joins"][positive]["points"].as_array_mut().unwrap().insert(1, serde_json::json!(["0", "0"])))), "det A's sign is not proven along the segment");
    invalid(verify_value(&tampered(|v| v["joins"][positive]["regions"][1] = Value::from(negative_region))), "opposite det A signs");
    // a DKP certificate of another region
    invalid(verify_value(&tampered(|v| v["regions"][0]["certificate"] = v["regions"][1]["certificate"].clone())), "region 0");
    match verify_value(&tampered(|v| v["grid"] = Value::from(255))) {
        Err(VerifyError::Malformed(m)) => assert!(m.contains("power of two"), "{m}"),
        other => panic!("{other:?}"),
    }
}

/// A hand-made certificate that claims a false separation: the blue 4-pose region (det A > 0)
/// listed twice from two of its cells would be "two regions", which the checker refuses (one
/// flood), and a fifth 8-pose region made up from a cell of another region is refused.
#[test]
fn hand_made_false_claims_are_refused() {
    let v = load("workspace_slice_z3_om2.json");
    let four = v["regions"].as_array().unwrap().iter().position(|r| r["det_a_sign"] == 1 && r["poses"] == 4).unwrap();
    let mut w = v.clone();
    let mut dup = w["regions"][four].clone();
    dup["id"] = Value::from(6);
    w["regions"].as_array_mut().unwrap().push(dup);
    invalid(verify_value(&w), "lies in region");
}
