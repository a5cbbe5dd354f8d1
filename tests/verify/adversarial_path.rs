//! Hand-made path (`rps3/path/1`) and separation (`rps3/path/separation/1`) certificates that
//! are structurally valid but claim something false or unproven: each is refused, for its
//! reason. The names P1..P8 are proven by the checker (verify::named_poses), never read; the
//! summaries state the design; the limits of verify::path are named in the refusals.

use rps3::verify::named_poses::{table1_solution_boxes, TABLE1};
use rps3::verify::path::{MAX_DEPTH, MAX_KNOTS, MAX_PIECES_PER_SEGMENT, MAX_WALL_BITS, MAX_WAYPOINTS, MAX_WORK};
use rps3::verify::{verify_file, verify_value, VerifyError};
use rug::Rational;
use serde_json::{json, Value};

fn load(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(name);
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn changed(name: &str, f: impl FnOnce(&mut Value)) -> Value {
    let mut v = load(name);
    f(&mut v);
    v
}

/// The refusal of `v`, which must be Invalid (a failed check) with `needle` in its message.
fn invalid(v: &Value, needle: &str) {
    match verify_value(v) {
        Err(VerifyError::Invalid(m)) => assert!(m.contains(needle), "expected {needle:?} in: {m}"),
        other => panic!("expected an Invalid refusal mentioning {needle:?}, got {other:?}"),
    }
}

/// The refusal of `v`, which must be Malformed (exit 2) with `needle` in its message.
fn malformed(v: &Value, needle: &str) {
    match verify_value(v) {
        Err(VerifyError::Malformed(m)) => assert!(m.contains(needle), "expected {needle:?} in: {m}"),
        other => panic!("expected a Malformed refusal mentioning {needle:?}, got {other:?}"),
    }
}

fn rename_waypoints(v: &mut Value, from: &str, to: &str) {
    for w in v["waypoints"].as_array_mut().unwrap() {
        if w["label"] == from {
            w["label"] = to.into();
        }
    }
}

#[test]
fn committed_certificates_state_design_and_proven_names() {
    for (file, needles) in [
        ("path_om1.json", vec!["path OM1 (g = 1, h = 1)", "Table 1's P1, P2, P3 (checked)", "rho = (39/10, 81/25, 81/25)"]),
        ("path_om2.json", vec!["path OM2 (g = 1, h = 1)", "Table 1's P5, P6, P7 (checked)"]),
        ("path_om1_p1p4.json", vec!["separation OM1 (g = 1, h = 1)", "from P4 to P1 meets det A = 0"]),
        ("path_om2_p5p8.json", vec!["separation OM2 (g = 1, h = 1)", "from P8 to P5 meets det A = 0"]),
    ] {
        let s = verify_value(&load(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        for n in needles {
            assert!(s.contains(n), "{file}: {n:?} not in {s}");
        }
    }
}

#[test]
fn relabelled_separations_are_refused() {
    // P4 -> P2 on OM1: P2 is joined to P1 (certs/path_om1.json), so the claim would be false.
    invalid(&changed("path_om1_p1p4.json", |v| v["inside"]["label"] = "P2".into()), "label P2");
    invalid(&changed("path_om1_p1p4.json", |v| v["outside"]["label"] = "P3".into()), "label P3");
    // P8 -> P6 on OM2 (P6 is joined to P5 by certs/path_om2.json).
    invalid(&changed("path_om2_p5p8.json", |v| v["inside"]["label"] = "P6".into()), "label P6");
    // The labels swapped, boxes kept.
    invalid(
        &changed("path_om1_p1p4.json", |v| {
            v["inside"]["label"] = "P1".into();
            v["outside"]["label"] = "P4".into();
        }),
        "label P1",
    );
    // A pose of the other mode.
    invalid(&changed("path_om2_p5p8.json", |v| v["inside"]["label"] = "P4".into()), "a Table 1 pose of OM1");
}

#[test]
fn relabelled_path_waypoints_are_refused() {
    invalid(&changed("path_om1.json", |v| rename_waypoints(v, "P2", "P4")), "label P4");
    invalid(&changed("path_om2.json", |v| rename_waypoints(v, "P6", "P8")), "label P8");
    // A name on a waypoint without a box proves nothing.
    invalid(&changed("path_om1.json", |v| v["waypoints"][1]["label"] = "P3".into()), "no solution box");
}

#[test]
fn labels_that_read_as_pose_names_must_be_table1_names() {
    for bad in ["P9", "p1", "P1'", "table P2", "P0"] {
        malformed(&changed("path_om1_p1p4.json", |v| v["inside"]["label"] = bad.into()), "reads as a pose name");
    }
    malformed(&changed("path_om1.json", |v| v["waypoints"][0]["label"] = "x".repeat(41).into()), "MAX_LABEL_CHARS");
    // Descriptive labels are accepted and never printed as names.
    let s = verify_value(&changed("path_om2_p5p8.json", |v| v["inside"]["label"] = "lower blob".into())).unwrap();
    assert!(s.contains("from the DKP solution in the inside box to P5"), "{s}");
    assert!(!s.contains("lower blob"), "{s}");
    let s = verify_value(&changed("path_om1.json", |v| rename_waypoints(v, "P3", "third"))).unwrap();
    assert!(s.contains("Table 1's P1, P2 (checked)") && !s.contains("third"), "{s}");
}

#[test]
fn moved_walls_are_refused() {
    // OM1: a knot pulled into the blob of P4 (D > 0 on part of that circle).
    invalid(&changed("path_om1_p1p4.json", |v| v["wall"]["knots"][6][1] = "3/5".into()), "wall");
    // OM1: a knot moved along Z (the wall is no longer the line through the conical point).
    invalid(&changed("path_om1_p1p4.json", |v| v["wall"]["knots"][9][0] = "-33/18".into()), "wall");
    // OM2: sigma at t = 0 raised to 2, or at t = 1 to 1/2: D > 0 on the graph.
    invalid(&changed("path_om2_p5p8.json", |v| v["wall"]["knots"][0][1] = "2".into()), "wall");
    invalid(&changed("path_om2_p5p8.json", |v| v["wall"]["knots"][1][1] = "1/2".into()), "wall");
    // OM2: the wall lifted off the singular half-circles.
    invalid(&changed("path_om2_p5p8.json", |v| v["wall"]["delta"] = "1/100".into()), "wall");
}

#[test]
fn mislabelled_modes_are_refused() {
    for (file, om) in [("path_om1.json", 2), ("path_om2.json", 1)] {
        let e = verify_value(&changed(file, |v| v["om"] = om.into())).expect_err(file);
        assert!(matches!(e, VerifyError::Invalid(_)), "{file}: {e}");
    }
    // A wall certificate of the other mode: its claim names the mode; without the claim, the
    // wall is not of that mode's kind.
    invalid(&changed("path_om1_p1p4.json", |v| v["om"] = 2.into()), "claim is");
    invalid(&changed("path_om2_p5p8.json", |v| v["om"] = 1.into()), "claim is");
    let unclaimed = |v: &mut Value, om: u8| {
        v.as_object_mut().unwrap().remove("claim");
        v["om"] = om.into();
        v["wall"].as_object_mut().unwrap().remove("coordinates");
    };
    malformed(&changed("path_om1_p1p4.json", |v| unclaimed(v, 2)), "wall (OM2: a graph)");
    malformed(&changed("path_om2_p5p8.json", |v| unclaimed(v, 1)), "wall (OM1: a surface of revolution)");
    // The texts a certificate states name the mode too.
    invalid(&changed("path_om1_p1p4.json", |v| v["claim"] = v["claim"].as_str().unwrap().replace("OM1", "OM2").into()), "claim is");
    invalid(&changed("path_om1.json", |v| v["lift"] = "q1 = +sqrt(1 - q2^2 - q3^2)".into()), "lift is");
    invalid(&changed("path_om2_p5p8.json", |v| v["wall"]["coordinates"] = "z = sqrt5 Z".into()), "wall: coordinates is");
    // No wrapping: 257 is not OM1.
    malformed(&changed("path_om1_p1p4.json", |v| v["om"] = 257.into()), "om must be the integer 1 or 2");
    malformed(&changed("path_om1.json", |v| v["om"] = 257.into()), "om must be the integer 1 or 2");
}

#[test]
fn certificates_of_another_design_are_refused_or_state_it() {
    // Named poses are of the paper's design: a changed g or h refuses them.
    for (file, key) in [("path_om1.json", "g"), ("path_om2.json", "h"), ("path_om1_p1p4.json", "h"), ("path_om2_p5p8.json", "g")] {
        let e = verify_value(&changed(file, |v| v[key] = "1000001/1000000".into())).expect_err(file);
        assert!(matches!(e, VerifyError::Invalid(_)), "{file}: {e}");
    }
    // So close to g = 1 that every box still passes its Krawczyk test: the names are refused.
    let g = format!("1{}1/1{}", "0".repeat(29), "0".repeat(30));
    invalid(&changed("path_om1.json", |v| v["g"] = g.clone().into()), "Table 1's poses are of the design g = 1, h = 1");
    invalid(&changed("path_om1_p1p4.json", |v| v["g"] = g.clone().into()), "the singular point is not a critical zero");
    // Without boxes the path still proves det A > 0 along it for the nearby design: the
    // summary says which design.
    let boxless = |v: &mut Value| {
        for w in v["waypoints"].as_array_mut().unwrap() {
            w["solution_box"] = Value::Null;
            w["label"] = "W".into();
        }
        v["rho"] = Value::Null;
        v["claim"]["distinct_solutions"] = 0.into();
    };
    let s = verify_value(&changed("path_om1.json", |v| {
        boxless(v);
        v["h"] = "1000001/1000000".into();
    }))
    .unwrap();
    assert!(s.contains("(g = 1, h = 1000001/1000000)"), "{s}");
    // Far from it, the same segments are refused.
    invalid(
        &changed("path_om1.json", |v| {
            boxless(v);
            v["h"] = "11/10".into();
        }),
        "det A is not proven",
    );
    // The design must be exact positive rationals written as strings.
    malformed(&changed("path_om1.json", |v| v["g"] = 1.into()), "g must be an exact rational");
}

#[test]
fn duplicate_keys_are_refused_through_verify_file() {
    let dir = tempfile::tempdir().unwrap();
    for (file, dup) in [("path_om1.json", "\"om\": 1,"), ("path_om1_p1p4.json", "\"max_depth\": 16,")] {
        let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(file)).unwrap();
        assert!(text.contains(dup), "{file}");
        let doubled = text.replacen(dup, &format!("{dup} {}", dup.replace('1', "2")), 1);
        let p = dir.path().join(file);
        std::fs::write(&p, doubled).unwrap();
        match verify_file(&p) {
            Err(VerifyError::Malformed(m)) => assert!(m.contains("duplicate key"), "{file}: {m}"),
            other => panic!("{file}: {other:?}"),
        }
    }
}

#[test]
fn wall_limits_are_named() {
    malformed(&changed("path_om1_p1p4.json", |v| v["wall"]["max_depth"] = (MAX_DEPTH + 1).into()), "MAX_DEPTH");
    malformed(&changed("path_om2_p5p8.json", |v| v["wall"]["max_depth"] = (MAX_DEPTH + 1).into()), "MAX_DEPTH");
    let many: Vec<Value> = (0..=MAX_KNOTS).map(|k| json!([format!("{k}/{MAX_KNOTS}"), "1/2"])).collect();
    malformed(&changed("path_om2_p5p8.json", |v| v["wall"]["knots"] = many.into()), "MAX_KNOTS");
    // A number of more than MAX_WALL_BITS bits (well within the 400-digit limit of every kind).
    let digits = (MAX_WALL_BITS / 3) as usize;
    let wide = format!("1/1{}1", "0".repeat(digits));
    malformed(&changed("path_om2_p5p8.json", |v| v["wall"]["delta"] = wide.clone().into()), "MAX_WALL_BITS");
    malformed(&changed("path_om1_p1p4.json", |v| v["wall"]["apex"]["mu"] = wide.into()), "MAX_WALL_BITS");
}

/// A straight path along the first segment of certs/path_om1.json (det A > 0 there), cut into
/// `n` waypoints with `pieces` equal pieces per segment.
fn fine_path(n: usize, pieces: usize) -> Value {
    let v = load("path_om1.json");
    let p = |k: usize| -> Vec<Rational> { (0..3).map(|i| v["waypoints"][k]["point"][i].as_str().unwrap().parse().unwrap()).collect() };
    let (a, b) = (p(0), p(1));
    let waypoints: Vec<Value> = (0..n)
        .map(|k| {
            let t = Rational::from((k as u64, 4 * (n as u64 - 1)));
            let pt: Vec<String> = (0..3).map(|i| Rational::from(&a[i] + Rational::from(&t * Rational::from(&b[i] - &a[i]))).to_string()).collect();
            json!({"label": format!("W{k}"), "point": pt, "solution_box": null})
        })
        .collect();
    let breaks: Vec<String> = (0..=pieces).map(|i| Rational::from((i as u64, pieces as u64)).to_string()).collect();
    let segments: Vec<Value> = (0..n - 1).map(|k| json!({"from": k, "to": k + 1, "breaks": breaks, "signs": vec![1; pieces]})).collect();
    json!({
        "schema": "rps3/path/1", "g": "1", "h": "1", "om": 1, "coordinates": ["z", "q2", "q3"],
        "lift": "q4 = +sqrt(1 - q2^2 - q3^2)", "rho": null, "waypoints": waypoints, "segments": segments,
        "claim": {"det_a_sign": 1, "closed": false, "distinct_solutions": 0}
    })
}

#[test]
fn path_limits_are_named() {
    // Within the limits the fine path is a valid proof.
    let s = verify_value(&fine_path(3, 50)).unwrap();
    assert!(s.contains("3 waypoints, 2 segments, 100 pieces"), "{s}");
    malformed(&fine_path(MAX_WAYPOINTS + 1, 1), "MAX_WAYPOINTS");
    malformed(&fine_path(2, MAX_PIECES_PER_SEGMENT + 1), "MAX_PIECES_PER_SEGMENT");
    // Every count within its limit, but more pieces in all than the work budget (MAX_WAYPOINTS
    // - 1 segments of MAX_PIECES_PER_SEGMENT pieces): refused once the budget is spent.
    assert!(((MAX_WAYPOINTS - 1) * MAX_PIECES_PER_SEGMENT) as u64 > MAX_WORK);
    malformed(&fine_path(MAX_WAYPOINTS, MAX_PIECES_PER_SEGMENT), "MAX_WORK");
}

/// The checker's own Table 1: one tiny proven box per name, each within 1/20 of its printed
/// row and within the paper's rounding except P4's q2 (-0.3565 printed -0.35) and P6's q2
/// (0.5782 printed 0.586, a misprint: P5's is -0.58).
#[test]
fn table1_names_are_proven_solutions_near_their_printed_rows() {
    use rps3::robot::Om;
    let decimal = |s: &str| -> Rational {
        let (neg, body) = s.strip_prefix('-').map_or((false, s), |b| (true, b));
        let (int, frac) = body.split_once('.').unwrap_or((body, ""));
        let r = Rational::from((format!("{int}{frac}").parse::<rug::Integer>().unwrap(), rug::Integer::from(rug::Integer::u_pow_u(10, frac.len() as u32))));
        if neg { -r } else { r }
    };
    for om in [Om::One, Om::Two] {
        let boxes = table1_solution_boxes(om).unwrap();
        assert_eq!(boxes.len(), 4);
        for (name, bx) in boxes {
            let row = TABLE1.iter().find(|r| r.name == name).unwrap();
            assert_eq!(row.om, om);
            for k in 0..4 {
                assert!(bx[k].width() < 1e-20, "{name}: coordinate {k} of width {}", bx[k].width());
                let printed = decimal(row.unknowns[k]);
                let frac = row.unknowns[k].split_once('.').map_or(0, |(_, f)| f.len());
                let half_unit = Rational::from((1, 2 * 10u64.pow(frac as u32)));
                let off = Rational::from(&bx[k].mid_rational() - &printed).abs();
                assert!(off < Rational::from((1, 20)), "{name}: coordinate {k} is {off} from the print");
                let misprint = (name == "P4" && k == 1) || (name == "P6" && k == 2);
                assert_eq!(off > half_unit, misprint, "{name}: coordinate {k}: {} printed {}", bx[k].mid_rational().to_f64(), row.unknowns[k]);
            }
        }
    }
}
