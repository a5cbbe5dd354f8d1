//! The discriminant variety of both operation modes, checked against the independent
//! msolve/Singular elimination in tests/data (written by scripts/xcheck, not by rps3).
use rps3::elim::dv::{discriminant_variety, U_NAMES};
use rps3::poly::{parse_poly, MPoly};
use rps3::robot::Om;

fn reference(om: Om) -> Option<MPoly> {
    let path = format!("{}/tests/data/dv_om{}_u.txt", env!("CARGO_MANIFEST_DIR"), om.number());
    let text = std::fs::read_to_string(path).ok()?;
    Some(parse_poly(text.trim(), &U_NAMES).expect("reference parses").primitive_part())
}

#[test]
fn dv_equals_the_msolve_reference_for_both_modes() {
    for om in Om::ALL {
        let t = std::time::Instant::now();
        let dv = discriminant_variety(om).expect("dv");
        eprintln!(
            "{om}: {:?}, {} terms, degree {:?}, {} factors, primes {} (+{:?}), ansatz {}",
            t.elapsed(),
            dv.poly.num_terms(),
            dv.poly.degree(),
            dv.factors.len(),
            dv.lift.primes,
            dv.vertical_lift.as_ref().map(|l| l.primes),
            dv.lift.ansatz_size
        );
        for w in &dv.irreducibility {
            eprintln!("  {w}");
        }
        let r = reference(om).expect("tests/data/dv_om*_u.txt exists");
        assert_eq!(dv.poly, r, "{om}: DV differs from the msolve reference");
        // the product of the factors is the DV
        let prod = dv.factors.iter().fold(MPoly::one(3), |acc, f| &acc * f);
        assert_eq!(prod.primitive_part(), dv.poly);
    }
}

#[test]
fn dv_degrees_and_factor_structure() {
    let d1 = discriminant_variety(Om::One).unwrap();
    assert_eq!(d1.poly.degree(), Some(12));
    assert_eq!(d1.factors.len(), 1);
    let d2 = discriminant_variety(Om::Two).unwrap();
    assert_eq!(d2.poly.degree(), Some(8));
    assert_eq!(d2.factors.len(), 2);
    // OM2's second factor is the image of the poses shared with OM1 (q1 = q4 = 0).
    assert!(d2.vertical_lift.is_some() && d1.vertical_lift.is_none());
}

#[test]
fn dv_vanishes_exactly_on_algebraic_points_of_the_critical_variety() {
    for om in Om::ALL {
        let dv = discriminant_variety(om).unwrap();
        let t = std::time::Instant::now();
        let rep = rps3::elim::proof::check_dv(&dv);
        eprintln!("{om}: proof checks {:?}: {:?}", t.elapsed(), rep);
        assert!(rep.ok, "{:?}", rep.failures);
        assert!(rep.exact_points >= 24);
        if om == Om::Two {
            assert!(rep.modular_points_vertical > 0);
        }
    }
}

#[test]
fn exact_check_rejects_a_wrong_polynomial() {
    // A perturbed DV must fail the exact check: the test can fail.
    let mut dv = discriminant_variety(Om::One).unwrap();
    dv.lift.poly = &dv.lift.poly + &MPoly::one(3);
    let rep = rps3::elim::proof::check_dv(&dv);
    assert!(!rep.ok);
}
