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
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][1][0] = "1/2".into()), VerifyError::Invalid(_)));
    // Two witnesses in one sector.
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][2] = v["witnesses"]["sectors"][1].clone()), VerifyError::Invalid(_)));
    // A sector witness inside the blob wall, one not on the unit sphere, one of det A < 0.
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][1] = serde_json::json!(["-2", "0", "0", "1"])), VerifyError::Invalid(_)));
    assert!(matches!(rejected(|v| v["witnesses"]["sectors"][1][3] = "2/5".into()), VerifyError::Invalid(_)));
    assert!(matches!(rejected(|v| v["witnesses"]["outside"] = serde_json::json!(["2", "-12/13", "0", "5/13"])), VerifyError::Invalid(_)));
    // Outside the chart (q4 < 0).
    assert!(matches!(rejected(|v| v["witnesses"]["outside"] = serde_json::json!(["-2", "12/13", "0", "-5/13"])), VerifyError::Invalid(_)));
    // The inside witness outside the blob.
    assert!(matches!(rejected(|v| v["witnesses"]["inside"] = serde_json::json!(["-1", "12/13", "0", "5/13"])), VerifyError::Invalid(_)));
    // The pose join: not from the strip witness, ending in the chart, or along a chord where
    // det A changes sign (to the mirror of `outside` itself, det A < 0), or through q = 0.
    assert!(rejected(|v| v["pose_join"]["points"][0] = v["witnesses"]["sectors"][1].clone()).to_string().contains("pose_join"));
    assert!(rejected(|v| v["pose_join"]["points"][1] = serde_json::json!(["-2", "-12/13", "0", "5/13"])).to_string().contains("pose_join"));
    assert!(rejected(|v| v["pose_join"]["points"][1] = serde_json::json!(["-2", "-12/13", "0", "-5/13"])).to_string().contains("pose_join"));
    assert!(rejected(|v| v["pose_join"]["points"][1] = serde_json::json!(["-1", "-12/13", "0", "-5/13"])).to_string().contains("pose_join"));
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
        let (z, q) = (f(&p[0]), [f(&p[1]), f(&p[2]), f(&p[3])]);
        let c = cube_class_of(&cp, &trees, &rep, z, q).expect("witness located in a certified class");
        assert_eq!(c.1, 1, "witness {p} has det A > 0");
        let mc = cube_class_of(&cp, &trees, &rep, -z, [-q[0], q[1], q[2]]).expect("mirror located");
        assert_eq!(mc.1, -1, "mirror of {p} has det A < 0");
        classes.insert(c.0);
        classes.insert(mc.0);
    }
    assert_eq!(classes.len(), 10, "the ten witnesses are in ten different classes");
}

/// The pose join crosses the chart boundary: det A along it (f64, the sphere point of each chord
/// point) stays positive, and q4 changes sign on it; its end is the antipode of the mirror image
/// of `outside` (so in the pose space the strip of sector 0 and that mirror image are joined).
#[test]
fn pose_join_crosses_the_chart_boundary_with_det_a_positive() {
    let v = committed();
    let f = |x: &Value| -> f64 { let r: rug::Rational = x.as_str().unwrap().parse().unwrap(); r.to_f64() };
    let pts: Vec<[f64; 4]> = v["pose_join"]["points"].as_array().unwrap().iter().map(|p| [f(&p[0]), f(&p[1]), f(&p[2]), f(&p[3])]).collect();
    let d = rps3::robot::dkp_system(&Design::unit(), Om::One).jac_det;
    let mut q4_signs = std::collections::BTreeSet::new();
    for w in pts.windows(2) {
        for i in 0..=200 {
            let t = i as f64 / 200.0;
            let p: Vec<f64> = (0..4).map(|k| w[0][k] + t * (w[1][k] - w[0][k])).collect();
            let n = (p[1] * p[1] + p[2] * p[2] + p[3] * p[3]).sqrt();
            let x = [p[0], p[1] / n, p[2] / n, p[3] / n];
            let val = rps3::robot::algebra::eval_f64(&d, &x);
            assert!(val > 0.0, "det A = {val} at {x:?}");
            q4_signs.insert((x[3] > 0.0) as u8);
        }
    }
    assert_eq!(q4_signs.len(), 2, "the join crosses q4 = 0");
    let out: Vec<f64> = (0..4).map(|k| f(&v["witnesses"]["outside"][k])).collect();
    let end = pts[pts.len() - 1];
    assert_eq!(end, [-out[0], out[1], out[2], -out[3]], "ends at -mirror(outside)");
}

