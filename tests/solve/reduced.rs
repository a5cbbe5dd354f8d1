//! The reduced search (schema rps3/dkp/5) against the four-unknown search (schema 3), and its
//! certificates against tampering.
use rps3::cert::DkpCert;
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions};
use rug::Rational;
use serde_json::Value;

fn rho_of(r: [&str; 3]) -> [Rational; 3] {
    std::array::from_fn(|i| rps3::robot::parse_positive_rational(r[i]).unwrap())
}

/// Joint positions with two decimals from a fixed LCG, rho2 != rho3.
fn points(n: usize) -> Vec<[Rational; 3]> {
    let mut s: u64 = 2026;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 33) % 1000
    };
    let mut out = Vec::new();
    while out.len() < n {
        let c = [250 + next() * 2 / 10 * 1, 250 + next() * 15 / 100, 250 + next() * 15 / 100];
        if c[1] != c[2] {
            out.push(std::array::from_fn(|i| Rational::from((c[i] as i64, 100))));
        }
    }
    out
}

#[test]
fn reduced_and_four_unknown_searches_agree_on_counts_poses_and_signs() {
    let full_opts = SolveOptions { four_unknowns: true, ..SolveOptions::default() };
    let mut compared_poses = 0;
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        for rho in points(30) {
            let red = solve_with_system(&sys, &rho, &SolveOptions::default());
            let full = solve_with_system(&sys, &rho, &full_opts);
            assert_eq!(red.status, rps3::solve::Status::Certified, "{rho:?}");
            assert!(matches!(red.certificate, Some(DkpCert::Reduced(_))), "{rho:?} OM{}: the reduced search decides", om.number());
            assert_eq!(red.real_solutions, full.real_solutions, "{rho:?} OM{}", om.number());
            assert_eq!(red.poses.len(), full.poses.len());
            for p in &red.poses {
                let q = full.poses.iter().find(|f| (0..4).all(|i| (f.unknowns[i] - p.unknowns[i]).abs() < 1e-7)).unwrap_or_else(|| panic!("{rho:?} OM{}: pose {:?} not found by the four-unknown search", om.number(), p.unknowns));
                if let (Some(a), Some(b)) = (p.det_a_sign, q.det_a_sign) {
                    assert_eq!(a, b, "{rho:?} det A sign");
                }
                assert!(p.det_a_sign.is_some(), "{rho:?}: the lifted box decides the sign of det A");
                compared_poses += 1;
            }
        }
    }
    assert!(compared_poses > 200, "{compared_poses}");
}

#[test]
fn rho2_equal_rho3_agrees_with_the_four_unknown_search() {
    // c = 0: the pair (L, K) and the line W = 0 (8 and 4 real solutions per zero)
    let full_opts = SolveOptions { four_unknowns: true, ..SolveOptions::default() };
    let mut lines = 0;
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        for (k, r) in points(12).into_iter().enumerate() {
            let rho = [r[0].clone(), r[1].clone(), r[1].clone()];
            let red = solve_with_system(&sys, &rho, &SolveOptions::default());
            let full = solve_with_system(&sys, &rho, &full_opts);
            let Some(DkpCert::Reduced(c)) = &red.certificate else { panic!("{rho:?}: reduced") };
            lines += c.line_solutions.as_ref().expect("c = 0 has the line").len();
            assert_eq!(red.real_solutions, full.real_solutions, "{rho:?} OM{} ({k})", om.number());
            for p in &red.poses {
                assert!(full.poses.iter().any(|f| (0..4).all(|i| (f.unknowns[i] - p.unknowns[i]).abs() < 1e-7)), "{rho:?}: pose {:?}", p.unknowns);
            }
        }
    }
    assert!(lines > 0, "some poses have w = 0");
}

fn cert(om: Om, r: [&str; 3]) -> Value {
    let o = solve_with_system(&dkp_system(&Design::unit(), om), &rho_of(r), &SolveOptions::default());
    let c = o.certificate.expect("certified");
    assert!(matches!(c, DkpCert::Reduced(_)));
    serde_json::to_value(&c).unwrap()
}

/// The tokens of a schema-5 tree (one space-separated string).
fn tokens(v: &Value, key: &str) -> Vec<String> {
    v[key].as_str().expect("schema 5 writes the tree as one string").split(' ').map(str::to_string).collect()
}

fn set_tokens(v: &mut Value, key: &str, t: &[String]) {
    v[key] = Value::String(t.join(" "));
}

