//! Mutation testing of the DKP checker: every number and every structural element of a committed
//! certificate is changed one at a time, and each mutant must be rejected by `verify_value` — or,
//! if accepted, still be a proof of the *same* claim (same g, h, rho, om and count as the
//! original; e.g. a split point moved to where the leaves still verify). An accepted mutant that
//! claims something else is a checker defect and fails the test.
//!
//! The default tests sample the tree tokens so they stay well under a minute in release; the
//! `#[ignore]`d ones run every header/solution mutant and 300 tree tokens on both Table 1
//! certificates (`cargo test --release --test verify mutation_dkp:: -- --ignored --nocapture`).
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use rayon::prelude::*;
use rps3::verify::verify_value;
use serde_json::{json, Value};

type Mutate = Box<dyn Fn(&mut Value) + Send + Sync>;

fn load(name: &str) -> Value {
    let p = format!("{}/certs/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn q(s: &str) -> BigRational {
    rps3::verify::exact::parse_q(s).unwrap()
}

fn qs(x: &BigRational) -> String {
    x.to_string()
}

/// A different value near `s`: s + (|s| + 1) * 2^-10.
fn bump(s: &str) -> String {
    let x = q(s);
    let d = (x.abs() + BigRational::from_integer(1.into())) / BigRational::from_integer(BigInt::from(1024));
    qs(&(x + d))
}

/// The claim a certificate makes, as exact values: (g, h, rho, om, real_solutions, poses).
fn claim_of(v: &Value) -> Option<(BigRational, BigRational, Vec<BigRational>, i64, i64, i64)> {
    let r = |x: &Value| x.as_str().and_then(|s| rps3::verify::exact::parse_q(s).ok());
    Some((
        r(&v["g"])?,
        r(&v["h"])?,
        v["rho"].as_array()?.iter().map(r).collect::<Option<Vec<_>>>()?,
        v["om"].as_i64()?,
        v["claim"]["real_solutions"].as_i64()?,
        v["claim"]["poses"].as_i64()?,
    ))
}

fn set_str(v: &mut Value, path: &[PathStep], s: String) {
    *at(v, path) = Value::String(s);
}

#[derive(Clone, Copy)]
enum PathStep {
    K(&'static str),
    I(usize),
}
use PathStep::{I, K};

fn at<'a>(v: &'a mut Value, path: &[PathStep]) -> &'a mut Value {
    let mut cur = v;
    for p in path {
        cur = match p {
            K(k) => &mut cur[*k],
            I(i) => &mut cur[*i],
        };
    }
    cur
}

/// Mutants of one numeric string field: bumped, negated, zero.
fn number_mutants(out: &mut Vec<(String, Mutate)>, name: String, path: Vec<PathStep>, orig: &str) {
    let b = bump(orig);
    let p1 = path.clone();
    out.push((format!("{name} bumped"), Box::new(move |v| set_str(v, &p1, b.clone()))));
    let neg = qs(&-q(orig));
    if neg != orig {
        let p2 = path.clone();
        out.push((format!("{name} negated"), Box::new(move |v| set_str(v, &p2, neg.clone()))));
    }
    if !q(orig).is_zero() {
        let p3 = path;
        out.push((format!("{name} zeroed"), Box::new(move |v| set_str(v, &p3, "0".into()))));
    }
}

