//! Hand-made aspects certificates with false claims that are structurally valid: each must be
//! refused, with the reason (issue 20). The committed chart certificates are the starting
//! point; each case changes one thing. Files go through `verify::verify_file` (strict JSON and
//! the input limits), as `rps3 verify` reads them.

use rps3::robot::{Design, Om};
use rps3::verify::aspects::*;
use rps3::verify::{verify_file, VerifyError};
use serde_json::{json, Value};
use std::path::PathBuf;

fn committed(om: u8) -> Value {
    let path = format!("{}/certs/aspects_om{om}_chart.json", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A scratch file for one case (removed by the caller's `Scratch` at the end of the test).
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("rps3_adv_aspects_{}_{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }
    fn write_text(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
    fn verify(&self, name: &str, v: &Value) -> Result<String, VerifyError> {
        verify_file(&self.write_text(name, &serde_json::to_string(v).unwrap()))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn invalid(r: &Result<String, VerifyError>, why: &str) {
    match r {
        Err(VerifyError::Invalid(m)) => assert!(m.contains(why), "refused, but not because {why:?}: {m}"),
        other => panic!("expected invalid ({why}), got {other:?}"),
    }
}

fn malformed(r: &Result<String, VerifyError>, why: &str) {
    match r {
        Err(VerifyError::Malformed(m)) => assert!(m.contains(why), "refused, but not because {why:?}: {m}"),
        other => panic!("expected malformed ({why}), got {other:?}"),
    }
}

/// The first leaf code `from` (a whole leaf: not part of an `m`/`f` code) in any tree, replaced.
fn replace_leaf(v: &Value, from: char, to: &str) -> Value {
    let mut w = v.clone();
    for t in 0..CUBE_TREES {
        let s = v["trees"][t].as_str().unwrap();
        let b = s.as_bytes();
        let mut i = 0;
        while i < b.len() {
            match b[i] {
                b'm' | b'f' => i += 3,
                c if c as char == from => {
                    let mut n = s.to_string();
                    n.replace_range(i..i + 1, to);
                    w["trees"][t] = json!(n);
                    return w;
                }
                _ => i += 1,
            }
        }
    }
    panic!("no {from} leaf");
}

#[test]
fn the_committed_certificates_verify_and_state_mode_and_design() {
    let s = Scratch::new("ok");
    for om in [1u8, 2] {
        let v = committed(om);
        let text = s.verify("ok.json", &v).unwrap();
        assert!(text.contains(&format!("aspects OM{om} (g = 1, h = 1)")), "{text}");
        assert!(text.contains(&format!("at most {}", v["claim"]["at_most"])), "{text}");
    }
}

#[test]
fn a_lowered_upper_bound_is_refused() {
    let s = Scratch::new("lowered");
    for (om, lower) in [(1u8, 9u64), (2, 3)] {
        let mut v = committed(om);
        assert!(v["claim"]["at_most"].as_u64().unwrap() > lower);
        v["claim"]["at_most"] = json!(lower);
        invalid(&s.verify("lowered.json", &v), "classes of joined pieces");
        // The same with the listed classes cut to match the claim: still the cover's count.
        let classes = v["classes"].as_array().unwrap()[..lower as usize].to_vec();
        v["classes"] = json!(classes);
        invalid(&s.verify("lowered.json", &v), &format!("the claim says {lower}"));
    }
}

#[test]
fn a_dropped_or_merged_class_is_refused() {
    let s = Scratch::new("classes");
    let v = committed(2);
    // Dropped from the list only (the claim unchanged): the list must be the cover's.
    let mut w = v.clone();
    w["classes"].as_array_mut().unwrap().pop();
    invalid(&s.verify("dropped.json", &w), "classes: the listed classes are not those of the cover");
    // Two classes of one sign merged (as if two non-adjacent leaves were joined), bound lowered.
    let mut w = v.clone();
    let mut cl = v["classes"].as_array().unwrap().clone();
    let sign = cl[0]["sign"].clone();
    let j = (1..cl.len()).find(|&j| cl[j]["sign"] == sign).expect("two classes of one sign");
    let merged = cl[0]["pieces"].as_u64().unwrap() + cl[j]["pieces"].as_u64().unwrap();
    cl[0]["pieces"] = json!(merged);
    cl.remove(j);
    w["claim"]["at_most"] = json!(cl.len());
    w["classes"] = json!(cl);
    invalid(&s.verify("merged.json", &w), "classes of joined pieces");
    // A class's sample moved to another leaf of the same sign.
    let mut w = v.clone();
    w["classes"][0]["leaf"] = json!([0, 1]);
    invalid(&s.verify("moved.json", &w), "classes: the listed classes are not those of the cover");
}

#[test]
fn pieces_are_joined_only_across_adjacent_boxes() {
    // The slab of the top face split in z into four slabs [-8, -4], [-4, 0], [0, 4], [4, 8];
    // every other tree one C leaf (C leaves carry no pieces). With P, C, C, P the two P slabs
    // are not adjacent: no sample of one lies in the other, so they are two classes, and a
    // claim joining them is refused by the count. With P, P, P, P the chain joins them.
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let classes = |slab: &str| {
        let trees: Vec<Tree> = (0..CUBE_TREES)
            .map(|t| {
                let (l, h) = cube_root(t);
                Tree::parse_cube(if t == 0 { slab } else { "C" }, l, h).unwrap()
            })
            .collect();
        let mono: Vec<Vec<Option<i8>>> = trees.iter().map(|t| vec![None; t.leaves.len()]).collect();
        join_cube(&cp, &trees, &mono).expect("joins only, no leaf checks").classes.len()
    };
    assert_eq!(classes("ZZPCZCP"), 2);
    assert_eq!(classes("ZZPPZPP"), 1);
}

#[test]
fn a_flipped_leaf_sign_is_refused() {
    let s = Scratch::new("flip");
    for om in [1u8, 2] {
        let v = committed(om);
        invalid(&s.verify("pn.json", &replace_leaf(&v, 'P', "N")), "sign not proven on a P/N leaf");
        invalid(&s.verify("np.json", &replace_leaf(&v, 'N', "P")), "sign not proven on a P/N leaf");
    }
}

#[test]
fn a_changed_mode_is_refused() {
    let s = Scratch::new("mode");
    for (om, other) in [(1u8, 2u8), (2, 1)] {
        let mut v = committed(om);
        v["om"] = json!(other);
        let r = s.verify("mode.json", &v);
        assert!(matches!(r, Err(VerifyError::Invalid(_))), "OM{om} certificate as OM{other}: {r:?}");
    }
    // Out-of-range and wrapped modes are malformed.
    for bad in [json!(0), json!(3), json!(257), json!("1"), json!(1.0)] {
        let mut v = committed(1);
        v["om"] = bad.clone();
        malformed(&s.verify("mode.json", &v), "om must be the integer 1 or 2");
    }
}

#[test]
fn a_changed_design_is_refused() {
    let s = Scratch::new("design");
    for (k, val) in [("g", "2"), ("h", "3/2"), ("g", "1000001/1000000")] {
        let mut v = committed(2);
        v[k] = json!(val);
        let r = s.verify("design.json", &v);
        assert!(matches!(r, Err(VerifyError::Invalid(_))), "{k} = {val}: {r:?}");
    }
    // Not exact rationals written as strings, or not positive: malformed.
    for (k, val) in [("g", json!(1)), ("h", json!("0")), ("g", json!("-1")), ("h", json!("1.5.2"))] {
        let mut v = committed(1);
        v[k] = val.clone();
        let r = s.verify("design.json", &v);
        assert!(matches!(r, Err(VerifyError::Malformed(_))), "{k} = {val}: {r:?}");
    }
    // The same design written otherwise is the same design.
    let mut v = committed(2);
    v["g"] = json!("2/2");
    assert!(s.verify("design.json", &v).unwrap().contains("g = 1, h = 1"));
}

#[test]
fn duplicate_keys_and_unknown_fields_are_refused() {
    let s = Scratch::new("dup");
    let text = serde_json::to_string(&committed(2)).unwrap();
    // A second "claim" after the real one: a reader would see one of them.
    let dup = format!("{},\"claim\":{{\"at_most\":2}}}}", &text[..text.len() - 1]);
    malformed(&verify_file(&s.write_text("dup.json", &dup)), "duplicate key");
    let dup_om = text.replacen("\"om\":2", "\"om\":2,\"om\":1", 1);
    assert_ne!(dup_om, text);
    malformed(&verify_file(&s.write_text("dup_om.json", &dup_om)), "duplicate key");
    // A field the checker would not read, or a claim with more than the bound.
    let mut v = committed(2);
    v["joins"] = json!([[0, 1]]);
    malformed(&s.verify("extra.json", &v), "unknown field `joins`");
    let mut v = committed(2);
    v["claim"]["exactly"] = json!(4);
    malformed(&s.verify("claim.json", &v), "unknown field `exactly`");
    let mut v = committed(2);
    v["coordinates"] = json!("stereographic chart");
    malformed(&s.verify("coords.json", &v), "coordinates");
}

#[test]
fn limits_are_refused_with_their_name() {
    let s = Scratch::new("limits");
    let base = committed(2);
    // More than MAX_LEAVES leaves (a full S tree of depth 6 has 8^6 = 262 144 leaves; about
    // 300 KB).
    fn full(depth: u32) -> String {
        if depth == 0 { "P".into() } else { format!("S{}", full(depth - 1).repeat(8)) }
    }
    let big = full(6);
    assert!(big.len() < 1 << 20);
    let mut v = base.clone();
    v["trees"][0] = json!(big);
    malformed(&s.verify("leaves.json", &v), "MAX_LEAVES");
    // Deeper than MAX_DEPTH.
    let mut deep = "Z".repeat(45);
    deep.push_str(&"P".repeat(46));
    let mut v = base.clone();
    v["trees"][0] = json!(deep);
    malformed(&s.verify("deep.json", &v), "MAX_DEPTH");
    // A claim beyond any cover.
    let mut v = base.clone();
    v["claim"]["at_most"] = json!(u64::MAX);
    malformed(&s.verify("claim.json", &v), "at_most must be an integer");
    // The work limits, through the same leaf checks with a small budget: the refusal names the
    // limit and is malformed (exit 2), not a failed check.
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| {
        let (l, h) = cube_root(t);
        Tree::parse_cube(base["trees"][t].as_str().unwrap(), l, h).unwrap()
    }).collect();
    let r = check_cube_cover_within(&cp, &trees, &WorkBudget::new(100_000, u64::MAX));
    assert!(matches!(&r, Err(LeafError::Limit(m)) if m.contains("MAX_LEAF_WORK")), "{:?}", r.err());
    let r = check_cube_cover_within(&cp, &trees, &WorkBudget::new(u64::MAX, 50_000_000));
    assert!(matches!(&r, Err(LeafError::Limit(m)) if m.contains("MAX_WORK")), "{:?}", r.err());
    let e: VerifyError = r.err().unwrap().into();
    assert!(matches!(e, VerifyError::Malformed(_)));
    // With the real limits the same trees pass, well within them.
    let rep = check_cube_cover(&cp, &trees).unwrap();
    assert!(rep.work[0] < MAX_WORK / 2 && rep.work[1] < MAX_LEAF_WORK / 2, "{:?}", rep.work);
}

#[test]
fn upper_bound_of_another_mode_or_design_is_not_paired_with_the_lower_bound() {
    // `rps3 aspects --upper-bound FILE` pairs the file's bound with the g = h = 1 lower bound of
    // --om: a file of another design or mode is refused (exit 2) before it is checked.
    let s = Scratch::new("upper");
    let run = |om: &str, file: &PathBuf| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3")).args(["aspects", "--om", om, "--upper-bound"]).arg(file).output().unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stderr).to_string())
    };
    let mut v = committed(2);
    v["h"] = json!("3/2");
    let (code, err) = run("2", &s.write_text("design.json", &serde_json::to_string(&v).unwrap()));
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("OM2 with g = 1, h = 3/2") && err.lines().count() == 1, "{err}");
    let (code, err) = run("1", &s.write_text("mode.json", &serde_json::to_string(&committed(2)).unwrap()));
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("not of OM1"), "{err}");
    let dup = serde_json::to_string(&committed(2)).unwrap().replacen("\"om\":2", "\"om\":2,\"om\":1", 1);
    let (code, err) = run("2", &s.write_text("dup.json", &dup));
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("duplicate key"), "{err}");
}