fn assert_invalid(v: &Value, what: &str) {
    match rps3::verify::verify_value(v) {
        Err(e) => assert!(!format!("{e}").is_empty()),
        Ok(s) => panic!("{what}: tampered certificate accepted: {s}"),
    }
}

#[test]
fn reduced_certificates_verify_and_tampering_is_caught() {
    for om in [Om::One, Om::Two] {
        let v = cert(om, ["3.70", "3.10", "3.50"]);
        let s = rps3::verify::verify_value(&v).expect("valid");
        assert!(s.contains("reduced form"), "{s}");
        let n = v["solutions"].as_array().unwrap().len();
        assert!(s.contains(&format!("exactly {} real solutions", 4 * n)), "{s}");

        let mut t = v.clone();
        t["solutions"][0]["box"][0][0] = Value::String("1/3".into());
        assert_invalid(&t, "moved solution box endpoint");
        let mut t = v.clone();
        let mut tree = tokens(&t, "tree");
        let k = tree.iter().position(|x| !x.starts_with('s')).unwrap();
        tree.remove(k);
        set_tokens(&mut t, "tree", &tree);
        assert_invalid(&t, "dropped leaf");
        let mut t = v.clone();
        t["rho"][1] = Value::String("63/20".into());
        assert_invalid(&t, "changed rho");
        let mut t = v.clone();
        t["claim"]["real_solutions"] = Value::from(4 * n + 4);
        t["claim"]["poses"] = Value::from(2 * n + 2);
        assert_invalid(&t, "changed count");
        let mut t = v.clone();
        t["om"] = Value::from(if om == Om::One { 2 } else { 1 });
        assert_invalid(&t, "swapped OM");
        let mut t = v.clone();
        t["solutions"].as_array_mut().unwrap().pop();
        t["claim"]["real_solutions"] = Value::from(4 * n - 4);
        t["claim"]["poses"] = Value::from(2 * n - 2);
        assert_invalid(&t, "dropped solution box");
        let mut t = v.clone();
        let r = t["roles"].as_array().unwrap().clone();
        t["roles"] = Value::from(vec![r[0].clone(), r[2].clone(), r[1].clone()]);
        assert_invalid(&t, "swapped roles v, w");
        // an exclusion leaf that names the other equation
        let mut t = v.clone();
        let mut tree = tokens(&t, "tree");
        let k = tree.iter().position(|x| x == "t0" || x == "t1").expect("a structured leaf");
        tree[k] = if tree[k] == "t0" { "t1".into() } else { "t0".into() };
        set_tokens(&mut t, "tree", &tree);
        assert_invalid(&t, "exclusion by the wrong equation");
        // a Taylor leaf whose center is moved out of its box (the form would be unsound there)
        let mut t = v.clone();
        let mut tree = tokens(&t, "tree");
        let k = tree.iter().position(|x| x.starts_with('h')).expect("a Taylor leaf");
        let head = tree[k].split(':').next().unwrap().to_string();
        assert!(!tree[k].ends_with(":7/8,7/8"));
        tree[k] = format!("{head}:7/8,7/8");
        set_tokens(&mut t, "tree", &tree);
        assert_invalid(&t, "Taylor center outside its box");
        let mut t = v.clone();
        t["domain"][1][1] = Value::String("1/2".into());
        assert_invalid(&t, "shrunk domain");
        let mut t = v.clone();
        let mut tree = tokens(&t, "tree");
        tree.push("v".into());
        set_tokens(&mut t, "tree", &tree);
        assert_invalid(&t, "extra token");
    }
}

