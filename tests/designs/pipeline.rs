//! The DV-based commands (`slice`, `cad`, `locate`, `cusps`) for designs other than g = h = 1, as
//! a user runs them.
//!
//! Claims tested: a slice of another design verifies and its checker names the design; a design
//! with fractions is proven through its integer multiple, and its slice equals the multiple's
//! slice at the scaled lengths cell for cell (the scaling law through two different computations);
//! a slice whose design, DKP certificates or embedded DV certificate do not belong together is
//! refused; a design whose DV is not computed is undecided (exit 3, one line); a 3D decomposition
//! of another design verifies, and its cells agree with the certified solver of that design at
//! random points.

use rps3::cad::locate::{locate3, Location3};
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output};

fn rps3(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().expect("start rps3")
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn slice_cert(dir: &Path, name: &str, args: &[&str]) -> Value {
    let out = dir.join(name);
    let mut all = vec!["slice", "--quiet", "--out", s(&out)];
    all.extend_from_slice(args);
    let o = rps3(&all);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
}

fn verify_value(v: &Value) -> Result<String, rps3::verify::VerifyError> {
    rps3::verify::verify_value(v)
}

/// (count, number of cells) per region, sorted: the slice's answer independent of numbering.
fn region_counts(v: &Value) -> Vec<(u64, usize)> {
    let mut r: Vec<(u64, usize)> = v["regions"].as_array().unwrap().iter().map(|r| (r["count"].as_u64().unwrap(), r["cells"].as_array().unwrap().len())).collect();
    r.sort_unstable();
    r
}

#[test]
fn a_slice_of_another_design_verifies_and_fractions_follow_the_scaling_law() {
    let t = tempfile::tempdir().unwrap();
    let direct = slice_cert(t.path(), "a.json", &["--om", "1", "--rho1", "3", "--g", "1", "--h", "2"]);
    let summary = verify_value(&direct).expect("the slice of (1, 2) verifies");
    assert!(summary.contains("g = 1, h = 2"), "{summary}");
    assert_eq!(direct["dv_certificate"]["g"], "1");
    // (1/2, 1) is (1, 2) scaled by 1/2: its DV is proven through (1, 2), and its slice rho1 = 3/2
    // in the box scaled by 1/2 is the slice of (1, 2) at rho1 = 3, cell for cell
    let half = slice_cert(t.path(), "b.json", &["--om", "1", "--rho1", "3/2", "--g", "1/2", "--h", "1", "--box", "1/200,3,1/200,3"]);
    let summary = verify_value(&half).expect("the slice of (1/2, 1) verifies");
    assert!(summary.contains("g = 1/2, h = 1"), "{summary}");
    assert_eq!((&half["dv_certificate"]["g"], &half["dv_certificate"]["h"]), (&Value::from("1"), &Value::from("2")), "proven through the integer multiple");
    assert_eq!(half["critical"].as_array().unwrap().len(), direct["critical"].as_array().unwrap().len());
    assert_eq!(half["cells"].as_array().unwrap().len(), direct["cells"].as_array().unwrap().len());
    assert_eq!(region_counts(&half), region_counts(&direct));
    let counts = |v: &Value| v["cells"].as_array().unwrap().iter().map(|c| c["count"].as_u64()).collect::<Vec<_>>();
    assert_eq!(counts(&half), counts(&direct), "the same counts in the same cells");
    // the design matters: the unit robot's slice rho1 = 3 is another decomposition
    let unit = slice_cert(t.path(), "u.json", &["--om", "1", "--rho1", "3"]);
    assert_ne!(region_counts(&unit), region_counts(&direct));
}

#[test]
fn slices_whose_parts_are_of_different_designs_are_refused() {
    let t = tempfile::tempdir().unwrap();
    let good = slice_cert(t.path(), "a.json", &["--om", "1", "--rho1", "3", "--g", "1", "--h", "2"]);
    let refused = |v: &Value, why: &str| match verify_value(v) {
        Err(e) => assert!(e.to_string().contains(why), "refused for another reason: {e}"),
        Ok(s) => panic!("accepted: {s}"),
    };
    // (2, 4) is a multiple of (1, 2): its DV is the rescaled one, whose slice is another curve
    // (and the cells' DKP certificates are of (1, 2))
    let mut v = good.clone();
    v["g"] = "2".into();
    v["h"] = "4".into();
    refused(&v, "slice_poly is not");
    // (1, 3) is not a multiple of the DV certificate's design
    let mut v = good.clone();
    v["h"] = "3".into();
    refused(&v, "DV of another design");
    // a DV certificate relabelled to another design fails its own check
    let mut v = good.clone();
    v["dv_certificate"]["h"] = "3".into();
    assert!(verify_value(&v).is_err(), "a relabelled DV certificate is refused");
}

#[test]
fn a_design_whose_dv_is_not_computed_is_undecided() {
    // OM2 of h/g = 2: the implicitization finds no unique equation (docs/designs.md)
    for cmd in [&["slice", "--om", "2", "--rho1", "3", "--g", "1", "--h", "2"][..], &["cusps", "--om", "2", "--rho1", "3", "--h", "2"], &["cad", "--om", "2", "--h", "2"]] {
        let o = rps3(cmd);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(3), "{cmd:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("nothing is claimed"), "{err}");
    }
    for bad in [&["slice", "--om", "1", "--rho1", "3", "--g", "0"][..], &["cad", "--om", "1", "--h", "nan"], &["cusps", "--om", "1", "--rho1", "3", "--g", "-1"]] {
        let o = rps3(bad);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {err}");
        assert!(err.lines().count() == 1 && !err.contains("panicked"), "{err}");
    }
}

#[test]
fn a_3d_decomposition_of_another_design_verifies_and_agrees_with_the_solver() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("c.json");
    let o = rps3(&["cad", "--om", "2", "--g", "1", "--h", "3", "--box", "2,5/2,1,5,1,5", "--quiet", "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let o = rps3(&["verify", s(&out)]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{text}");
    assert!(text.contains("g = 1, h = 3") && text.contains("0 undecided"), "{text}");
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let design = Design::new(Rational::from(1), Rational::from(3)).unwrap();
    let mut state = 0x9e37_79b9_u64;
    let mut next = |lo: i64, hi: i64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        Rational::from((lo * 997 + (state % ((hi - lo) as u64 * 997 - 1)) as i64 + 1, 997))
    };
    let (mut agreed, mut counts) = (0, std::collections::BTreeSet::new());
    for _ in 0..30 {
        let rho = [Rational::from(2) + next(0, 1) / Rational::from(2), next(1, 5), next(1, 5)];
        let Location3::Cell { count: Some(n), .. } = locate3(&doc, &rho).expect("well formed").location else { continue };
        let r = solve_om(&design, Om::Two, &rho, &SolveOptions::default());
        if r.status == Status::Certified {
            assert_eq!(r.real_solutions / 2, n, "at {rho:?}: the cell says {n}");
            agreed += 1;
            counts.insert(n);
        }
    }
    assert!(agreed >= 25 && counts.len() >= 2, "{agreed} points agreed, counts met {counts:?}");
    // locate refuses to mix designs
    let o = rps3(&["locate", "--om", "2", "--rho", "9/4,3,3", "--decomposition", s(&out), "--h", "2"]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
}
