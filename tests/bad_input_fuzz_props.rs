//! The fuzz properties of `fuzz/props.rs`, run as proptest cases so they hold in CI without
//! cargo-fuzz (which needs nightly): the checker never panics on any JSON, `parse_poly`
//! round-trips, the number parsers accept only positive values that read back, and the f64
//! interval natural extension holds the exact rational value at points of the box.
//! Every crash found by `fuzz/run.sh` is added below as a named regression case.
use proptest::prelude::*;

#[path = "../fuzz/props.rs"]
mod props;

fn certificate() -> serde_json::Value {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// JSON values with the shapes a certificate has, but random content.
fn json_leaf() -> impl Strategy<Value = serde_json::Value> {
    prop_oneof![
        Just(serde_json::Value::Null),
        any::<bool>().prop_map(serde_json::Value::from),
        any::<i64>().prop_map(serde_json::Value::from),
        any::<f64>().prop_map(serde_json::Value::from),
        "[-0-9/a-z:,.]{0,12}".prop_map(serde_json::Value::from),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn verify_never_panics_on_bytes(data in proptest::collection::vec(any::<u8>(), 0..400)) {
        props::verify_certificate_bytes(&data);
    }

    #[test]
    fn verify_never_panics_on_a_certificate_prefix(cut in 0usize..214_000, junk in "[\\]\\}\"0-9,]{0,4}") {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/certs/dkp_table1_om1.json")).unwrap();
        let cut = cut.min(text.len());
        let mut s = text[..cut].to_string();
        s.push_str(&junk);
        props::verify_certificate_bytes(s.as_bytes());
    }

    #[test]
    fn poly_parse_round_trips(text in "[-+*^()xyz0-9/. ]{0,40}") {
        props::poly_roundtrip(&text);
    }

    #[test]
    fn poly_parse_never_panics_on_any_text(text in "\\PC{0,30}") {
        props::poly_roundtrip(&text);
    }

    #[test]
    fn rho_parsers(text in "[-+0-9./eE, naif]{0,24}") {
        props::rho_parse(&text);
    }

    #[test]
    fn interval_kernel_holds_exact_values(data in proptest::collection::vec(any::<u8>(), 0..80)) {
        props::interval_kernel(&data);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// One header field of the real certificate replaced by a random JSON leaf: no panic.
    #[test]
    fn verify_never_panics_on_a_retyped_header_field(field in 0usize..9, leaf in json_leaf()) {
        let mut v = certificate();
        let key = ["schema", "g", "h", "rho", "om", "unknowns", "domain", "claim", "solutions"][field];
        v[key] = leaf;
        let _ = rps3::verify::verify_value(&v);
    }

    /// One tree token replaced by a random short string: no panic, and never accepted with a
    /// different claim (the claim is untouched, so acceptance is at worst a same-claim proof).
    #[test]
    fn verify_never_panics_on_a_random_tree_token(pos in 0usize..4591, tok in "[sxcnk][0-9]{0,2}(:[-0-9/,]{0,10})?") {
        let mut v = certificate();
        let n = v["tree"].as_array().unwrap().len();
        v["tree"][pos % n] = serde_json::Value::from(tok);
        let _ = rps3::verify::verify_value(&v);
    }
}
