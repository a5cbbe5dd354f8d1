//! The 2D CAD of the slice rho1 = 3 (both OMs): certified counts, regions, agreement with the
//! msolve counts (an independent method) by point location, random points per region re-solved,
//! the slice certificate checked by the independent verifier (and tampered copies refused).
use rps3::cad::doc::{slice_document, summary};
use rps3::cad::locate::{locate, Location};
use rps3::cad::slice::SliceSpec;
use rps3::cad::{slice_with_counts, SliceCad};
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rps3::verify::{verify_value, VerifyError};
use rug::Rational;
use serde_json::{json, Value};
use std::sync::OnceLock;

struct Built {
    cad: SliceCad,
    doc: Value,
}

fn built(om: Om) -> &'static Built {
    static B1: OnceLock<Built> = OnceLock::new();
    static B2: OnceLock<Built> = OnceLock::new();
    let cell = if om == Om::One { &B1 } else { &B2 };
    cell.get_or_init(|| {
        let (cad, dv) = slice_with_counts(&SliceSpec::rho1(om, Rational::from(3)), 3).expect("slice CAD");
        let doc = slice_document(&cad, &dv, &json!([]), true);
        Built { cad, doc }
    })
}

fn q(s: &str) -> Rational {
    rps3::robot::parse_positive_rational(s).unwrap()
}

#[test]
fn every_cell_certified_regions_4_and_8_exist() {
    for om in [Om::One, Om::Two] {
        let b = built(om);
        assert!(b.cad.undecided().is_empty(), "{om:?}: undecided cells {:?}", b.cad.undecided());
        assert!(b.cad.inconsistencies.is_empty(), "{om:?}: {:?}", b.cad.inconsistencies);
        for n in [0usize, 4, 8] {
            assert!(b.cad.regions.iter().any(|r| r.count == n), "{om:?}: no region with {n} poses");
        }
        // counts per OM are 0, 4 or 8 (model.md)
        assert!(b.cad.cells.iter().all(|c| matches!(c.count, Some(0 | 4 | 8))));
        // every cell is in exactly one region
        let mut seen = vec![0usize; b.cad.cells.len()];
        for r in &b.cad.regions {
            for &c in &r.cells {
                seen[c] += 1;
                assert_eq!(b.cad.cells[c].count, Some(r.count));
            }
        }
        assert!(seen.iter().all(|&k| k == 1));
    }
}

#[test]
fn located_msolve_points_have_the_msolve_count() {
    let text = std::fs::read_to_string("tests/data/dkp_msolve_counts.csv").unwrap();
    let mut checked = 0;
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f[0] != "3" {
            continue;
        }
        let rho = [q(f[0]), q(f[1]), q(f[2])];
        for (om, col) in [(Om::One, 3), (Om::Two, 4)] {
            let expect: usize = f[col].parse().unwrap();
            let loc = locate(&built(om).doc, &rho).unwrap();
            match loc.location {
                Location::Cell { count, .. } => assert_eq!(count, Some(expect), "{om:?} at {line}"),
                other => panic!("{om:?}: {line} located at {other:?}"),
            }
            checked += 1;
        }
    }
    assert!(checked >= 40, "only {checked} msolve points with rho1 = 3");
}

#[test]
fn random_points_in_each_region_have_its_count() {
    let design = Design::unit();
    for om in [Om::One, Om::Two] {
        let b = built(om);
        let mut per_region = vec![0usize; b.cad.regions.len()];
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15 ^ om.number() as u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 33) % 5900 + 50 // 50..5949, in 1/1000
        };
        for _ in 0..400 {
            if per_region.iter().all(|&k| k >= 2) {
                break;
            }
            let (r2, r3) = (Rational::from((next() as i64, 1000)), Rational::from((next() as i64, 1000)));
            let rho = [Rational::from(3), r2, r3];
            let Location::Cell { region: Some(r), count: Some(n), .. } = locate(&b.doc, &rho).unwrap().location else { continue };
            if per_region[r] >= 2 {
                continue;
            }
            let out = solve_om(&design, om, &rho, &SolveOptions::default());
            if out.status != Status::Certified {
                continue; // near the DV: the solver may not decide, which is not a disagreement
            }
            assert_eq!(out.real_solutions / 2, n, "{om:?} at {:?}", rho.iter().map(|x| x.to_string()).collect::<Vec<_>>());
            per_region[r] += 1;
        }
        assert!(per_region.iter().all(|&k| k >= 1), "{om:?}: a region got no random point: {per_region:?}");
    }
}

#[test]
fn slice_certificate_verifies_and_tampering_is_caught() {
    let b = built(Om::Two);
    let ok = verify_value(&b.doc).expect("valid slice certificate");
    assert!(ok.contains("OM2"), "{ok}");
    // a wrong count
    let mut bad = b.doc.clone();
    let n = bad["cells"][0]["count"].as_u64().unwrap();
    bad["cells"][0]["count"] = json!(if n == 0 { 4 } else { 0 });
    assert!(matches!(verify_value(&bad), Err(VerifyError::Invalid(_))));
    // a critical value dropped
    let mut bad = b.doc.clone();
    bad["critical"].as_array_mut().unwrap().pop();
    assert!(matches!(verify_value(&bad), Err(VerifyError::Invalid(_))));
    // a sample moved out of its cell: put cell 0's sample at the top cell's sample of column 0
    let mut bad = b.doc.clone();
    let top = bad["columns"][0]["cells"].as_array().unwrap().last().unwrap().as_u64().unwrap() as usize;
    let bottom = bad["columns"][0]["cells"][0].as_u64().unwrap() as usize;
    if top != bottom {
        bad["cells"][bottom]["sample"] = bad["cells"][top]["sample"].clone();
        assert!(matches!(verify_value(&bad), Err(VerifyError::Invalid(_))));
    }
    // a path adjacency whose segment is moved onto another height must not pass unchecked
    let mut bad = b.doc.clone();
    if let Some(k) = bad["adjacencies"].as_array().unwrap().iter().position(|a| a["kind"] == "path") {
        let cells = bad["adjacencies"][k]["cells"].clone();
        bad["adjacencies"][k]["cells"] = json!([cells[0], cells[0]]);
        assert!(matches!(verify_value(&bad), Err(VerifyError::Invalid(_))));
    }
}

#[test]
fn region_summary_snapshot() {
    let s: Vec<Value> = [Om::One, Om::Two].iter().map(|&om| summary(&built(om).cad)).collect();
    insta::assert_json_snapshot!("slice_rho1_3_summary", s);
}
