//! The DV of a user's own parametric system (`elim::user`, `rps3 dv --system`).
//! Golden values: x^3 - a x + b gives 4 a^3 - 27 b^2; multi-unknown systems against their
//! hand derivation and against Singular's elimination (scripts/xcheck/user_dv.sing, output in
//! scripts/xcheck/user_dv_singular.txt); the 3-RPS OM2 system as a user file against the
//! built-in DV.
use rps3::elim::user::{parse_system, user_dv, user_dv_with, UserDvOptions};
use rps3::poly::{parse_poly, MPoly};
use rug::Rational;

fn example(name: &str) -> rps3::elim::user::UserSystem {
    let text = std::fs::read_to_string(format!("{}/examples/systems/{name}.txt", env!("CARGO_MANIFEST_DIR"))).unwrap();
    parse_system(&text).unwrap()
}

/// Singular's radical elimination ideal: (generators, distinct irreducible factors).
fn singular(name: &str, vars: &[&str]) -> (Vec<MPoly>, Vec<MPoly>) {
    let text = std::fs::read_to_string(format!("{}/scripts/xcheck/user_dv_singular.txt", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut gens = Vec::new();
    let mut factors = Vec::new();
    for line in text.lines() {
        if let Some(p) = line.strip_prefix(&format!("{name} generator: ")) {
            gens.push(parse_poly(p, vars).unwrap().primitive_part());
        } else if let Some(p) = line.strip_prefix(&format!("{name} factor: ")) {
            let f = parse_poly(p, vars).unwrap();
            if !f.is_constant() {
                factors.push(f.primitive_part());
            }
        }
    }
    assert!(!gens.is_empty(), "no Singular data for {name}");
    (gens, factors)
}

fn sorted(mut v: Vec<MPoly>) -> Vec<String> {
    let mut s: Vec<String> = v.drain(..).map(|p| format!("{p:?}")).collect();
    s.sort();
    s
}

#[test]
fn cubic_golden_and_quadratic() {
    let sys = parse_system("# golden\nunknowns: x\nparameters: a, b\nequations:\nx^3 - a*x + b\n").unwrap();
    let dv = user_dv(&sys).unwrap();
    assert_eq!(dv.poly, parse_poly("4*a^3 - 27*b^2", &["a", "b"]).unwrap().primitive_part());
    assert!(dv.proven && dv.complete);
    let sys = parse_system("unknowns: x\nparameters: p, q\nequations: x^2 + p*x = -q").unwrap();
    assert_eq!(user_dv(&sys).unwrap().poly, parse_poly("p^2 - 4*q", &["p", "q"]).unwrap().primitive_part());
}

#[test]
fn bad_systems_are_rejected() {
    assert!(parse_system("unknowns: x\nparameters: a\nequations:\nx^2 - a\nx - 1").is_err());
    assert!(parse_system("unknowns: x\nparameters: x\nequations:\nx^2").is_err());
    assert!(parse_system("parameters: a\nequations:\nx^2").is_err());
    assert!(parse_system("unknowns: x, y\nparameters: a\nequations:\nx^2 + y^2 - a\nx - w").is_err(), "unknown symbol");
    let none = parse_system("unknowns: x, y\nparameters:\nequations:\nx^2 + y^2 - 1\nx - y").unwrap();
    assert!(user_dv(&none).is_err(), "no parameters");
}

/// Two unknowns, one parameter: x = y and the critical line x = -y meet at 0, so the DV is a = 0.
#[test]
fn smallest_two_unknown_system() {
    let sys = parse_system("unknowns: x, y\nparameters: a\nequations:\nx^2 + y^2 - a\nx - y").unwrap();
    let dv = user_dv(&sys).unwrap();
    assert_eq!(dv.poly, parse_poly("a", &["a"]).unwrap());
    assert!(dv.proven, "{:?}", dv.checks);
    assert!(dv.complete, "{}", dv.properness);
}

/// Each multi-unknown example against (1) its hand derivation and (2) Singular.
#[test]
fn multi_unknown_golden_systems() {
    let cases: [(&str, &[&str], &str); 4] = [
        // tangent circles: sqrt(a) +- sqrt(b) = +-1
        ("circles", &["a", "b"], "(a - b + 1)^2 - 4*a"),
        // planar 2R arm, l1 = 2, l2 = 1: |p| = 3 or 1
        ("arm_2r", &["px", "py"], "(px^2 + py^2 - 9)*(px^2 + py^2 - 1)"),
        // trilateration, three unknowns: z = 0
        ("spheres", &["a", "b", "c"], "(a - b + 1)^2 + (a - c + 1)^2 - 4*a"),
        // parameters multiplying unknowns (Singular only)
        ("nonlinear", &["a", "b"], ""),
    ];
    for (name, vars, hand) in cases {
        let dv = user_dv(&example(name)).unwrap();
        assert_eq!(dv.parameters, vars.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        if !hand.is_empty() {
            assert_eq!(dv.poly, parse_poly(hand, vars).unwrap().primitive_part(), "{name}: hand derivation");
        }
        let (gens, factors) = singular(name, vars);
        assert_eq!(gens.len(), 1, "{name}: Singular's elimination ideal is principal");
        assert_eq!(dv.poly, gens[0], "{name}: Singular");
        assert_eq!(sorted(dv.factors.clone()), sorted(factors), "{name}: factors");
        assert!(dv.proven, "{name}: {:?}", dv.checks);
        let prod = dv.factors.iter().fold(MPoly::one(vars.len()), |a, f| &a * f);
        assert_eq!(prod.primitive_part(), dv.poly);
    }
}

/// The slow obvious check for the circles: exact rational critical points (y = 0) map onto the
/// DV, and a rational non-critical solution does not.
#[test]
fn circles_vanish_at_exact_critical_points() {
    let dv = user_dv(&example("circles")).unwrap();
    for (num, den) in [(1, 3), (-7, 2), (5, 1), (22, 7)] {
        let x = Rational::from((num, den));
        let a = Rational::from(&x * &x);
        let xm = Rational::from(&x - 1);
        let b = Rational::from(&xm * &xm);
        assert_eq!(dv.poly.eval(&[a, b]), 0);
    }
    // x = 1/2, y = 1: a regular intersection (J = 4y != 0)
    let (a, b) = (Rational::from((5, 4)), Rational::from((5, 4)));
    assert_ne!(dv.poly.eval(&[a, b]), 0);
}

/// Honesty: the 2R arm's leading forms vanish at infinity (complex solutions can escape: the
/// isotropic lines px^2 + py^2 = 0), so the DV is flagged incomplete; without time for the
/// exact proof the answer is "probabilistic", never "proven".
#[test]
fn incomplete_and_probabilistic_are_said() {
    let dv = user_dv(&example("arm_2r")).unwrap();
    assert!(!dv.complete && dv.properness.contains("NOT"), "{}", dv.properness);
    // the escape set found on random lines: u v = 0 with u = px + i py, v = px - i py (hand
    // derivation: w1 = u / (l1 + l2 w2) blows up at w2 = -l1/l2, where u v = 0)
    assert_eq!(dv.infinity, Some(parse_poly("px^2 + py^2", &["px", "py"]).unwrap()));
    assert!(dv.properness.contains("probabilistic"));
    // two circles with distinct centres: x = (a - b + 1)/2, y^2 = a - x^2 stay finite
    let circles = user_dv(&example("circles")).unwrap();
    assert_eq!(circles.infinity, Some(MPoly::one(2)));
    assert!(!circles.complete, "no escape found is not a proof");
    let nl = user_dv(&example("nonlinear")).unwrap();
    assert!(nl.complete, "{}", nl.properness);
    let quick = user_dv_with(&example("arm_2r"), &UserDvOptions { proof_seconds: 0.0, ..UserDvOptions::default() }).unwrap();
    assert_eq!(quick.poly, dv.poly);
    assert!(!quick.proven);
    assert!(quick.checks[0].contains("not proven"), "{:?}", quick.checks);
}

/// The image of {f = 0, J = 0} is the circle 4a^2 + 4b^2 = 1 *and* the point (0, 0) (where the
/// fibre is a whole circle): Singular's ideal is not principal. The lift finds the curve, the
/// exact check refuses it (P does not vanish at the point), and the result is not proven.
#[test]
fn a_missing_lower_dimensional_part_is_not_proven() {
    let dv = user_dv(&example("sphere_products")).unwrap();
    assert_eq!(dv.poly, parse_poly("4*a^2 + 4*b^2 - 1", &["a", "b"]).unwrap());
    let (gens, _) = singular("sphere_products", &["a", "b"]);
    assert_eq!(gens.len(), 2);
    for g in &gens {
        assert!(g.div_exact(&dv.poly).is_some(), "Singular's generators are multiples of the curve");
    }
    assert!(!dv.proven);
    assert!(dv.checks[0].contains("NOT in the radical"), "{:?}", dv.checks);
}

/// The 3-RPS system of one OM as a user file gives the built-in (proven) DV with C = c^2.
fn rps3_as_a_user_file(om: rps3::robot::Om, file: &str) -> rps3::elim::user::UserDv {
    use rps3::robot::{dkp_system, Design};
    let sys = example(file);
    // the file is the model's system (not a stale copy)
    let model = dkp_system(&Design::unit(), om);
    assert_eq!(sys.unknowns, model.om.unknowns().iter().map(|s| s.to_string()).collect::<Vec<_>>());
    let (a, b, c) = (MPoly::var(7, 4), MPoly::var(7, 5), MPoly::var(7, 6));
    let lift = |p: &MPoly| p.remap(7, &[0, 1, 2, 3]);
    assert_eq!(sys.equations[0], &lift(&model.f[0]) - &a);
    assert_eq!(sys.equations[1], &lift(&model.f[1]) - &b);
    assert_eq!(sys.equations[2], &lift(&model.f[2]) - &c);
    assert_eq!(sys.equations[3], lift(&model.n));
    let t = std::time::Instant::now();
    // the escape search (slow on 16-solution fibres, probabilistic anyway) is skipped here
    let dv = user_dv_with(&sys, &UserDvOptions { infinity_seconds: 0.0, ..UserDvOptions::default() }).unwrap();
    eprintln!("{file} as a user file: {:.2} s, {}", t.elapsed().as_secs_f64(), dv.method);
    let builtin = rps3::elim::discriminant_variety(om).unwrap();
    let v3 = |i| MPoly::var(3, i);
    let expect = builtin.poly_abc.compose(&[v3(0), v3(1), &v3(2) * &v3(2)]).primitive_part();
    assert_eq!(dv.poly, expect);
    assert_eq!(dv.factors.len(), builtin.factors.len());
    assert!(dv.proven, "{:?}", dv.checks);
    assert!(!dv.complete && dv.properness.contains("NOT CHECKED"), "{}", dv.properness);
    dv
}

#[test]
fn rps3_om2_as_a_user_file_equals_the_builtin_dv() {
    let dv = rps3_as_a_user_file(rps3::robot::Om::Two, "rps3_om2");
    let (gens, _) = singular("rps3_om2", &["a", "b", "c"]);
    assert_eq!(gens, vec![dv.poly.clone()], "Singular");
}

/// About 25 s (degree 12, 455 monomials, 120 lines, exact proof): run with --ignored.
#[test]
#[ignore]
fn rps3_om1_as_a_user_file_equals_the_builtin_dv() {
    rps3_as_a_user_file(rps3::robot::Om::One, "rps3_om1");
}

fn rps3(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().unwrap()
}

#[test]
fn cli_reads_a_system_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cubic.txt");
    std::fs::write(&path, "unknowns: x\nparameters: a, b\nequations:\nx^3 - a*x + b\n").unwrap();
    let out = rps3(&["dv", "--system", path.to_str().unwrap(), "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = parse_poly(v["poly"].as_str().unwrap(), &["a", "b"]).unwrap();
    assert_eq!(p, parse_poly("4*a^3 - 27*b^2", &["a", "b"]).unwrap().primitive_part());
    let bad = rps3(&["dv", "--om", "1", "--rho1", "-2"]);
    assert_eq!(bad.status.code(), Some(2));
    let bad = rps3(&["cusps", "--om", "1", "--rho1", "x"]);
    assert_eq!(bad.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&bad.stderr).lines().count(), 1);
}

#[test]
fn cli_multi_unknown_json_and_errors() {
    let file = format!("{}/examples/systems/arm_2r.txt", env!("CARGO_MANIFEST_DIR"));
    let out = rps3(&["dv", "--system", &file, "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["vars"], serde_json::json!(["px", "py"]));
    assert_eq!(v["factors"].as_array().unwrap().len(), 2);
    assert_eq!(v["proven"], serde_json::json!(true));
    assert_eq!(v["status"], serde_json::json!("proven"));
    assert_eq!(v["complete"], serde_json::json!(false));
    assert_eq!(v["infinity_poly"], serde_json::json!("px^2 + py^2"));
    let text = rps3(&["dv", "--system", &file]);
    let s = String::from_utf8_lossy(&text.stdout);
    assert!(s.contains("status: proven") && s.contains("NOT"), "{s}");
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("missing", None),
        ("nonsquare", Some("unknowns: x, y\nparameters: a\nequations:\nx^2 + y^2 - a\n")),
        ("symbol", Some("unknowns: x, y\nparameters: a\nequations:\nx^2 + y^2 - a\nx - q\n")),
        ("syntax", Some("unknowns: x, y\nparameters: a\nequations:\nx^2 + * y\nx - y\n")),
    ];
    for (name, content) in cases {
        let path = dir.path().join(name);
        if let Some(c) = content {
            std::fs::write(&path, c).unwrap();
        }
        let out = rps3(&["dv", "--system", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
    }
}
