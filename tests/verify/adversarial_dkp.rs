//! Hand-made DKP certificates (rps3/dkp/3 and 5) that claim something false yet are structurally
//! valid, and files made to exhaust the checker: each must be refused, for the stated reason
//! (issue 20). Sources: the committed certs/dkp_table1_*.json and, where a case needs a c != 0 or
//! a 400-digit joint position, certificates written by the solver in the test.
use num_rational::BigRational;
use rps3::cert::DkpCert;
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_four_unknowns, solve_om, SolveOptions, Status};
use rps3::verify::dkp::{MAX_MPFR_TESTS, MAX_SOLUTIONS, MAX_TREE_DEPTH, MAX_TREE_TOKENS};
use rps3::verify::dkp_reduced::{MAX_REDUCED_DEPTH, MAX_REDUCED_SOLUTIONS, MAX_REDUCED_TOKENS};
use rps3::verify::{input::parse_strict, verify_file, verify_value, VerifyError};
use rug::Rational;
use serde_json::{json, Value};
use std::process::Command;

const SEARCH: [&str; 2] = ["dkp_table1_om1.json", "dkp_table1_om2.json"];
const REDUCED: [&str; 2] = ["dkp_table1_om1_reduced.json", "dkp_table1_om2_reduced.json"];

fn load(name: &str) -> Value {
    let p = format!("{}/certs/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn all_sources() -> impl Iterator<Item = &'static str> {
    SEARCH.into_iter().chain(REDUCED)
}

/// The refusal of `v`, which must be `Invalid` (exit 1) and name `why`.
#[track_caller]
fn invalid(v: &Value, why: &str) {
    match verify_value(v) {
        Err(VerifyError::Invalid(m)) => assert!(m.contains(why), "refused, but for {m:?}, not {why:?}"),
        other => panic!("expected invalid ({why}), got {other:?}"),
    }
}

/// The refusal of `v`, which must be `Malformed` (exit 2) and name `why`.
#[track_caller]
fn malformed(v: &Value, why: &str) {
    match verify_value(v) {
        Err(VerifyError::Malformed(m)) => assert!(m.contains(why), "refused, but for {m:?}, not {why:?}"),
        other => panic!("expected malformed ({why}), got {other:?}"),
    }
}

/// A tree's tokens (schema 5: one string; schema 3: an array).
fn tokens(v: &Value, key: &str) -> Vec<String> {
    match &v[key] {
        Value::String(s) => s.split(' ').map(str::to_string).collect(),
        Value::Array(a) => a.iter().map(|t| t.as_str().unwrap().to_string()).collect(),
        other => panic!("no tree {key}: {other}"),
    }
}

fn set_tokens(v: &mut Value, key: &str, t: &[String]) {
    v[key] = if v[key].is_string() { Value::String(t.join(" ")) } else { json!(t) };
}

/// The depth of every token of a preorder tree (splits are the tokens starting with 's').
fn depths(t: &[String]) -> Vec<usize> {
    let mut stack = vec![0usize];
    t.iter()
        .map(|tok| {
            let d = stack.pop().expect("a box for every token");
            if tok.starts_with('s') {
                stack.extend([d + 1, d + 1]);
            }
            d
        })
        .collect()
}

fn rho(r: [&str; 3]) -> [Rational; 3] {
    r.map(|s| rps3::robot::parse_positive_rational(s).unwrap())
}

/// A reduced certificate written by the solver.
fn solved(om: Om, r: &[Rational; 3]) -> Value {
    let o = solve_om(&Design::unit(), om, r, &SolveOptions::default());
    match o.certificate {
        Some(c @ DkpCert::Reduced(_)) => serde_json::to_value(c).unwrap(),
        other => panic!("the reduced search decides at {r:?}: {other:?}"),
    }
}

// ---- false claims -----------------------------------------------------------------------

#[test]
fn more_poses_than_proven_are_refused() {
    for name in all_sources() {
        let v = load(name);
        let (n, p) = (v["claim"]["real_solutions"].as_u64().unwrap(), v["claim"]["poses"].as_u64().unwrap());
        let mut w = v.clone();
        w["claim"] = json!({"real_solutions": n + 2, "poses": p + 1});
        invalid(&w, "is not what the boxes prove");
        // a count equal to the boxes' modulo 2^64 (poses * 2 wraps)
        let mut w = v.clone();
        w["claim"]["poses"] = json!(p + (1u64 << 63));
        invalid(&w, "is not what the boxes prove");
        // a count that does not fit in 64 bits is not a count
        let mut w = v.clone();
        w["claim"]["poses"] = serde_json::from_str("18446744073709551624").unwrap();
        assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))), "{name}");
    }
}

