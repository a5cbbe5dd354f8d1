//! Both modes on one map (issue 15, item 8): `rps3 slice --om both` and `rps3 locate --om both`.
//!
//! Claims tested: every cell of the overlay (the slice rho1 = 3 decomposed for both DV curves)
//! carries the pair of counts that the two single-mode decompositions give at its sample (three
//! different decompositions agree); the totals met are 0, 4, 8, 12 and 16, and a 16-pose sample is
//! certified by the solver in both modes; `locate --om both` adds the two verified decompositions'
//! counts and refuses a wrong set of files.

use rps3::cad::locate::{locate, Location};
use rug::Rational;
use serde_json::Value;
use std::process::Command;

fn rps3(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().expect("start rps3")
}

fn json(args: &[&str]) -> Value {
    let o = rps3(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn overlay_cells_carry_the_single_mode_counts() {
    let both = json(&["slice", "--om", "both", "--rho1", "3", "--json", "--quiet"]);
    let modes = [json(&["slice", "--om", "1", "--rho1", "3", "--json", "--quiet"]), json(&["slice", "--om", "2", "--rho1", "3", "--json", "--quiet"])];
    let cells = both["cells"].as_array().unwrap();
    assert!(cells.len() > 200, "{} cells", cells.len());
    let mut totals = std::collections::BTreeSet::new();
    let mut sixteen = None;
    for c in cells {
        let q = |k: usize| c["sample"][k].as_str().unwrap().parse::<Rational>().unwrap();
        let rho = [Rational::from(3), q(0), q(1)];
        for (k, doc) in modes.iter().enumerate() {
            let l = locate(doc, &rho).expect("well formed");
            let Location::Cell { count, .. } = l.location else { panic!("the overlay sample {rho:?} is on a curve of OM{}", k + 1) };
            assert_eq!(count.map(|n| n as u64), c[format!("om{}", k + 1)].as_u64(), "cell {}: OM{}", c["id"], k + 1);
        }
        let total = c["total"].as_u64().unwrap();
        assert_eq!(total, c["om1"].as_u64().unwrap() + c["om2"].as_u64().unwrap());
        totals.insert(total);
        if total == 16 {
            sixteen = Some(rho);
        }
    }
    assert_eq!(totals.into_iter().collect::<Vec<_>>(), vec![0, 4, 8, 12, 16]);
    let rho = sixteen.expect("a 16-pose cell");
    for om in rps3::robot::Om::ALL {
        let r = rps3::solve::solve_om(&rps3::robot::Design::unit(), om, &rho, &Default::default());
        assert!(matches!(r.status, rps3::solve::Status::Certified) && r.real_solutions == 16, "{om} at {rho:?}");
    }
    assert_eq!(both["undecided"].as_array().unwrap().len(), 0);
    assert!(both["claims"].as_str().unwrap().contains("certified"));
}

#[test]
fn locate_both_adds_two_verified_decompositions() {
    let t = tempfile::tempdir().unwrap();
    let f = |k: &str| t.path().join(format!("s{k}.json")).to_string_lossy().into_owned();
    for k in ["1", "2"] {
        assert_eq!(rps3(&["slice", "--om", k, "--rho1", "3", "--quiet", "--out", &f(k)]).status.code(), Some(0));
    }
    let v = json(&["locate", "--om", "both", "--rho", "3,113/50,133/50", "--decomposition", &f("1"), "--decomposition", &f("2"), "--json"]);
    assert_eq!(v["total"], 16, "{v}");
    assert_eq!(v["om1"]["location"]["count"], 8);
    for bad in [vec!["--decomposition", &f("1")], vec!["--decomposition", &f("1"), "--decomposition", &f("1")]] {
        let mut args = vec!["locate", "--om", "both", "--rho", "3,3,3"];
        args.extend(bad);
        let o = rps3(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    let o = rps3(&["slice", "--om", "both", "--rho1", "3", "--out", &f("x")]);
    assert_eq!(o.status.code(), Some(2), "--out is per mode");
}

/// The product's projection taken factor by factor (`decompose_product`: disc(f1 f2) =
/// disc(f1) disc(f2) res(f1, f2)^2) is the projection of the product taken as one polynomial,
/// and gives the same decomposition (the slice rho1 = 5/2, both modes' DV curves).
#[test]
fn the_factored_projection_of_both_curves_is_the_projection_of_their_product() {
    use rps3::cad::dvcache::{dv_poly, slice_poly};
    use rps3::cad::slice::{decompose, decompose_product, SliceSpec};
    use rps3::robot::{Design, Om};
    let r = |s: &str| s.parse::<Rational>().unwrap();
    let rho = r("5/2");
    let curves = [slice_poly(dv_poly(Om::One).unwrap(), 0, &rho), slice_poly(dv_poly(Om::Two).unwrap(), 0, &rho)];
    let spec = SliceSpec { om: Om::One, design: Design::unit(), fixed: 0, rho, bbox: [r("1/100"), r("6"), r("1/100"), r("6")] };
    let whole = decompose(&spec, &(&curves[0] * &curves[1])).unwrap();
    let factored = decompose_product(&spec, &curves).unwrap();
    let (a, b) = (whole.projection.combined.primitive_part(), factored.projection.combined.primitive_part());
    assert!(a == b || a == -b.clone(), "the two projections differ");
    assert!(a.degree().unwrap() > 100, "the product's projection has the cross resultant");
    assert_eq!(whole.critical.len(), factored.critical.len());
    assert_eq!(whole.cells.len(), factored.cells.len());
    assert!(whole.cells.iter().zip(&factored.cells).all(|(x, y)| x.sample == y.sample));
}
