//! The fuzz properties of `fuzz/props.rs`, run as proptest cases so they hold in CI without
//! cargo-fuzz (which needs nightly): the checker never panics on any JSON, `parse_poly`
//! round-trips, the number parsers accept only positive values that read back, and the f64
//! interval natural extension holds the exact rational value at points of the box.
//! Every crash found by `fuzz/run.sh` is added below as a named regression case.
use proptest::prelude::*;

#[path = "../../fuzz/props.rs"]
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

/// Grammatical polynomial text: signed terms c*x^a*y^b*z^c, sometimes a bracketed power.
fn poly_text() -> impl Strategy<Value = String> {
    let term = (-30i32..30, 1u32..9, 0u32..4, 0u32..4, 0u32..4).prop_map(|(c, d, a, b, e)| {
        let mut t = if d == 1 { format!("{c}") } else { format!("{c}/{d}") };
        for (v, k) in [("x", a), ("y", b), ("z", e)] {
            match k {
                0 => {}
                1 => t.push_str(&format!("*{v}")),
                k => t.push_str(&format!("*{v}^{k}")),
            }
        }
        t
    });
    (proptest::collection::vec(term, 1..5), 0u32..4, any::<bool>()).prop_map(|(ts, k, wrap)| {
        let body = ts.join(" + ").replace("+ -", "- ");
        if wrap && k > 0 {
            format!("({body})^{k} - x*y")
        } else {
            body
        }
    })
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
    fn poly_parse_round_trips_grammatical_text(text in poly_text()) {
        prop_assert!(rps3::poly::parse_poly(&text, &props::POLY_NAMES).is_ok(), "{text:?} does not parse");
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

/// Regression candidate: a 16-byte input must not make the parser do unbounded work. The
/// expansion of (x + y + z + 1)^1000 has C(1003, 3) ~ 1.7e8 terms; `parse_poly` accepts the power
/// (MAX_POWER_OF_SUM = 1000 bounds the exponent, not the size of the result).
/// Defect in `src/poly/parse.rs` (power of a sum): reported to the lead.
#[test]
fn short_power_of_a_sum_is_bounded() {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        // The first input is the one `fuzz/run.sh` found (libFuzzer timeout after 30 s): the power
        // is expanded before the parser reaches the NUL byte that makes the input invalid.
        for text in ["(x+2 - y)^672\0(-(", "(x+y+z+1)^1000"] {
            let r = rps3::poly::parse_poly(text, &props::POLY_NAMES).map(|p| p.num_terms());
            let _ = tx.send((text, r.map_err(|e| e.to_string())));
        }
    });
    for _ in 0..2 {
        match rx.recv_timeout(std::time::Duration::from_secs(10)) {
            Ok((text, r)) => eprintln!("parse_poly({text:?}) answered: {r:?}"),
            Err(_) => panic!("parse_poly still running after 10 s on a text of at most 18 bytes"),
        }
    }
}

/// The same expansion at a size that must work: (x + y + z + 1)^30 has C(33, 3) = 5456 terms.
#[test]
fn power_of_a_sum_has_the_binomial_number_of_terms() {
    let p = rps3::poly::parse_poly("(x+y+z+1)^30", &props::POLY_NAMES).unwrap();
    assert_eq!(p.num_terms(), 5456);
    props::poly_roundtrip("(x+y+z+1)^30");
}