#[test]
fn a_certificate_relabelled_with_another_joint_position_is_refused() {
    let om1 = load(SEARCH[0])["rho"].clone();
    let om2 = load(SEARCH[1])["rho"].clone();
    for name in all_sources() {
        let v = load(name);
        let other = if v["rho"] == om1 { &om2 } else { &om1 };
        let mut w = v.clone();
        w["rho"] = other.clone();
        assert!(matches!(verify_value(&w), Err(VerifyError::Invalid(_))), "{name}: rho {other}");
        // the same lengths on other legs
        let mut w = v.clone();
        w["rho"].as_array_mut().unwrap().rotate_left(1);
        assert!(matches!(verify_value(&w), Err(VerifyError::Invalid(_))), "{name}: rho rotated");
    }
}

#[test]
fn a_certificate_relabelled_with_another_design_is_refused() {
    // A relabelled certificate is refused wherever its claim is false for the new design (the
    // solver's count differs); where the count happens to be the same, the checker may accept,
    // but then it proves, and prints, the claim for the new design.
    let designs = [("2", "1"), ("3/2", "3/2"), ("1", "1/2"), ("1/2", "1"), ("1", "2"), ("11/10", "1"), ("1", "99/100")];
    for name in all_sources() {
        let v = load(name);
        let om = Om::from_number(v["om"].as_u64().unwrap() as u8).unwrap();
        let r: [Rational; 3] = std::array::from_fn(|i| v["rho"][i].as_str().unwrap().parse().unwrap());
        let mut false_claims = 0;
        for (g, h) in designs {
            let design = Design::new(g.parse().unwrap(), h.parse().unwrap()).unwrap();
            let o = solve_om(&design, om, &r, &SolveOptions::default());
            assert_eq!(o.status, Status::Certified, "g = {g}, h = {h}");
            let truth = o.real_solutions;
            let mut w = v.clone();
            w["g"] = json!(g);
            w["h"] = json!(h);
            match verify_value(&w) {
                Err(VerifyError::Invalid(_)) => {}
                Ok(s) if truth == 16 => assert!(s.contains(&format!("g = {g}, h = {h}")), "{s}"),
                other => panic!("{name} relabelled g = {g}, h = {h} (truly {truth} real solutions): {other:?}"),
            }
            false_claims += usize::from(truth != 16);
        }
        assert!(false_claims >= 2, "{name}: the designs do not exercise a false claim");
        // the design is read strictly: exact rationals written as strings
        for (field, bad, why) in [("g", json!("1.0"), "not an exact rational"), ("h", json!("1e0"), "not an exact rational"), ("g", json!(1), "invalid type"), ("h", json!("-1"), "must be positive")] {
            let mut w = load(name);
            w[field] = bad.clone();
            malformed(&w, why);
        }
    }
}

#[test]
fn the_summary_states_design_mode_and_joint_position() {
    for (name, om, r1) in [(SEARCH[0], 1, "39/10"), (REDUCED[0], 1, "39/10"), (SEARCH[1], 2, "379/100"), (REDUCED[1], 2, "379/100")] {
        let s = verify_value(&load(name)).unwrap();
        assert!(s.starts_with(&format!("DKP OM{om}, g = 1, h = 1, rho = ({r1}, 81/25, 81/25): exactly 16 real solutions = 8 poses")), "{s}");
    }
}