fn header_mutants(orig: &Value) -> Vec<(String, Mutate)> {
    let mut out: Vec<(String, Mutate)> = Vec::new();
    // the superseded schemas are refused by name, whatever the file holds
    for old in ["rps3/dkp/1", "rps3/dkp/2", "rps3/dkp/4"] {
        out.push((format!("schema {old}"), Box::new(move |v| v["schema"] = json!(old))));
    }
    out.push(("schema kind path".into(), Box::new(|v| v["schema"] = json!("rps3/path/1"))));
    for f in ["g", "h"] {
        number_mutants(&mut out, f.into(), vec![K(f)], orig[f].as_str().unwrap());
    }
    for i in 0..3 {
        number_mutants(&mut out, format!("rho{}", i + 1), vec![K("rho"), I(i)], orig["rho"][i].as_str().unwrap());
    }
    out.push(("rho permuted".into(), Box::new(|v| v["rho"].as_array_mut().unwrap().rotate_left(1))));
    let om = orig["om"].as_i64().unwrap();
    for new in [3 - om, 0, 3] {
        out.push((format!("om {new}"), Box::new(move |v| v["om"] = json!(new))));
    }
    out.push(("om as string".into(), Box::new(move |v| v["om"] = json!(om.to_string()))));
    out.push(("unknowns swapped".into(), Box::new(|v| v["unknowns"].as_array_mut().unwrap().swap(1, 2))));
    out.push(("unknown renamed".into(), Box::new(|v| v["unknowns"][3] = json!("w"))));
    out.push(("unknown dropped".into(), Box::new(|v| { v["unknowns"].as_array_mut().unwrap().pop(); })));
    for d in 0..4 {
        for e in 0..2 {
            let s = orig["domain"][d][e].as_str().unwrap().to_string();
            // Shrink (towards 0) and grow (away from 0) each endpoint.
            let x = q(&s);
            let step = (x.abs() + BigRational::from_integer(1.into())) / BigRational::from_integer(BigInt::from(64));
            let shrink = if x.is_positive() { x.clone() - step.clone() } else { x.clone() + step.clone() };
            let grow = if x.is_positive() { x + step } else { x - step };
            let (a, b) = (qs(&shrink), qs(&grow));
            out.push((format!("domain[{d}][{e}] shrunk"), Box::new(move |v| v["domain"][d][e] = json!(a.clone()))));
            out.push((format!("domain[{d}][{e}] grown"), Box::new(move |v| v["domain"][d][e] = json!(b.clone()))));
        }
    }
    out.push(("domain swapped endpoints".into(), Box::new(|v| v["domain"][1].as_array_mut().unwrap().swap(0, 1))));
    let rs = orig["claim"]["real_solutions"].as_i64().unwrap();
    let ps = orig["claim"]["poses"].as_i64().unwrap();
    for (name, r, p) in [("count +2", rs + 2, ps + 1), ("count -2", rs - 2, ps - 1), ("real only +1", rs + 1, ps), ("poses only -1", rs, ps - 1)] {
        out.push((format!("claim {name}"), Box::new(move |v| v["claim"] = json!({"real_solutions": r, "poses": p}))));
    }
    out.push(("claim poses as string".into(), Box::new(move |v| v["claim"]["poses"] = json!(ps.to_string()))));
    out
}

fn solution_mutants(orig: &Value) -> Vec<(String, Mutate)> {
    let mut out: Vec<(String, Mutate)> = Vec::new();
    let sols = orig["solutions"].as_array().unwrap();
    let n = sols.len();
    for (j, s) in sols.iter().enumerate() {
        for d in 0..4 {
            let lo = q(s["box"][d][0].as_str().unwrap());
            let hi = q(s["box"][d][1].as_str().unwrap());
            let quarter = (hi.clone() - lo.clone()) / BigRational::from_integer(BigInt::from(4));
            for (e, base) in [(0usize, lo.clone()), (1, hi.clone())] {
                for (kind, val) in [("+w/4", base.clone() + quarter.clone()), ("-w/4", base.clone() - quarter.clone())] {
                    let sv = qs(&val);
                    let path = vec![K("solutions"), I(j), K("box"), I(d), I(e)];
                    out.push((format!("solution {j} box[{d}][{e}] {kind}"), Box::new(move |v| set_str(v, &path, sv.clone()))));
                }
            }
            let c = q(s["center"][d].as_str().unwrap());
            for (kind, val) in [("+w/4", c.clone() + quarter.clone()), ("outside", lo.clone() - quarter.clone())] {
                let sv = qs(&val);
                let path = vec![K("solutions"), I(j), K("center"), I(d)];
                out.push((format!("solution {j} center[{d}] {kind}"), Box::new(move |v| set_str(v, &path, sv.clone()))));
            }
            for k in 0..4 {
                let path = vec![K("solutions"), I(j), K("precond"), I(d), I(k)];
                let orig_s = s["precond"][d][k].as_str().unwrap().to_string();
                let x = q(&orig_s);
                // A large relative change (x * 3/2 + 1/8): a small one is expected to survive.
                let big = x * BigRational::new(3.into(), 2.into()) + BigRational::new(1.into(), 8.into());
                let sv = qs(&big);
                out.push((format!("solution {j} precond[{d}][{k}] scaled"), Box::new(move |v| set_str(v, &path, sv.clone()))));
            }
        }
        let m = s["mirror"].as_u64().unwrap() as usize;
        for new in [(m + 1) % n, j, n] {
            if new != m {
                out.push((format!("solution {j} mirror {m}->{new}"), Box::new(move |v| v["solutions"][j]["mirror"] = json!(new))));
            }
        }
    }
    out.push(("solution dropped".into(), Box::new(|v| { v["solutions"].as_array_mut().unwrap().pop(); })));
    out.push(("solution duplicated".into(), Box::new(|v| { let a = v["solutions"].as_array_mut().unwrap(); let s = a[0].clone(); a.push(s); })));
    out
}

