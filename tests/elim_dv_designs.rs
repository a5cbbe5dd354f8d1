//! The DV of designs other than g = h = 1 (issue 16), with what holds today:
//! - integer multiples of the unit design and OM1 with integer h: computed, proven by the
//!   membership proof and accepted by the independent checker, which rebuilds the model of that
//!   design; for (2, 2) the DV is exactly the unit DV rescaled (u -> u / 4), the scaling law;
//! - designs with a non-integer g or h (e.g. h = 1/2): the proof does not hold and `rps3 dv`
//!   says undecided (exit 3) and writes nothing, rather than print an unproven polynomial.

use rps3::elim::{cert::dv_certificate, dv::discriminant_variety_for, proof::check_dv_for};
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
fn an_unproven_dv_is_not_printed() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("dv.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["dv", "--om", "2", "--h", "1/2", "-q", "--cert"])
        .arg(&file)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(err.contains("proof does not hold") && err.lines().count() == 1, "{err}");
    assert!(out.stdout.is_empty() && !file.exists());
}