#[test]
fn a_certificate_relabelled_with_the_other_mode_is_refused() {
    for name in all_sources() {
        let v = load(name);
        let om = v["om"].as_u64().unwrap();
        let other = 3 - om;
        // the mode alone: its unknowns no longer match
        let mut w = v.clone();
        w["om"] = json!(other);
        invalid(&w, "are not those of OM");
        // mode, unknowns and roles all relabelled: the proof does not hold for the other mode
        let mut w = v.clone();
        w["om"] = json!(other);
        w["unknowns"] = if other == 1 { json!(["z", "q2", "q3", "q4"]) } else { json!(["z", "q1", "q2", "q3"]) };
        if w.get("roles").is_some() {
            w["roles"] = if other == 1 { json!(["q4", "q2", "q3"]) } else { json!(["q1", "q3", "q2"]) };
        }
        assert!(matches!(verify_value(&w), Err(VerifyError::Invalid(_))), "{name}: relabelled OM{other}");
    }
}

#[test]
fn a_dropped_solution_pair_with_the_count_reduced_is_refused() {
    // schema 3: boxes 14 and 15 are a mirror pair; the leaves they covered now claim the
    // narrowing is empty, so the tree still names only existing boxes
    let mut v = load(SEARCH[0]);
    assert_eq!((v["solutions"][14]["mirror"].as_u64(), v["solutions"][15]["mirror"].as_u64()), (Some(15), Some(14)));
    v["solutions"].as_array_mut().unwrap().truncate(14);
    let t: Vec<String> = tokens(&v, "tree").into_iter().map(|t| if ["k14", "k15", "l14", "l15"].contains(&t.as_str()) { "me".to_string() } else { t }).collect();
    set_tokens(&mut v, "tree", &t);
    v["claim"] = json!({"real_solutions": 14, "poses": 7});
    invalid(&v, "the narrowed test me does not hold");

    // schema 5 with c != 0: 4 real solutions per box; the dropped box's leaves become exclusions
    let mut v = solved(Om::One, &rho(["3.70", "3.10", "3.50"]));
    let n = v["solutions"].as_array().unwrap().len();
    assert!(n >= 1);
    v["solutions"].as_array_mut().unwrap().pop();
    let last = format!("l{}", n - 1);
    let t: Vec<String> = tokens(&v, "tree").into_iter().map(|t| if t == last { "t0".to_string() } else { t }).collect();
    set_tokens(&mut v, "tree", &t);
    v["claim"] = json!({"real_solutions": 4 * (n - 1), "poses": 2 * (n - 1)});
    invalid(&v, "the test t0 does not hold");
}

#[test]
fn duplicate_keys_are_refused_before_any_check() {
    let dir = tempfile::tempdir().unwrap();
    for name in all_sources() {
        let text = serde_json::to_string_pretty(&load(name)).unwrap();
        // a second claim, before or after the true one: a reader would see one, the checker the other
        for dup in [format!("{{\n  \"claim\": {{\"real_solutions\": 18, \"poses\": 9}},{}", &text[1..]), text.replacen("\"claim\": {", "\"claim\": {\"real_solutions\": 18, \"poses\": 9}, \"claim\": {", 1)] {
            match parse_strict(&dup) {
                Err(VerifyError::Malformed(m)) => assert!(m.contains("duplicate key \"claim\""), "{m}"),
                other => panic!("{name}: duplicate claim parsed: {other:?}"),
            }
            let path = dir.path().join("dup.json");
            std::fs::write(&path, &dup).unwrap();
            assert!(matches!(verify_file(&path), Err(VerifyError::Malformed(m)) if m.contains("duplicate key")), "{name}");
            let o = Command::new(env!("CARGO_BIN_EXE_rps3")).arg("verify").arg(&path).output().unwrap();
            assert_eq!(o.status.code(), Some(2), "{name}: {}", String::from_utf8_lossy(&o.stderr));
        }
        // a duplicate inside a nested object (a solution box) as well
        let dup = text.replacen("\"box\": [", "\"box\": [], \"box\": [", 1);
        assert!(matches!(parse_strict(&dup), Err(VerifyError::Malformed(m)) if m.contains("duplicate key \"box\"")), "{name}");
    }
}

#[test]
fn out_of_range_and_mistyped_modes_are_refused() {
    for name in all_sources() {
        for om in [json!(257), json!(258), json!(0), json!(3), json!(-1), json!(1.0), json!("1"), json!(65537)] {
            let mut w = load(name);
            w["om"] = om.clone();
            malformed(&w, "om must be the integer 1 or 2");
        }
    }
}