#[test]
fn the_line_of_a_c_zero_certificate_is_checked() {
    let v = cert(Om::Two, ["3.79", "3.24", "3.24"]);
    rps3::verify::verify_value(&v).expect("valid");
    // a c = 0 certificate without its line, or a c != 0 one with a line, is refused
    let mut t = v.clone();
    t.as_object_mut().unwrap().remove("line_tree");
    t.as_object_mut().unwrap().remove("line_solutions");
    assert_invalid(&t, "c = 0 without the line");
    let mut t = v.clone();
    t["rho"][2] = Value::String("13/4".into());
    assert_invalid(&t, "changed rho3 (now c != 0, and the equations change)");
    let mut t = cert(Om::Two, ["3.79", "3.24", "3.25"]);
    t["line_tree"] = v["line_tree"].clone();
    t["line_solutions"] = v["line_solutions"].clone();
    assert_invalid(&t, "c != 0 with a line");
    // tampered line roots and leaves
    let mut t = v.clone();
    t["line_solutions"][0]["interval"][1] = Value::String("1".into());
    assert_invalid(&t, "widened line root interval");
    let mut t = v.clone();
    t["line_solutions"].as_array_mut().unwrap().pop();
    assert_invalid(&t, "dropped line root");
    let mut t = v.clone();
    let mut lt = tokens(&t, "line_tree");
    let k = lt.iter().position(|x| x == "t").expect("a structured line leaf");
    lt[k] = "z".into();
    set_tokens(&mut t, "line_tree", &lt);
    assert_invalid(&t, "line leaf with the wrong test");
    let mut t = v.clone();
    t["claim"]["real_solutions"] = Value::from(12);
    t["claim"]["poses"] = Value::from(6);
    assert_invalid(&t, "c = 0 count");
}

/// Schema 5 leaves out points that are their box's exact midpoint. Writing them out proves the
/// same; the checker refuses the tree written as an array (the superseded schema 4's form), a
/// midpoint split written with a point that is not one, and an abbreviated Taylor leaf where the
/// midpoint does not exclude.
#[test]
fn schema5_abbreviations_mean_the_midpoint() {
    use rps3::verify::verify_value;
    let v = cert(Om::One, ["3.70", "3.10", "3.50"]);
    assert_eq!(v["schema"], "rps3/dkp/5");
    let tree = tokens(&v, "tree");
    assert!(tree.iter().any(|t| t == "s0" || t == "s1"), "midpoint splits are abbreviated");
    assert!(tree.iter().any(|t| t == "h0" || t == "h1"), "midpoint Taylor centers are abbreviated");
    verify_value(&v).expect("valid");

    // the same tree with every point written out: accepted, with the same summary
    let expanded = expand_midpoints(&tree);
    assert_ne!(expanded, tree);
    let mut full = v.clone();
    full["tree"] = Value::String(expanded.join(" "));
    assert_eq!(verify_value(&full), verify_value(&v), "the written-out tree proves the same");
    // the tree as an array of tokens (schema 4's form): refused
    let mut t = v.clone();
    t["tree"] = Value::from(expanded);
    match verify_value(&t) {
        Err(rps3::verify::VerifyError::Malformed(m)) => assert!(m.contains("not a reduced DKP certificate"), "{m}"),
        other => panic!("an array tree: {other:?}"),
    }
    // a doubled space is an empty token
    let mut t = v.clone();
    t["tree"] = Value::String(tree.join("  "));
    assert_invalid(&t, "empty token");
    // the first midpoint split moved to a quarter point: the tiling no longer matches the leaves
    let mut t = v.clone();
    let mut tr = tree.clone();
    assert_eq!(tr[0], "s0", "the root is split at W = 1/2");
    tr[0] = "s0:1/4".into();
    set_tokens(&mut t, "tree", &tr);
    assert_invalid(&t, "root split moved");
}

/// Replays the boxes of a schema-5 tree and writes every abbreviated point out.
fn expand_midpoints(tree: &[String]) -> Vec<String> {
    let half = |a: &Rational, b: &Rational| Rational::from(a + b) / 2u32;
    let mut stack = vec![[(Rational::from(0), Rational::from(1)), (Rational::from(0), Rational::from(1))]];
    let mut out = Vec::new();
    for t in tree {
        let b = stack.pop().expect("the tree has a box for every token");
        let mid = [half(&b[0].0, &b[0].1), half(&b[1].0, &b[1].1)];
        let tok = match t.as_str() {
            "s0" | "s1" => format!("{t}:{}", mid[(t == "s1") as usize]),
            "h0" | "h1" | "c0" | "c1" => format!("{t}:{},{}", mid[0], mid[1]),
            _ if t.starts_with("n:") && t.matches(',').count() == 3 => format!("n:{},{},{}", mid[0], mid[1], &t[2..]),
            _ => t.clone(),
        };
        if let Some((head, at)) = tok.split_once(':').filter(|_| tok.starts_with('s')) {
            let d = (head == "s1") as usize;
            let at: Rational = at.parse().unwrap();
            let (mut lo, mut hi) = (b.clone(), b.clone());
            lo[d].1 = at.clone();
            hi[d].0 = at;
            stack.push(hi);
            stack.push(lo);
        }
        out.push(tok);
    }
    out
}
