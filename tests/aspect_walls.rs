//! OM1's aspect walls (`rps3/aspects/walls/1`): at least 10 aspects in the paper's chart and at
//! least 4 components in the pose space. Tests: the committed certificate is the producer's and
//! verifies; tampering is refused; its ten witnesses (five and their mirror images) lie in ten
//! different classes of the independent chart certificate certs/aspects_om1_chart.json (an
//! upper bound of 10, proven by another method), so the count in the chart is exactly 10.

use rps3::robot::{Design, Om};
use rps3::verify::aspects::*;
use rps3::verify::{verify_value, VerifyError};
use serde_json::Value;

fn repo(p: &str) -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn committed() -> Value {
    serde_json::from_str(&std::fs::read_to_string(repo("certs/aspect_walls_om1.json")).unwrap()).unwrap()
}

#[test]
fn committed_certificate_is_the_producers_and_verifies() {
    let v = committed();
    assert_eq!(v, rps3::workspace::aspect_walls::om1_aspect_walls_certificate().unwrap(), "certs/aspect_walls_om1.json is stale: rps3 aspects --om 1 --walls certs/aspect_walls_om1.json");
    let text = verify_value(&v).unwrap();
    assert!(text.contains("at least 10 connected components in the paper's chart"), "{text}");
    assert!(text.contains("at least 4 in the pose space"), "{text}");
}

fn rejected(f: impl FnOnce(&mut Value)) -> VerifyError {
    let mut v = committed();
    f(&mut v);
    verify_value(&v).expect_err("tampered aspect wall certificate accepted")
}

#[test]
fn tampered_certificates_are_refused() {
    // A larger claim.
    assert!(matches!(rejected(|v| v["claim"]["chart_at_least"] = 11.into()), VerifyError::Invalid(_)));
    assert!(matches!(rejected(|v| v["claim"]["pose_at_least"] = 5.into()), VerifyError::Invalid(_)));
    // A sector witness moved to the other side of z = 0 (no longer in W).
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][0][0] = "1/2".into()), VerifyError::Invalid(_)));
    // Two witnesses in one sector.
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][2] = v["witnesses"]["sectors"][1].clone()), VerifyError::Invalid(_)));
    // A sector witness inside the blob wall, one of det A < 0, one outside the chart.
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][0] = serde_json::json!(["-1/2", "1/10", "0"])), VerifyError::Invalid(_)));
    assert!(matches!(rejected(|v| v["witnesses"]["outside"] = serde_json::json!(["-1", "2", "0"])), VerifyError::Invalid(_)));
    assert!(matches!(rejected(|v| v["witnesses"]["outside"] = serde_json::json!(["1", "3", "0"])), VerifyError::Invalid(_)));
    // The inside witness outside the blob.
    assert!(matches!(rejected(|v| v["witnesses"]["inside"] = serde_json::json!(["-1/2", "3/2", "0"])), VerifyError::Invalid(_)));
    // A knot moved into the blob (D > 0 there): the wall check fails.
    assert!(matches!(rejected(|v| v["wall"]["knots"][6][1] = "1/2".into()), VerifyError::Invalid(_)));
    // A wall whose sigma decreases (the ray argument needs it monotone), or that ends too far
    // in (w_tail above 1/sqrt2, where alpha < 0).
    assert!(rejected(|v| v["wall"]["knots"][13][1] = "1".into()).to_string().contains("sigma"));
    // Another mode, another design, unknown fields, another schema.
    assert!(matches!(rejected(|v| v["om"] = 2.into()), VerifyError::Malformed(_)));
    assert!(rejected(|v| v["h"] = "2".into()).to_string().contains("invalid"));
    assert!(matches!(rejected(|v| v["extra"] = 1.into()), VerifyError::Malformed(_)));
    assert!(matches!(rejected(|v| v["schema"] = "rps3/aspects/walls/0".into()), VerifyError::Malformed(_)));
}

/// The ten witnesses fall in ten different classes of the independent chart certificate (its
/// classes are at most 10 components; the walls prove at least 10), with the signs claimed.
#[test]
fn witnesses_lie_in_ten_classes_of_the_chart_certificate() {
    let cv: Value = serde_json::from_str(&std::fs::read_to_string(repo("certs/aspects_om1_chart.json")).unwrap()).unwrap();
    let (_, rep) = verify_cube_report(&cv).unwrap();
    assert_eq!(rep.classes.len(), 10);
    let cp = CubePolys::new(&Design::unit(), Om::One).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(cv["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    let w = committed()["witnesses"].clone();
    let mut pts = vec![w["outside"].clone(), w["inside"].clone()];
    pts.extend(w["sectors"].as_array().unwrap().iter().cloned());
    let f = |x: &Value| -> f64 { let r: rug::Rational = x.as_str().unwrap().parse().unwrap(); r.to_f64() };
    let mut classes = std::collections::BTreeSet::new();
    for p in &pts {
        let (zz, a, b) = (f(&p[0]), f(&p[1]), f(&p[2]));
        let m = a * a + b * b;
        let s5 = 5f64.sqrt();
        let (z, q) = (s5 * zz, [2.0 * s5 * a / (5.0 + m), 2.0 * s5 * b / (5.0 + m), (5.0 - m) / (5.0 + m)]);
        let c = cube_class_of(&cp, &trees, &rep, z, q).expect("witness located in a certified class");
        assert_eq!(c.1, 1, "witness {p} has det A > 0");
        let mc = cube_class_of(&cp, &trees, &rep, -z, [-q[0], q[1], q[2]]).expect("mirror located");
        assert_eq!(mc.1, -1, "mirror of {p} has det A < 0");
        classes.insert(c.0);
        classes.insert(mc.0);
    }
    assert_eq!(classes.len(), 10, "the ten witnesses are in ten different classes");
}