#[test]
fn joint_lengths_are_read_exactly() {
    for name in all_sources() {
        for (bad, why) in [("3.9", "not an exact rational"), ("39e-1", "not an exact rational"), ("-39/10", "must be positive"), ("0", "must be positive"), ("39/0", "not an exact rational")] {
            let mut w = load(name);
            w["rho"][0] = json!(bad);
            malformed(&w, why);
        }
    }
}

// ---- resource limits ----------------------------------------------------------------------

#[test]
fn a_tree_of_many_midpoint_splits_is_refused_at_the_depth_limit() {
    // the case: 50,000 and 100,000 `s0` tokens (330 MB and 1.27 GB before the limit)
    for n in [50_000, 100_000] {
        let mut v = load(REDUCED[0]);
        v["tree"] = Value::String(vec!["s0"; n].join(" "));
        malformed(&v, &format!("the tree is deeper than the limit of {MAX_REDUCED_DEPTH} splits"));
    }
    let mut v = load(REDUCED[0]);
    v["line_tree"] = Value::String(vec!["s"; 2 * MAX_REDUCED_DEPTH].join(" "));
    malformed(&v, &format!("the line tree is deeper than the limit of {MAX_REDUCED_DEPTH} splits"));
}

/// A left-deep chain of `n` splits (coordinates in turn) below a leaf `leaf`, every box of it
/// covered by `leaf` again: valid wherever `leaf` was (its test is inclusion monotone).
fn chain(n: usize, split: impl Fn(usize) -> String, leaf: &str) -> Vec<String> {
    (0..n).map(split).chain(std::iter::repeat(leaf.to_string()).take(n + 1)).collect()
}

#[test]
fn the_reduced_depth_limit_admits_the_limit_and_refuses_one_more() {
    let v = load(REDUCED[0]);
    let t = tokens(&v, "tree");
    let i = t.iter().position(|x| x == "t1").expect("a structured leaf");
    let d = depths(&t)[i];
    for (n, ok) in [(MAX_REDUCED_DEPTH - d, true), (MAX_REDUCED_DEPTH - d + 1, false)] {
        let mut w = v.clone();
        let deep: Vec<String> = t[..i].iter().cloned().chain(chain(n, |k| format!("s{}", k % 2), "t1")).chain(t[i + 1..].iter().cloned()).collect();
        set_tokens(&mut w, "tree", &deep);
        if ok {
            let s = verify_value(&w).expect("a tree exactly at the depth limit");
            assert!(s.contains("exactly 16 real solutions"), "{s}");
        } else {
            malformed(&w, "deeper than the limit");
        }
    }
}

/// The box of every token of a schema-3 tree (`s<d>:<v>` splits).
fn boxes4(v: &Value) -> Vec<Vec<(BigRational, BigRational)>> {
    let q = |s: &Value| rps3::verify::exact::parse_q(s.as_str().unwrap()).unwrap();
    let root: Vec<(BigRational, BigRational)> = v["domain"].as_array().unwrap().iter().map(|p| (q(&p[0]), q(&p[1]))).collect();
    let mut stack = vec![root];
    tokens(v, "tree")
        .iter()
        .map(|tok| {
            let b = stack.pop().unwrap();
            if let Some((d, at)) = tok.strip_prefix('s').and_then(|r| r.split_once(':')) {
                let (d, at): (usize, BigRational) = (d.parse().unwrap(), rps3::verify::exact::parse_q(at).unwrap());
                let (mut lo, mut hi) = (b.clone(), b.clone());
                lo[d].1 = at.clone();
                hi[d].0 = at;
                stack.extend([hi, lo]);
            }
            b
        })
        .collect()
}

