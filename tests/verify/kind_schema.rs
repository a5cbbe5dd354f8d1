//! Each kind's checker, called directly, refuses a certificate of its kind whose schema string is
//! mangled (the dispatch of `verify_value` is not the only guard). Regression for the crash the
//! `verify_wall` fuzz target found (tests/data/fuzz/verify_wall_mangled_schema.json: the OM2 wall
//! with "rps3/tpah/separation/1", accepted by `path::verify_separation` before the fix).

use rps3::verify::{self, VerifyError};
use serde_json::Value;

fn committed(name: &str) -> Value {
    let text = std::fs::read_to_string(format!("{}/certs/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn mangled(mut v: Value) -> Value {
    let s = v["schema"].as_str().unwrap().replacen("rps3/", "rps3/x", 1);
    v["schema"] = Value::from(s);
    v
}

#[test]
fn every_kind_checker_refuses_a_mangled_schema() {
    type Checker = fn(&Value) -> Result<String, VerifyError>;
    let cases: [(&str, Checker); 11] = [
        ("dkp_table1_om1_reduced.json", verify::verify_dkp),
        ("dkp_table1_om2.json", verify::verify_dkp),
        ("dv_om2.json", verify::dv::verify),
        ("slice_rho1_3_om2.json", verify::slice::verify),
        ("path_om2.json", verify::path::verify),
        ("path_om2_p5p8.json", verify::path::verify_separation),
        ("path_om1_p1p4.json", verify::path::verify_separation),
        ("aspects_om2_chart.json", verify::aspects::verify),
        ("aspect_walls_om1.json", verify::aspect_walls::verify),
        ("workspace_slice_z3_om2.json", verify::workspace_slice::verify),
        ("cusp_tubes_om2.json", verify::cusp_tubes::verify),
    ];
    for (name, check) in cases {
        let v = mangled(committed(name));
        assert!(check(&v).is_err(), "{name}: the kind's checker accepted a mangled schema");
        assert!(verify::verify_value(&v).is_err(), "{name}");
    }
}

#[test]
fn the_fuzzers_wall_with_a_mangled_schema_is_refused() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/fuzz/verify_wall_mangled_schema.json")).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["schema"], "rps3/tpah/separation/1");
    match verify::path::verify_separation(&v) {
        Err(VerifyError::Malformed(m)) => assert!(m.contains("schema"), "{m}"),
        other => panic!("{other:?}"),
    }
    assert!(verify::verify_value(&v).is_err());
}
