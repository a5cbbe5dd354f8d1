//! certs/dv_om*.json hold the DV that rps3 computes now, it equals the msolve reference, and the
//! independent checker (`rps3 verify`, src/verify/dv.rs) accepts the stored certificates and
//! rejects tampered ones.
use rps3::elim::dv::{discriminant_variety, U_NAMES};
use rps3::poly::parse_poly;
use rps3::robot::Om;
use rps3::verify::{verify_value, VerifyError};
use serde_json::Value;

fn stored(om: Om) -> Value {
    let path = format!("{}/certs/dv_om{}.json", env!("CARGO_MANIFEST_DIR"), om.number());
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn stored_dv_certificates_match_a_fresh_computation() {
    for om in Om::ALL {
        let cert = stored(om);
        let stored = parse_poly(cert["poly"].as_str().unwrap(), &U_NAMES).unwrap();
        let dv = discriminant_variety(om).unwrap();
        assert_eq!(stored, dv.poly);
        assert_eq!(cert["checks"]["ok"], Value::Bool(true));
        assert_eq!(cert["factors"].as_array().unwrap().len(), dv.factors.len());
        assert_eq!(cert["schema"], "rps3/dv/1");
    }
}

#[test]
fn verifier_accepts_the_stored_dv_certificates() {
    for om in Om::ALL {
        let t = std::time::Instant::now();
        let r = verify_value(&stored(om));
        eprintln!("{om}: {r:?} ({:?})", t.elapsed());
        let msg = r.expect("stored certificate verifies");
        assert!(msg.contains("in (N, D)"), "{msg}");
    }
}

fn expect_invalid(v: &Value, what: &str) {
    match verify_value(v) {
        Err(VerifyError::Invalid(m)) => eprintln!("{what}: rejected: {m}"),
        other => panic!("{what}: tampered certificate not rejected as invalid: {other:?}"),
    }
}

/// Replaces the first occurrence of `from` by `to` in a string field.
fn edit(v: &mut Value, ptr: &str, from: &str, to: &str) {
    let s = v.pointer(ptr).and_then(|x| x.as_str()).unwrap().to_string();
    assert!(s.contains(from), "{ptr} does not contain {from}");
    *v.pointer_mut(ptr).unwrap() = Value::String(s.replacen(from, to, 1));
}

#[test]
fn verifier_rejects_tampered_proofs() {
    let base = stored(Om::Two);
    // 1. one prime fewer: the product no longer exceeds the coefficient bound
    let mut v = base.clone();
    v.pointer_mut("/checks/membership/dominant/primes").unwrap().as_array_mut().unwrap().pop();
    expect_invalid(&v, "dropped prime");
    // 2. a composite "prime" (2^62 - 1 = 3 * 715827883 * 2147483647)
    let mut v = base.clone();
    v.pointer_mut("/checks/membership/dominant/primes").unwrap().as_array_mut().unwrap()[0] = Value::from((1u64 << 62) - 1);
    expect_invalid(&v, "composite prime");
    // 3. a smaller bound or grid degree recorded
    let mut v = base.clone();
    *v.pointer_mut("/checks/membership/dominant/grid_degree").unwrap() = Value::from(3u64);
    expect_invalid(&v, "grid degree");
    let mut v = base.clone();
    *v.pointer_mut("/checks/membership/dominant/bounds/coefficient_bound").unwrap() = Value::String("1".into());
    expect_invalid(&v, "bound");
    // 4. a wrong dominant factor, consistently changed in poly and factors: the grid fails
    let mut v = base.clone();
    let i = v.pointer("/checks/membership/dominant/factor").unwrap().as_u64().unwrap() as usize;
    let f = v["factors"][i].as_str().unwrap().to_string();
    let g = parse_poly(&f, &U_NAMES).unwrap();
    let g2 = &g + &rps3::poly::MPoly::var(3, 0).scale(&rug::Rational::from(2 * (g.degree_in(0).unwrap_or(0) as i64) + 1));
    let g2 = g2.primitive_part();
    v["factors"][i] = Value::String(g2.to_string_with(&U_NAMES));
    let mut prod = rps3::poly::MPoly::one(3);
    for f in v["factors"].as_array().unwrap() {
        prod = &prod * &parse_poly(f.as_str().unwrap(), &U_NAMES).unwrap();
    }
    v["poly"] = Value::String(prod.primitive_part().to_string_with(&U_NAMES));
    // a forger keeps the descriptive counts consistent too (the checker compares them with poly)
    v["terms"] = prod.num_terms().into();
    v["degree"] = prod.degree().unwrap_or(0).into();
    match verify_value(&v) {
        Err(VerifyError::Invalid(m)) => eprintln!("wrong factor: rejected: {m}"),
        other => panic!("wrong factor not rejected: {other:?}"),
    }
    // ... and with every record made consistent by a forger using the producer's own tools
    // (irreducibility witness, bound, primes, surface witness): only the grid can catch it.
    use rps3::elim::dv::membership::{primes_exceeding, remainder_bounds, u_to_abc};
    let (_, w) = rps3::elim::factor::certify_irreducible_witness(&g2).expect("perturbed factor irreducible");
    v["irreducibility_witnesses"][i] = serde_json::to_value(&w).unwrap();
    let sys = rps3::robot::dkp_system(&rps3::robot::Design::unit(), Om::Two);
    let (b, bound) = remainder_bounds(&u_to_abc(&g2).unwrap(), &sys.f, &sys.jac_det).unwrap();
    *v.pointer_mut("/checks/membership/dominant/bounds").unwrap() = serde_json::to_value(&b).unwrap();
    *v.pointer_mut("/checks/membership/dominant/primes").unwrap() = serde_json::to_value(primes_exceeding(&bound)).unwrap();
    match verify_value(&v) {
        Err(VerifyError::Invalid(m)) => {
            eprintln!("forged factor: rejected: {m}");
            assert!(m.contains("does not vanish") || m.contains("grid_degree"), "{m}");
        }
        other => panic!("forged factor not rejected: {other:?}"),
    }
    // 5. poly not the product of the factors
    let mut v = base.clone();
    edit(&mut v, "/poly", "u1", "u2");
    expect_invalid(&v, "poly");
    // 6. a vertical plane covered by the wrong factor, or a wrong surface witness
    let mut v = base.clone();
    let pf = v.pointer("/checks/membership/vertical/planes/0/factor").unwrap().as_u64().unwrap();
    *v.pointer_mut("/checks/membership/vertical/planes/0/factor").unwrap() = Value::from(1 - pf);
    expect_invalid(&v, "plane factor");
    let mut v = base.clone();
    *v.pointer_mut("/checks/membership/surfaces/0/q0/0").unwrap() = Value::String("1/2".into());
    expect_invalid(&v, "surface witness");
    // 7. an irreducibility witness with a reducible specialisation prime (another prime)
    let mut v = base.clone();
    *v.pointer_mut("/irreducibility_witnesses/0/prime").unwrap() = Value::from(4u64);
    expect_invalid(&v, "irreducibility prime");
    // 8. no membership proof
    let mut v = base.clone();
    *v.pointer_mut("/checks/membership").unwrap() = Value::Null;
    expect_invalid(&v, "no proof");
}

#[test]
fn degree_terms_and_failed_checks_must_say_what_is_checked() {
    // A reader may take `degree`, `terms` or `checks.ok` for claims: they must match.
    let base: Value = serde_json::from_str(&std::fs::read_to_string(format!("{}/certs/dv_om2.json", env!("CARGO_MANIFEST_DIR"))).unwrap()).unwrap();
    for (ptr, val) in [("/degree", Value::from(7)), ("/terms", Value::from(1)), ("/checks/ok", Value::Bool(false)), ("/checks/failures", serde_json::json!(["by hand"]))] {
        let mut v = base.clone();
        *v.pointer_mut(ptr).unwrap() = val;
        assert!(matches!(verify_value(&v), Err(VerifyError::Invalid(_))), "{ptr}");
    }
}