#[test]
fn the_four_unknown_depth_limit_admits_the_limit_and_refuses_one_more() {
    let v = load(SEARCH[0]);
    let t = tokens(&v, "tree");
    let i = t.iter().position(|x| x == "m7").expect("a narrowed exclusion leaf");
    let (d, b) = (depths(&t)[i], boxes4(&v)[i].clone());
    for (n, ok) in [(MAX_TREE_DEPTH - d, true), (MAX_TREE_DEPTH - d + 1, false)] {
        // split each coordinate in turn at the midpoint of the low part so far
        let mut lo_box = b.clone();
        let split = |k: usize| {
            let c = k % 4;
            let m = (&lo_box[c].0 + &lo_box[c].1) / BigRational::from_integer(2.into());
            lo_box[c].1 = m.clone();
            format!("s{c}:{m}")
        };
        let splits: Vec<String> = (0..n).map(split).collect();
        let mut w = v.clone();
        let deep: Vec<String> = t[..i].iter().cloned().chain(splits).chain(std::iter::repeat("m7".to_string()).take(n + 1)).chain(t[i + 1..].iter().cloned()).collect();
        set_tokens(&mut w, "tree", &deep);
        if ok {
            let s = verify_value(&w).expect("a tree exactly at the depth limit");
            assert!(s.contains("exactly 16 real solutions"), "{s}");
        } else {
            malformed(&w, &format!("the tree is deeper than the limit of {MAX_TREE_DEPTH} splits"));
        }
    }
}

#[test]
fn token_and_box_counts_above_the_limits_are_refused() {
    let mut v = load(REDUCED[0]);
    v["tree"] = Value::String(vec!["v"; MAX_REDUCED_TOKENS + 1].join(" "));
    malformed(&v, &format!("a tree of {} tokens: above the limit of {MAX_REDUCED_TOKENS}", MAX_REDUCED_TOKENS + 1));
    let mut v = load(REDUCED[0]);
    v["line_tree"] = Value::String(vec!["z"; MAX_REDUCED_TOKENS + 1].join(" "));
    malformed(&v, &format!("a line tree of {} tokens: above the limit", MAX_REDUCED_TOKENS + 1));
    let mut v = load(REDUCED[0]);
    let s = v["solutions"][0].clone();
    v["solutions"] = Value::Array(vec![s; MAX_REDUCED_SOLUTIONS + 1]);
    malformed(&v, &format!("{} solution boxes: above the limit of {MAX_REDUCED_SOLUTIONS}", MAX_REDUCED_SOLUTIONS + 1));
    let mut v = load(REDUCED[0]);
    let s = v["line_solutions"][0].clone();
    v["line_solutions"] = Value::Array(vec![s; MAX_REDUCED_SOLUTIONS + 1]);
    malformed(&v, &format!("{} line roots: above the limit", MAX_REDUCED_SOLUTIONS + 1));

    let mut v = load(SEARCH[0]);
    v["tree"] = json!(vec!["me"; MAX_TREE_TOKENS + 1]);
    malformed(&v, &format!("a tree of {} tokens: above the limit of {MAX_TREE_TOKENS}", MAX_TREE_TOKENS + 1));
    let mut v = load(SEARCH[0]);
    let s = v["solutions"][0].clone();
    v["solutions"] = Value::Array(vec![s; MAX_SOLUTIONS + 1]);
    malformed(&v, &format!("{} solution boxes: above the limit of {MAX_SOLUTIONS}", MAX_SOLUTIONS + 1));
}

#[test]
fn a_joint_length_past_the_digit_limit_is_refused() {
    // the case: 3.9 + 10^-10001 written out (12 KB, 58 s before the limit)
    for name in all_sources() {
        let mut v = load(name);
        v["rho"][0] = Value::String(format!("3.9{}1", "0".repeat(10_000)));
        malformed(&v, "digits: above the limit of 400 digits per number");
        let mut v = load(name);
        v["rho"][0] = Value::String(format!("39{}1/1{}", "0".repeat(10_000), "0".repeat(10_001)));
        malformed(&v, "above the limit of 400 digits per number");
    }
}

