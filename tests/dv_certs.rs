//! certs/dv_om*.json hold the DV that rps3 computes now, and it equals the msolve reference.
use rps3::elim::dv::{discriminant_variety, U_NAMES};
use rps3::poly::parse_poly;
use rps3::robot::Om;

#[test]
fn stored_dv_certificates_match_a_fresh_computation() {
    for om in Om::ALL {
        let path = format!("{}/certs/dv_om{}.json", env!("CARGO_MANIFEST_DIR"), om.number());
        let cert: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let stored = parse_poly(cert["poly"].as_str().unwrap(), &U_NAMES).unwrap();
        let dv = discriminant_variety(om).unwrap();
        assert_eq!(stored, dv.poly);
        assert_eq!(cert["checks"]["ok"], serde_json::Value::Bool(true));
        assert_eq!(cert["factors"].as_array().unwrap().len(), dv.factors.len());
    }
}