/// The box of every tree token (the range it acts on), by walking the preorder tree.
fn token_ranges(orig: &Value) -> Vec<Vec<(BigRational, BigRational)>> {
    let tree: Vec<&str> = orig["tree"].as_array().unwrap().iter().map(|t| t.as_str().unwrap()).collect();
    let dom: Vec<(BigRational, BigRational)> =
        (0..4).map(|d| (q(orig["domain"][d][0].as_str().unwrap()), q(orig["domain"][d][1].as_str().unwrap()))).collect();
    let mut ranges = vec![Vec::new(); tree.len()];
    let mut pos = 0usize;
    fn walk(tree: &[&str], pos: &mut usize, b: Vec<(BigRational, BigRational)>, ranges: &mut Vec<Vec<(BigRational, BigRational)>>) {
        let i = *pos;
        *pos += 1;
        ranges[i] = b.clone();
        if let Some(rest) = tree[i].strip_prefix('s') {
            let (d, v) = rest.split_once(':').unwrap();
            let d: usize = d.parse().unwrap();
            let v = q(v);
            let mut lo = b.clone();
            lo[d].1 = v.clone();
            let mut hi = b;
            hi[d].0 = v;
            walk(tree, pos, lo, ranges);
            walk(tree, pos, hi, ranges);
        }
    }
    walk(&tree, &mut pos, dom, &mut ranges);
    assert_eq!(pos, tree.len(), "the original tree is not a complete preorder tree");
    ranges
}