#[test]
fn a_joint_length_at_the_digit_limit_is_decided() {
    // rho1 = 3.9 + 10^-399: numerator and denominator of 400 digits. The f64 pass decides every
    // test (the exact arithmetic on these numbers takes ~15 ms per test, the f64 one microseconds).
    let r1: Rational = format!("39{}1/1{}", "0".repeat(397), "0".repeat(399)).parse().unwrap();
    assert_eq!((r1.numer().to_string().len(), r1.denom().to_string().len()), (400, 400));
    let r = [r1, Rational::from((81, 25)), Rational::from((81, 25))];
    let reduced = solved(Om::One, &r);
    let s = verify_value(&reduced).expect("the reduced certificate at the digit limit");
    assert!(s.contains("exactly 16 real solutions = 8 poses (reduced form"), "{s}");
    let four = solve_four_unknowns(&dkp_system(&Design::unit(), Om::One), &r, &SolveOptions::default());
    let four = serde_json::to_value(four.certificate.expect("a certificate")).unwrap();
    assert_eq!(four["schema"], "rps3/dkp/3");
    let s = verify_value(&four).expect("the schema-3 certificate at the digit limit");
    assert!(s.contains("exactly 16 real solutions = 8 poses"), "{s}");
    // and one digit more is refused
    let mut w = reduced.clone();
    w["rho"][0] = Value::String(format!("39{}1/1{}", "0".repeat(399), "0".repeat(400)));
    malformed(&w, "above the limit of 400 digits per number");
}

/// The Table 1 OM1 certificate with its domain enlarged to z <= 17/4 + 8 (allowed: the domain
/// must only hold |z| <= min rho + h) and the part above 17/4 cut by midpoint splits into
/// 2^`levels` boxes, each a Krawczyk exclusion `n:` whose row 0 is 10^383 times the row that
/// selects E = 3 z^2 + Q(q) - (a + 2b): it excludes every such box, but 10^383 overflows f64, so
/// each leaf needs the MPFR pass.
fn beyond_f64(levels: u32) -> Value {
    let mut v = load(SEARCH[0]);
    let q = |s: &str| s.parse::<BigRational>().unwrap();
    let (zb, top) = (q("17/4"), q("49/4"));
    v["domain"][0][1] = json!("49/4");
    let row = format!("n:0,1{},0,0,0,0,0,0,0,0,0,0,0,0,0,0", "0".repeat(383));
    let mut t = vec![format!("s0:{zb}")];
    t.extend(tokens(&v, "tree"));
    fn cut(b: &mut Vec<(BigRational, BigRational)>, level: u32, levels: u32, leaf: &str, t: &mut Vec<String>) {
        if level == levels {
            t.push(leaf.to_string());
            return;
        }
        let d = level as usize % 4;
        let (lo, hi) = b[d].clone();
        let m = (&lo + &hi) / BigRational::from_integer(2.into());
        t.push(format!("s{d}:{m}"));
        b[d] = (lo.clone(), m.clone());
        cut(b, level + 1, levels, leaf, t);
        b[d] = (m, hi.clone());
        cut(b, level + 1, levels, leaf, t);
        b[d] = (lo, hi);
    }
    let mut high = vec![(zb, top), (q("-1"), q("1")), (q("-1"), q("1")), (q("-1"), q("1"))];
    cut(&mut high, 0, levels, &row, &mut t);
    set_tokens(&mut v, "tree", &t);
    v
}

#[test]
fn tests_f64_cannot_decide_go_to_mpfr_within_a_budget() {
    // 512 such leaves: MPFR decides each (0.1 s)
    let s = verify_value(&beyond_f64(9)).expect("MPFR decides the overflowing Krawczyk leaves");
    assert!(s.contains(&format!("exactly 16 real solutions = 8 poses ({} leaves checked)", 1024 + 512)), "{s}");
    // 1,024: above the MPFR budget, refused before the last ones are run
    assert!(1024 > MAX_MPFR_TESTS);
    malformed(&beyond_f64(10), &format!("more than {MAX_MPFR_TESTS} tests need MPFR arithmetic"));
    // a leaf whose Krawczyk row is 10^383 times zero excludes nothing, in any arithmetic
    let mut v = beyond_f64(9);
    let t: Vec<String> = tokens(&v, "tree").into_iter().map(|x| if x.starts_with("n:") { x.replacen("n:0,1", "n:0,0", 1) } else { x }).collect();
    set_tokens(&mut v, "tree", &t);
    invalid(&v, "does not hold on its box");
}
