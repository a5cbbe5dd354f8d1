//! The DV of designs other than g = h = 1 (issue 16), with what holds today:
//! - integer multiples of the unit design and OM1 with integer h: computed, proven by the
//!   membership proof and accepted by the independent checker, which rebuilds the model of that
//!   design; for (2, 2) the DV is exactly the unit DV rescaled (u -> u / 4), the scaling law;
//! - designs with a non-integer g or h (e.g. h = 1/2): proven through the integer multiple
//!   (the proof takes integer coefficients) and carried back by the scaling law;
//! - OM2 at h/g = 2: not computed; `rps3 dv` says undecided (exit 3) and writes nothing.

use rps3::elim::dv::{cert::dv_certificate, discriminant_variety_for, proof::check_dv_for};
use rps3::poly::MPoly;
use rps3::robot::{Design, Om};
use rps3::verify::verify_value;
use rug::Rational;

fn design(g: i64, h: i64) -> Design {
    Design::new(Rational::from(g), Rational::from(h)).unwrap()
}

/// The DV of `d` with its certificate, checked by `rps3 verify`'s checker: its summary.
fn proven_dv(d: &Design, om: Om) -> (MPoly, String) {
    let dv = discriminant_variety_for(d, om).expect("DV computed");
    let rep = check_dv_for(d, &dv);
    assert!(rep.ok, "{om:?} {d:?}: {:?}", rep.failures);
    let cert = serde_json::to_value(dv_certificate(&dv, d, &rep)).unwrap();
    let summary = verify_value(&cert).unwrap_or_else(|e| panic!("{om:?}: {e}"));
    (dv.poly, summary)
}

/// p and q equal up to a nonzero rational factor.
fn proportional(p: &MPoly, q: &MPoly) -> bool {
    p.primitive_part() == q.primitive_part() || p.primitive_part() == (-q).primitive_part()
}

#[test]
fn the_dv_of_the_doubled_robot_is_the_unit_dv_rescaled_and_proven() {
    for om in [Om::One, Om::Two] {
        let (unit, _) = proven_dv(&Design::unit(), om);
        let (doubled, summary) = proven_dv(&design(2, 2), om);
        assert!(summary.contains("g = 2, h = 2"), "{summary}");
        // rho -> 2 rho: u -> 4 u, so DV_2(u) = DV_1(u / 4) up to a constant.
        let quarter = Rational::from((1, 4));
        let images: Vec<MPoly> = (0..3).map(|i| MPoly::var(3, i).scale(&quarter)).collect();
        assert!(proportional(&doubled, &unit.compose(&images)), "{om:?}");
        assert!(!proportional(&doubled, &unit), "{om:?}: the design must matter");
    }
}

#[test]
fn om1_dv_of_a_larger_platform_is_proven_and_differs_from_the_unit_dv() {
    let (unit, _) = proven_dv(&Design::unit(), Om::One);
    let (big, summary) = proven_dv(&design(1, 2), Om::One);
    assert!(summary.contains("OM1") && summary.contains("g = 1, h = 2"), "{summary}");
    assert!(!proportional(&big, &unit));
    // The certificate of h = 2 is not one of the unit design: relabelled, the checker's model
    // of g = h = 1 refuses it.
    let dv = discriminant_variety_for(&design(1, 2), Om::One).unwrap();
    let rep = check_dv_for(&design(1, 2), &dv);
    let mut cert = serde_json::to_value(dv_certificate(&dv, &design(1, 2), &rep)).unwrap();
    cert["h"] = serde_json::json!("1");
    assert!(verify_value(&cert).is_err());
}

#[test]
fn a_design_with_fractions_is_proven_through_its_integer_multiple() {
    // (1, 1/2): the proof takes integer coefficients, so `rps3 dv` proves (2, 1) and carries
    // it back by the scaling law; the printed DV must be the one implicitized directly at
    // (1, 1/2) (two computations, one of them proven), and the certificate verifies.
    let dir = tempfile::tempdir().unwrap();
    for om in [1u8, 2] {
        let file = dir.path().join(format!("dv{om}.json"));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
            .args(["dv", "--om", &om.to_string(), "--g", "1", "--h", "1/2", "-q", "--json", "--cert"])
            .arg(&file)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
        let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(j["proven_through"], serde_json::json!(["2", "1"]));
        let printed = rps3::poly::parse_poly(j["poly"].as_str().unwrap(), &["u1", "u2", "u3"]).unwrap();
        let mode = if om == 1 { Om::One } else { Om::Two };
        let half = Design::new(Rational::from(1), Rational::from((1, 2))).unwrap();
        let direct = discriminant_variety_for(&half, mode).unwrap().poly;
        assert!(proportional(&printed, &direct), "OM{om}");
        let summary = rps3::verify::verify_file(&file).unwrap();
        assert!(summary.contains("g = 2, h = 1"), "{summary}");
    }
}

#[test]
fn an_unproven_dv_is_not_printed() {
    // OM2 at h/g = 2: the implicitization does not find a hypersurface (not understood yet).
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("dv.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["dv", "--om", "2", "--g", "1/2", "--h", "1", "-q", "--cert"])
        .arg(&file)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(err.contains("DV not computed") && err.lines().count() == 1, "{err}");
    assert!(out.stdout.is_empty() && !file.exists());
}

/// The committed msolve elimination (scripts/xcheck/dv_designs_msolve.py) of a design.
fn msolve_reference(file: &str) -> MPoly {
    let text = std::fs::read_to_string(format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let gens: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(gens.len(), 1, "{file}: one generator");
    rps3::poly::parse_poly(gens[0], &["u1", "u2", "u3"]).unwrap()
}

#[test]
fn dvs_of_other_designs_equal_msolves_elimination() {
    // (1, 2): proven directly; (1, 1/2): the DV rps3 prints, proven through (2, 1) (the test
    // above shows the printed DV is this one).
    let (big, _) = proven_dv(&design(1, 2), Om::One);
    assert!(proportional(&big, &msolve_reference("dv_design_1_2_om1_u.txt")));
    let half = Design::new(Rational::from(1), Rational::from((1, 2))).unwrap();
    for (om, file) in [(Om::One, "dv_design_1_1o2_om1_u.txt"), (Om::Two, "dv_design_1_1o2_om2_u.txt")] {
        let ours = discriminant_variety_for(&half, om).unwrap().poly;
        assert!(proportional(&ours, &msolve_reference(file)), "{om:?}");
    }
}