fn tree_mutants(orig: &Value, sample: usize) -> Vec<(String, Mutate)> {
    let tree: Vec<String> = orig["tree"].as_array().unwrap().iter().map(|t| t.as_str().unwrap().to_string()).collect();
    let nsol = orig["solutions"].as_array().unwrap().len();
    let ranges = token_ranges(orig);
    let n = tree.len();
    let mut out: Vec<(String, Mutate)> = Vec::new();
    // A deterministic spread of positions: i * n / sample, plus the first and the last token.
    let mut idx: Vec<usize> = (0..sample).map(|i| i * n / sample).collect();
    idx.push(n - 1);
    idx.dedup();
    for &i in &idx {
        let t = tree[i].clone();
        let set = |name: String, new: String, out: &mut Vec<(String, Mutate)>| {
            out.push((name, Box::new(move |v| v["tree"][i] = json!(new.clone()))));
        };
        match t.as_bytes()[0] {
            b's' => {
                let (d, val) = t[1..].split_once(':').unwrap();
                let dd: usize = d.parse().unwrap();
                let (lo, hi) = &ranges[i][dd];
                let inside = (lo.clone() + q(val)) / BigRational::from_integer(BigInt::from(2));
                set(format!("tree[{i}] {t} split moved inside"), format!("s{d}:{}", qs(&inside)), &mut out);
                set(format!("tree[{i}] {t} split moved outside"), format!("s{d}:{}", qs(&(hi.clone() + BigRational::from_integer(1.into())))), &mut out);
                set(format!("tree[{i}] {t} other unknown"), format!("s{}:{val}", (dd + 1) % 4), &mut out);
                set(format!("tree[{i}] {t} -> x4"), "x4".into(), &mut out);
            }
            b'x' | b'c' => {
                let e: usize = t[1..].parse().unwrap();
                let other_kind = if t.starts_with('x') { 'c' } else { 'x' };
                set(format!("tree[{i}] {t} kind changed"), format!("{other_kind}{e}"), &mut out);
                set(format!("tree[{i}] {t} equation changed"), format!("{}{}", &t[..1], (e + 1) % 5), &mut out);
                set(format!("tree[{i}] {t} equation out of range"), format!("{}9", &t[..1]), &mut out);
                set(format!("tree[{i}] {t} -> k0"), "k0".into(), &mut out);
            }
            b'k' => {
                let j: usize = t[1..].parse().unwrap();
                set(format!("tree[{i}] {t} covered index changed"), format!("k{}", (j + 1) % nsol), &mut out);
                set(format!("tree[{i}] {t} covered index out of range"), format!("k{nsol}"), &mut out);
                set(format!("tree[{i}] {t} -> x4"), "x4".into(), &mut out);
            }
            b'n' => {
                let entries: Vec<&str> = t[2..].split(',').collect();
                let mut changed: Vec<String> = entries.iter().map(|s| s.to_string()).collect();
                changed[0] = qs(&(-q(entries[0]) + BigRational::new(1.into(), 2.into())));
                set(format!("tree[{i}] n preconditioner changed"), format!("n:{}", changed.join(",")), &mut out);
                set(format!("tree[{i}] n -> x4"), "x4".into(), &mut out);
                set(format!("tree[{i}] n entry dropped"), format!("n:{}", entries[1..].join(",")), &mut out);
            }
            b'm' if t == "me" => {
                set(format!("tree[{i}] me -> m7"), "m7".into(), &mut out);
                set(format!("tree[{i}] me -> k0"), "k0".into(), &mut out);
            }
            b'm' => {
                let e: usize = t[1..].parse().unwrap();
                set(format!("tree[{i}] {t} equation changed"), format!("m{}", (e + 3) % 8), &mut out);
                set(format!("tree[{i}] {t} equation out of range"), "m9".into(), &mut out);
                set(format!("tree[{i}] {t} -> me"), "me".into(), &mut out);
                set(format!("tree[{i}] {t} -> x{e}"), format!("x{e}"), &mut out);
            }
            b'l' => {
                let j: usize = t[1..].parse().unwrap();
                set(format!("tree[{i}] {t} covered index changed"), format!("l{}", (j + 1) % nsol), &mut out);
                set(format!("tree[{i}] {t} covered index out of range"), format!("l{nsol}"), &mut out);
                set(format!("tree[{i}] {t} -> me"), "me".into(), &mut out);
            }
            b'p' => {
                let (row, body) = t[1..].split_once(':').unwrap();
                let r: usize = row.parse().unwrap();
                let entries: Vec<&str> = body.split(',').collect();
                let mut changed: Vec<String> = entries.iter().map(|s| s.to_string()).collect();
                changed[4] = qs(&(-q(entries[4]) + BigRational::new(1.into(), 2.into())));
                set(format!("tree[{i}] p preconditioner changed"), format!("p{row}:{}", changed.join(",")), &mut out);
                let mut moved: Vec<String> = entries.iter().map(|s| s.to_string()).collect();
                moved[0] = qs(&(q(entries[0]) + BigRational::from_integer(10.into())));
                set(format!("tree[{i}] p center moved outside"), format!("p{row}:{}", moved.join(",")), &mut out);
                set(format!("tree[{i}] p row changed"), format!("p{}:{body}", (r + 1) % 4), &mut out);
                set(format!("tree[{i}] p row out of range"), format!("p4:{body}"), &mut out);
                set(format!("tree[{i}] p entry dropped"), format!("p{row}:{}", entries[1..].join(",")), &mut out);
                set(format!("tree[{i}] p -> me"), "me".into(), &mut out);
            }
            b'q' => {
                let (e, body) = t[1..].split_once(':').unwrap();
                let entries: Vec<&str> = body.split(',').collect();
                let other = if e == "5" { "7" } else { "5" };
                set(format!("tree[{i}] q equation changed"), format!("q{other}:{body}"), &mut out);
                set(format!("tree[{i}] q equation out of range"), format!("q8:{body}"), &mut out);
                let mut moved: Vec<String> = entries.iter().map(|s| s.to_string()).collect();
                moved[1] = qs(&(q(entries[1]) + BigRational::from_integer(3.into())));
                set(format!("tree[{i}] q center moved outside"), format!("q{e}:{}", moved.join(",")), &mut out);
                set(format!("tree[{i}] q entry dropped"), format!("q{e}:{}", entries[1..].join(",")), &mut out);
                set(format!("tree[{i}] q -> me"), "me".into(), &mut out);
            }
            _ => panic!("unknown token {t}"),
        }
        out.push((format!("tree[{i}] {t} deleted"), Box::new(move |v| { v["tree"].as_array_mut().unwrap().remove(i); })));
        out.push((format!("tree[{i}] {t} duplicated"), Box::new(move |v| { let a = v["tree"].as_array_mut().unwrap(); let x = a[i].clone(); a.insert(i, x); })));
        if i + 1 < n && tree[i + 1] != t {
            out.push((format!("tree[{i}] {t} swapped with next"), Box::new(move |v| v["tree"].as_array_mut().unwrap().swap(i, i + 1))));
        }
    }
    out
}

