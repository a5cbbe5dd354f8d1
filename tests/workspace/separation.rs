//! No non-singular path from P1 to P4 (OM1): the wall certificate is accepted, and broken walls
//! are rejected.

use rps3::verify::verify_value;

#[test]
fn separation_certificate_is_accepted() {
    let v = rps3::workspace::separation::om1_p1_p4_certificate().unwrap();
    let t = std::time::Instant::now();
    let r = verify_value(&v);
    eprintln!("{:?} in {:?}", r, t.elapsed());
    r.unwrap();
}

fn load(name: &str) -> serde_json::Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(name);
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn rejected(f: impl FnOnce(&mut serde_json::Value)) -> rps3::verify::VerifyError {
    let mut v = load("path_om1_p1p4.json");
    f(&mut v);
    verify_value(&v).expect_err("tampered separation certificate accepted")
}

#[test]
fn stored_separation_certificate_is_accepted() {
    let s = verify_value(&load("path_om1_p1p4.json")).unwrap();
    assert!(s.contains("from P4 to P1 meets det A = 0"), "{s}");
}

#[test]
fn broken_walls_are_rejected() {
    use rps3::verify::VerifyError::Invalid;
    // A knot pulled into the blob of P4 (sigma 0.6 at Z = -1: D > 0 on part of that circle).
    let e = rejected(|v| v["wall"]["knots"][6][1] = "3/5".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // A knot pushed out into the rim patches (sigma 1.2 at Z = -1).
    let e = rejected(|v| v["wall"]["knots"][6][1] = "6/5".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // The wall no longer through the conical point.
    let e = rejected(|v| v["wall"]["singular_point"]["point"][1] = "101/100".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // Inside and outside swapped.
    let e = rejected(|v| {
        let i = v["inside"].clone();
        v["inside"] = v["outside"].clone();
        v["outside"] = i;
    });
    assert!(matches!(e, Invalid(_)), "{e}");
    // The apex cone too wide (it would leave the band where D < 0).
    let e = rejected(|v| {
        v["wall"]["apex"]["mu"] = "1/5".into();
        v["wall"]["knots"][1][0] = "-1/50".into();
    });
    assert!(matches!(e, Invalid(_)), "{e}");
    // A sector too narrow for the rotation symmetry to cover the circle.
    let e = rejected(|v| v["wall"]["t_max"] = "1/2".into());
    assert!(matches!(e, Invalid(_)), "{e}");
}

/// The scaled stereographic E against the slower obvious method: its sign equals the sign of D
/// (f64, at the lifted point) at sample points of the chart.
#[test]
fn scaled_chart_has_the_sign_of_det_a() {
    use rps3::robot::{dkp_system, Design, Om};
    use rps3::verify::path::{om1_parities_hold, om1_rotation_invariant, om1_scaled_stereographic};
    use rps3::workspace::segment::DetA;
    let sys = dkp_system(&Design::unit(), Om::One);
    assert!(om1_parities_hold(&sys.jac_det));
    assert!(om1_rotation_invariant(&sys.jac_det));
    let e = om1_scaled_stereographic(&sys.jac_det);
    let det = DetA::new(&sys);
    let s5 = 5f64.sqrt();
    let mut agree = 0;
    for i in 0..400 {
        let (zz, a, b) = (-6.0 + 0.031 * i as f64, 1.9 * ((i * 7 % 400) as f64 / 400.0 - 0.5), 1.9 * ((i * 13 % 400) as f64 / 400.0 - 0.5));
        let m = a * a + b * b;
        let p = [s5 * zz, 2.0 * s5 * a / (5.0 + m), 2.0 * s5 * b / (5.0 + m)];
        let dv = det.value_f64(&p).unwrap();
        let ev = rps3::robot::algebra::eval_f64(&e, &[zz, a, b]);
        if dv.abs() > 1e-9 {
            assert_eq!(dv > 0.0, ev > 0.0, "at (Z, A, B) = ({zz}, {a}, {b})");
            agree += 1;
        }
    }
    assert!(agree > 390);
    // The point the wall passes through is a zero of D with zero gradient (a conical point).
    let p = [-16.0 / 9.0 * s5, s5 / 3.0, 0.0];
    assert!(det.value_f64(&p).unwrap().abs() < 1e-12);
}

/// `rps3 aspects --json` carries the walls: at least 10 aspects for OM1 (witnesses P1, P4, the
/// three strips and their mirror images), at least 4 for OM2 (P5, P8 and their mirror images).
#[test]
fn aspects_cli_reports_the_wall() {
    let run = |om: &str| -> serde_json::Value {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
            .args(["aspects", "--om", om, "--nz", "8", "--nq", "4", "--depth", "1", "--json"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let v = run("1");
    assert_eq!(v["proof"]["at_least"], 10);
    let w = v["proof"]["witnesses"].as_array().unwrap();
    assert_eq!(w.len(), 10);
    assert_eq!(w.iter().filter(|x| x["det_a_sign"] == 1).count(), 5);
    // the witnesses' signs are those of D at their poses
    let sys1 = rps3::robot::dkp_system(&rps3::robot::Design::unit(), rps3::robot::Om::One);
    for x in w {
        let q: Vec<f64> = x["sample"]["q"].as_array().unwrap().iter().map(|c| c.as_f64().unwrap()).collect();
        let pt = [x["sample"]["z"].as_f64().unwrap(), q[0], q[1], q[2]];
        assert_eq!(rps3::robot::algebra::eval_f64(&sys1.jac_det, &pt).signum() as i64, x["det_a_sign"].as_i64().unwrap(), "{}", x["name"]);
    }
    assert!(v["proof"]["separation"].as_str().unwrap().contains("from P4 to P1"));
    let v = run("2");
    assert_eq!(v["proof"]["at_least"], 4);
    let w = v["proof"]["witnesses"].as_array().unwrap();
    assert_eq!(w.len(), 4);
    assert_eq!(w.iter().filter(|x| x["det_a_sign"] == 1).count(), 2);
    assert!(v["proof"]["separation"].as_str().unwrap().contains("from P8 to P5"));
    // the witnesses' signs are those of D at their poses (f64, far from D = 0 there)
    let sys = rps3::robot::dkp_system(&rps3::robot::Design::unit(), rps3::robot::Om::Two);
    for x in w {
        let z = x["sample"]["z"].as_f64().unwrap();
        let q: Vec<f64> = x["sample"]["q"].as_array().unwrap().iter().map(|c| c.as_f64().unwrap()).collect();
        let pt: Vec<rug::Rational> = [z, q[0], q[1], q[2]].iter().map(|c| rug::Rational::from_f64(*c).unwrap()).collect();
        let d = sys.jac_det.eval(&pt);
        assert_eq!(d.cmp0() as i8, x["det_a_sign"].as_i64().unwrap() as i8, "{}", x["name"]);
    }
}

/// OM2, exactly 4 aspects in the paper's chart: the chart certificate's upper bound (at most 4)
/// meets the lower bound of the wall and its mirror image.
#[test]
fn om2_has_exactly_four_aspects() {
    let cert = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/aspects_om2_chart.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["aspects", "--om", "2", "--nz", "8", "--nq", "4", "--depth", "1", "--json", "--upper-bound", cert])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((v["proof"]["at_least"].as_u64(), v["proof"]["at_most"].as_u64()), (Some(4), Some(4)));
    assert_eq!(v["proof"]["exactly"], 4);
    assert!(v["proof"]["proven"].as_str().unwrap().starts_with("exactly 4 aspects"), "{}", v["proof"]["proven"]);
}

/// OM2: no non-singular path from P8 to P5 (graph wall through the singular half-circles).
#[test]
fn om2_separation_certificate_is_accepted() {
    let v = rps3::workspace::separation::om2_p5_p8_certificate().unwrap();
    let t = std::time::Instant::now();
    let r = verify_value(&v);
    eprintln!("{:?} in {:?}", r, t.elapsed());
    r.unwrap();
}

fn load_om2() -> serde_json::Value {
    load("path_om2_p5p8.json")
}

fn rejected_om2(f: impl FnOnce(&mut serde_json::Value)) -> rps3::verify::VerifyError {
    let mut v = load_om2();
    f(&mut v);
    verify_value(&v).expect_err("tampered OM2 separation certificate accepted")
}

#[test]
fn stored_om2_separation_certificate_is_accepted() {
    let t = std::time::Instant::now();
    let s = verify_value(&load_om2()).unwrap();
    eprintln!("{s} in {:?}", t.elapsed());
    assert!(s.contains("from P8 to P5 meets det A = 0"), "{s}");
    assert!(s.contains("through the three singular half-circles:"), "{s}");
    assert!(s.contains("at least 4 components"), "{s}");
}

#[test]
fn broken_om2_walls_are_rejected() {
    use rps3::verify::VerifyError::Invalid;
    // The apex knot raised: near the apex the cone z = r (-1 + (w + 1)) leaves the band D < 0.
    let e = rejected_om2(|v| v["wall"]["knots"][0][1] = "1".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // The equator knot raised above 0: D > 0 on the wall next to the equator.
    let e = rejected_om2(|v| v["wall"]["knots"][1][1] = "1/5".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // The wall moved off the singular half-circles (up or down by r/100 there): it then crosses
    // the det A > 0 quadrants that touch along them.
    for delta in ["1/100", "-1/100"] {
        let e = rejected_om2(|v| v["wall"]["delta"] = delta.into());
        assert!(matches!(e, Invalid(_)), "{delta}: {e}");
    }
    // Inside and outside swapped (P5 is above the wall, not below).
    let e = rejected_om2(|v| {
        let i = v["inside"].clone();
        v["inside"] = v["outside"].clone();
        v["outside"] = i;
    });
    assert!(matches!(e, Invalid(_)), "{e}");
    // A knot sequence that does not cover t in [0, 1].
    let e = rejected_om2(|v| v["wall"]["knots"][1][0] = "9/10".into());
    assert!(matches!(e, Invalid(_)), "{e}");
    // Too shallow a bisection.
    let e = rejected_om2(|v| v["wall"]["max_depth"] = 1.into());
    assert!(matches!(e, Invalid(_)), "{e}");
}

/// The reduction D = q1 Ghat(z, q1, u, s) mod N against exact evaluation of D at rational points
/// of the sphere (stereographic), and the mirror D(-z, q1, q2, -q3) = -D.
#[test]
fn om2_reduced_det_matches_d_on_the_sphere() {
    use rps3::robot::{dkp_system, Design, Om};
    use rps3::verify::path::{om2_mirror_flips_sign, om2_reduced_det};
    use rug::Rational;
    let sys = dkp_system(&Design::unit(), Om::Two);
    let g = om2_reduced_det(&sys.jac_det).expect("reduction");
    assert!(om2_mirror_flips_sign(&sys.jac_det));
    for i in 0..40i64 {
        let (a, b, c) = (Rational::from((i * 7 % 13 - 6, 5)), Rational::from((i * 5 % 11 - 5, 4)), Rational::from((i % 9 - 4, 3)));
        let m = Rational::from(&a * &a) + Rational::from(&b * &b);
        let den = Rational::from(&m + 1u32);
        // (q1, q2, q3) on the unit sphere, any signs.
        let q1 = Rational::from(1 - m.clone()) / den.clone();
        let q2 = Rational::from(&a * 2u32) / den.clone();
        let q3 = Rational::from(&b * 2u32) / den;
        let d = sys.jac_det.eval(&[c.clone(), q1.clone(), q2.clone(), q3.clone()]);
        let u = Rational::from(&q2 * &q2) + Rational::from(&q3 * &q3);
        let s = Rational::from(&q2 * &q2) * &q3 * 3u32 - Rational::from(&q3 * &q3) * &q3;
        let gv = g.eval(&[c, q1.clone(), u, s]);
        assert_eq!(d, q1 * gv, "point {i}");
    }
}

/// The wall against the slower obvious method: D (f64, from the robot) is <= 0 at sample points
/// of the graph z = r (-q1 + (w + 1) sigma(t)); next to the singular half-circle on the plane
/// q2 = 0, D > 0 on both sides (so any wall must pass through the half-circle).
#[test]
fn om2_wall_has_det_a_le_0_at_samples() {
    use rps3::robot::{dkp_system, Design, Om};
    use rps3::workspace::segment::DetA;
    let sys = dkp_system(&Design::unit(), Om::Two);
    let det = DetA::new(&sys);
    let mut worst = f64::NEG_INFINITY;
    for i in 0..60 {
        for j in 0..72 {
            let t = (i as f64 + 0.5) / 60.0;
            let phi = (j as f64 + 0.25) * std::f64::consts::TAU / 72.0;
            let (r, q1) = (2.0 * t / (1.0 + t * t), (1.0 - t * t) / (1.0 + t * t));
            let w = (3.0 * phi).sin();
            let sigma = 0.5 - 0.6 * t;
            let z = r * (-q1 + (w + 1.0) * sigma);
            let dv = det.value_f64(&[z, r * phi.cos(), r * phi.sin()]).unwrap();
            worst = worst.max(dv);
        }
    }
    assert!(worst <= 1e-9, "D = {worst} > 0 on the wall");
    for q3 in [0.2, 0.5, 0.8] {
        let zc = -q3 * (1.0f64 - q3 * q3).sqrt();
        for dz in [-0.02, 0.02] {
            let dv = det.value_f64(&[zc + dz, 0.0, q3]).unwrap();
            assert!(dv > 0.0, "D = {dv} at dz = {dz}, q3 = {q3}");
        }
        assert!(det.value_f64(&[zc, 0.0, q3]).unwrap().abs() < 1e-12);
    }
}