/// `rps3 aspects --om N --space chart|pose --json`: the proven count of each space as
/// proof.at_least / at_most / exactly, from the committed certificates.
#[test]
fn cli_reports_exact_counts_in_the_chart_and_in_the_pose_space() {
    for (om, cert, chart, pose) in [("1", "certs/aspects_om1_chart.json", 10, 4), ("2", "certs/aspects_om2_chart.json", 4, 4)] {
        for (space, want) in [("chart", chart), ("pose", pose)] {
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
                .args(["aspects", "--om", om, "--nz", "8", "--nq", "4", "--depth", "1", "--json", "--space", space, "--upper-bound"])
                .arg(repo(cert))
                .output()
                .unwrap();
            assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
            let v: Value = serde_json::from_slice(&out.stdout).unwrap();
            let p = &v["proof"];
            assert_eq!(p["space"], space);
            assert_eq!((p["at_least"].as_u64(), p["at_most"].as_u64(), p["exactly"].as_u64()), (Some(want), Some(want), Some(want)), "OM{om} {space}: {p}");
            assert_eq!(p[space]["exactly"].as_u64(), Some(want));
        }
    }
    // Without the upper bound: OM1's lower bounds, exactly null.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["aspects", "--om", "1", "--nz", "8", "--nq", "4", "--depth", "1", "--json", "--space", "pose"]).output().unwrap();
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((v["proof"]["at_least"].as_u64(), v["proof"]["exactly"].is_null(), v["proof"]["chart"]["at_least"].as_u64()), (Some(4), true, Some(10)));
    // A bad space is a usage error.
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["aspects", "--om", "1", "--space", "both"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

/// The figure's locator (rps3 aspects --plot-classes): at random chart points the class's sign is
/// the sign of det A there, and P1, P2, P3 share a class that P4 does not hold.
#[test]
fn class_locator_agrees_with_det_a_and_the_named_poses() {
    use rps3::report::aspect_classes_plot::{class_names, ClassLocator};
    let cv: Value = serde_json::from_str(&std::fs::read_to_string(repo("certs/aspects_om1_chart.json")).unwrap()).unwrap();
    let loc = ClassLocator::new(&cv, Om::One).unwrap();
    let d = rps3::robot::dkp_system(&Design::unit(), Om::One).jac_det;
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut located, mut checked) = (0, 0);
    for _ in 0..2000 {
        let (z, q2, q3) = (-6.0 + 12.0 * next(), -1.0 + 2.0 * next(), -1.0 + 2.0 * next());
        let r2 = q2 * q2 + q3 * q3;
        if r2 >= 1.0 {
            continue;
        }
        if let Some((_, sign)) = loc.class_at(z, q2, q3) {
            located += 1;
            let v = rps3::robot::algebra::eval_f64(&d, &[z, q2, q3, (1.0 - r2).sqrt()]);
            if v.abs() > 1e-6 {
                assert_eq!(v.signum() as i8, sign, "at z = {z}, q = ({q2}, {q3})");
                checked += 1;
            }
        }
    }
    assert!(located > 800 && checked > 800, "{located} located, {checked} checked");
    let named: Vec<(String, f64, f64, f64)> = ["P1", "P2", "P3", "P4"]
        .iter()
        .map(|n| {
            let p = rps3::workspace::named::resolve(&Design::unit(), Om::One, n).unwrap().proj();
            (n.to_string(), p[0], p[1], p[2])
        })
        .collect();
    let cls: Vec<usize> = named.iter().map(|m| loc.class_at(m.1, m.2, m.3).expect("named pose located").0).collect();
    assert!(cls[0] == cls[1] && cls[1] == cls[2] && cls[3] != cls[0]);
    let names = class_names(&loc, &named);
    assert_eq!(names[cls[0]], "P1");
    assert_eq!(names[cls[3]], "P4");
}