struct Outcome {
    total: usize,
    killed: usize,
    survivors: Vec<String>,
    defects: Vec<String>,
}

fn run(name: &str, tree_sample: usize, solution_stride: usize) -> Outcome {
    let orig = load(name);
    let claim = claim_of(&orig).expect("original claim");
    verify_value(&orig).expect("the original certificate verifies");
    let mut ms = header_mutants(&orig);
    ms.extend(solution_mutants(&orig).into_iter().step_by(solution_stride));
    ms.extend(tree_mutants(&orig, tree_sample));
    let results: Vec<(String, Result<String, String>, bool)> = ms
        .par_iter()
        .map(|(desc, f)| {
            let mut v = orig.clone();
            f(&mut v);
            assert_ne!(v, orig, "mutant {desc} changed nothing");
            let same = claim_of(&v).as_ref() == Some(&claim);
            (desc.clone(), verify_value(&v).map_err(|e| e.to_string()), same)
        })
        .collect();
    let mut o = Outcome { total: results.len(), killed: 0, survivors: vec![], defects: vec![] };
    for (desc, r, same) in results {
        match r {
            Err(_) => o.killed += 1,
            Ok(summary) if same => o.survivors.push(format!("{desc}: {summary}")),
            Ok(summary) => o.defects.push(format!("{desc}: accepted with a different claim: {summary}")),
        }
    }
    eprintln!(
        "{name}: {} mutants, {} killed ({:.1}%), {} survivors proving the same claim, {} defects",
        o.total,
        o.killed,
        100.0 * o.killed as f64 / o.total as f64,
        o.survivors.len(),
        o.defects.len()
    );
    for s in &o.survivors {
        eprintln!("  survivor (same claim): {s}");
    }
    o
}

fn check(o: &Outcome) {
    assert!(o.defects.is_empty(), "accepted mutants with a different claim:\n{}", o.defects.join("\n"));
    // Survivors are legitimate only where a checker may accept a perturbed proof; header and
    // claim changes, out-of-range indices and deletions never are.
    for s in &o.survivors {
        let s = s.split(": DKP").next().unwrap();
        for never in ["claim", "rho", "om ", "schema", "out of range", "outside", "deleted", "dropped", "g ", "h "] {
            assert!(!s.starts_with(never) && !s.contains(&format!(" {never}")), "mutant should have been rejected: {s}");
        }
    }
    assert!(o.killed * 10 >= o.total * 8, "kill rate below 80%: {}/{}", o.killed, o.total);
}

#[test]
fn table1_om1_mutants_are_rejected_or_prove_the_same_claim() {
    check(&run("dkp_table1_om1.json", 30, 3));
}

#[test]
#[ignore = "full run: every solution mutant and 300 tree tokens, both OMs (minutes)"]
fn table1_full_mutation_run() {
    check(&run("dkp_table1_om1.json", 300, 1));
    check(&run("dkp_table1_om2.json", 300, 1));
}

/// Regression: a pose count that only matches the boxes modulo 2^64 (`poses * 2` wraps) must be
/// rejected, not accepted (release build) or panic (debug build).
/// Defect in `src/verify/dkp.rs`, `verify_certificate`: `cert.claim.poses * 2 != n` overflows.
#[test]
fn pose_count_wrapping_modulo_2_pow_64_is_rejected() {
    let mut v = load("dkp_table1_om1.json");
    let n = v["claim"]["real_solutions"].as_u64().unwrap();
    v["claim"]["poses"] = json!(n / 2 + (1u64 << 63));
    let r = std::panic::catch_unwind(|| verify_value(&v));
    match r {
        Ok(Err(_)) => {}
        Ok(Ok(s)) => panic!("accepted a claim of {} poses: {s}", n / 2 + (1u64 << 63)),
        Err(_) => panic!("the checker panicked on a huge pose count"),
    }
}
