//! Hand-made slice and DV certificates with false claims that are structurally valid: each must
//! be refused (issue: "the slice checker accepts a false decomposition"). The sources are the
//! committed certificates; every forgery keeps the JSON shape the checker expects, so a refusal
//! comes from a failed proof step or a named limit, never from a parse accident.
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rps3::verify::{verify_file, verify_value, VerifyError};
use rug::Rational;
use serde_json::{json, Value};
use std::time::Instant;

fn cert(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(name);
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

fn slice(om: u8) -> Value {
    cert(&format!("slice_rho1_3_om{om}.json"))
}

fn invalid(r: Result<String, VerifyError>, why: &str) {
    match r {
        Err(VerifyError::Invalid(m)) => assert!(m.contains(why), "refused, but for {m:?} (expected {why:?})"),
        other => panic!("expected Invalid({why:?}), got {other:?}"),
    }
}

fn malformed(r: Result<String, VerifyError>, why: &str) {
    match r {
        Err(VerifyError::Malformed(m)) => assert!(m.contains(why), "refused, but for {m:?} (expected {why:?})"),
        other => panic!("expected Malformed({why:?}), got {other:?}"),
    }
}

#[test]
fn committed_slices_verify_with_their_embedded_dv_certificate() {
    for om in [1, 2] {
        let s = verify_value(&slice(om)).unwrap_or_else(|e| panic!("OM{om}: {e}"));
        assert!(s.contains("DV from its verified certificate") && s.contains("g = 1, h = 1"), "{s}");
    }
}

/// The forgery: the DV replaced by `u3 + 1` (no root in the box), one column, one cell
/// whose sample (3, 5/2, 3) carries a genuine DKP certificate with 8 poses, one region. Before
/// the fix `rps3 verify` printed "valid: ... 1 regions (1 with 8 poses)" and `rps3 locate`
/// answered 8 poses at (3, 0.04, 4), where the true count is 0.
fn fake_dv_slice() -> Value {
    let rho = [Rational::from(3), Rational::from((5, 2)), Rational::from(3)];
    let out = solve_om(&Design::unit(), Om::One, &rho, &SolveOptions::default());
    assert_eq!(out.status, Status::Certified);
    assert_eq!(out.real_solutions, 16, "(3, 5/2, 3) has 8 OM1 poses");
    let dkp = serde_json::to_value(out.certificate.expect("a certificate")).unwrap();
    let mut v = slice(1);
    let o = v.as_object_mut().unwrap();
    o.remove("dv_certificate");
    o.insert("dv".into(), json!("u3 + 1"));
    o.insert("slice_poly".into(), json!("u3 + 1"));
    o.insert("projection".into(), json!("1"));
    o.insert("critical".into(), json!([]));
    o.insert("columns".into(), json!([{"id": 0, "sample_rho": "5/2", "sections": [], "cells": [0]}]));
    o.insert("cells".into(), json!([{"id": 0, "sample": ["5/2", "3"], "count": 8, "certificate": dkp}]));
    o.insert("adjacencies".into(), json!([]));
    o.insert("regions".into(), json!([{"id": 0, "count": 8, "cells": [0]}]));
    v
}

#[test]
fn fake_dv_slice_is_refused() {
    // without a DV certificate
    malformed(verify_value(&fake_dv_slice()), "no dv_certificate");
    // with the genuine DV certificate but its polynomial replaced: the DV checker refuses it
    let mut v = fake_dv_slice();
    let mut dvc = cert("dv_om1.json");
    dvc["poly"] = json!("u3 + 1");
    dvc["factors"] = json!(["u3 + 1"]);
    v["dv_certificate"] = dvc;
    assert!(verify_value(&v).is_err());
    // with the genuine DV certificate kept: slice_poly is not its restriction
    let mut v = fake_dv_slice();
    v["dv_certificate"] = cert("dv_om1.json");
    invalid(verify_value(&v), "slice_poly is not the square-free part");
}

#[test]
fn locate_refuses_the_fake_dv_slice() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("fake.json");
    std::fs::write(&p, serde_json::to_string(&fake_dv_slice()).unwrap()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
        .args(["locate", "--om", "1", "--rho", "3,0.04,4", "--decomposition"])
        .arg(&p)
        .output()
        .unwrap();
    assert_ne!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).is_empty(), "no answer is printed");
}

#[test]
fn dv_certificate_of_the_other_mode_or_design_is_refused() {
    // the OM2 DV in the OM1 slice
    let mut v = slice(1);
    v["dv_certificate"] = cert("dv_om2.json");
    invalid(verify_value(&v), "another operation mode");
    // the slice relabelled as another design: its DV certificate and cells are of g = h = 1
    let mut v = slice(1);
    v["g"] = json!("2");
    invalid(verify_value(&v), "another design");
    // both relabelled: the DV checker rebuilds the model of g = 2 and its proof fails
    let mut v = slice(1);
    v["g"] = json!("2");
    v["dv_certificate"]["g"] = json!("2");
    assert!(verify_value(&v).is_err());
    // the mode relabelled
    let mut v = slice(1);
    v["om"] = json!(2);
    invalid(verify_value(&v), "another operation mode");
}

#[test]
fn dropped_or_changed_parts_are_refused() {
    let base = slice(1);
    // a dropped region
    let mut v = base.clone();
    v["regions"].as_array_mut().unwrap().pop();
    invalid(verify_value(&v), "in no region");
    // a dropped cell (the last): its column lists it
    let mut v = base.clone();
    v["cells"].as_array_mut().unwrap().pop();
    assert!(matches!(verify_value(&v), Err(VerifyError::Invalid(_))));
    // a moved critical value: the next isolating interval shifted onto the previous one
    let mut v = base.clone();
    let c1 = v["critical"][1].clone();
    v["critical"][0] = c1;
    invalid(verify_value(&v), "critical value");
    // a changed count with the region relabelled to match
    let mut v = base.clone();
    let cell = v["regions"][0]["cells"][0].as_u64().unwrap() as usize;
    let n = v["cells"][cell]["count"].as_u64().unwrap();
    v["cells"][cell]["count"] = json!(n + 4);
    v["regions"][0]["count"] = json!(n + 4);
    invalid(verify_value(&v), "is not the DKP certificate's");
    // a DKP certificate reused from another cell (another joint position)
    let mut v = base.clone();
    let other = v["cells"][1]["certificate"].clone();
    v["cells"][0]["certificate"] = other;
    invalid(verify_value(&v), "not at the cell's sample");
    // a false adjacency: a section adjacency between non-consecutive cells of a column
    let mut v = base.clone();
    let col = v["columns"].as_array().unwrap().iter().position(|c| c["cells"].as_array().unwrap().len() >= 3).unwrap();
    let ids = v["columns"][col]["cells"].clone();
    let k = v["adjacencies"].as_array().unwrap().iter().position(|a| a["kind"] == "section").unwrap();
    v["adjacencies"][k] = json!({"kind": "section", "cells": [ids[0], ids[2]], "column": col, "section": 0});
    invalid(verify_value(&v), "not consecutive");
    // the projection text (which rps3 locate reads) changed
    let mut v = base.clone();
    let p = v["projection"].as_str().unwrap().to_string();
    v["projection"] = json!(format!("{p} + 1"));
    invalid(verify_value(&v), "projection");
}

#[test]
fn resource_limits_refuse_quickly() {
    // (u1 + 1e1000)^1000 is 125 bytes and asks for 3.3 million-bit coefficients
    let mut dv = cert("dv_om1.json");
    dv["poly"] = json!("(u1+1e1000)^1000");
    let t = Instant::now();
    malformed(verify_value(&dv), "expansion too large");
    let mut v = slice(1);
    v["slice_poly"] = json!("(u2+1e1000)^1000");
    malformed(verify_value(&v), "expansion too large");
    // a smaller power parses, and the coefficient limit refuses it
    let mut dv = cert("dv_om1.json");
    dv["poly"] = json!("(u1+1e1000)^20");
    malformed(verify_value(&dv), "bits, above the limit");
    assert!(t.elapsed().as_secs() < 60, "the refusals are fast (measured: milliseconds)");
    // a fixed length with huge numbers
    let mut v = slice(1);
    v["rho1"] = json!(format!("3{}1/1{}", "0".repeat(58), "0".repeat(59)));
    malformed(verify_value(&v), "limit of 128 bits");
    // a number of more than 400 digits anywhere
    let mut v = slice(1);
    v["cells"][0]["sample"][1] = json!("1".repeat(401));
    malformed(verify_value(&v), "digits");
    // a sample of 200 digits (under the digit limit, over the slice checker's 512 bits)
    let mut v = slice(1);
    v["columns"][0]["sample_rho"] = json!(format!("1{}1/1{}", "0".repeat(198), "0".repeat(199)));
    malformed(verify_value(&v), "more than 512 bits");
    // adjacencies repeated beyond the limit per cell
    let mut v = slice(1);
    let a = v["adjacencies"][0].clone();
    let n = v["cells"].as_array().unwrap().len() * 4 + 1;
    v["adjacencies"] = Value::Array(vec![a; n]);
    malformed(verify_value(&v), "adjacencies: above the limit");
    // DV witness lists beyond the limit
    let mut dv = cert("dv_om1.json");
    let p = dv["checks"]["membership"]["dominant"]["primes"][0].clone();
    dv["checks"]["membership"]["dominant"]["primes"] = Value::Array(vec![p; 65]);
    malformed(verify_value(&dv), "above the limit of 64");
}

#[test]
fn strict_reading_refuses_duplicate_keys_and_wrapped_modes() {
    let dir = tempfile::tempdir().unwrap();
    // two "om" keys: a reader of the file could see the other one
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs/dv_om1.json")).unwrap();
    let dup = text.replacen("\"om\": 1", "\"om\": 2, \"om\": 1", 1);
    assert_ne!(dup, text, "the source has an \"om\": 1 field");
    let p = dir.path().join("dup.json");
    std::fs::write(&p, dup).unwrap();
    malformed(verify_file(&p), "duplicate key \"om\"");
    // om 257 (was read as 1 through `as u8`) and 258
    for om in [257u64, 258, 0] {
        let mut dv = cert("dv_om1.json");
        dv["om"] = json!(om);
        malformed(verify_value(&dv), "om must be the integer 1 or 2");
        let mut s = slice(1);
        s["om"] = json!(om);
        malformed(verify_value(&s), "om must be the integer 1 or 2");
    }
    // a DV certificate relabelled as another design is rebuilt for that design and fails
    let mut dv = cert("dv_om1.json");
    dv["h"] = json!("2");
    assert!(verify_value(&dv).is_err());
    // no design at all
    let mut dv = cert("dv_om1.json");
    dv.as_object_mut().unwrap().remove("g");
    malformed(verify_value(&dv), "missing field \"g\"");
}

#[test]
fn swapped_free_variables_are_refused() {
    // `rps3 locate` reads the coordinates' names from `vars`: swapped, it would answer for
    // (rho3, rho2) instead of (rho2, rho3).
    let mut v = slice(1);
    v["vars"] = json!(["u3", "u2"]);
    invalid(verify_value(&v), "vars must be");
}
