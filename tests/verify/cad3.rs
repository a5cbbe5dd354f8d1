//! The `rps3/cad/3` checker (src/verify/cad3.rs) on a decomposition built here (OM2, box
//! rho1 in [2, 5/2], rho2, rho3 in [1, 5]): the honest certificate is accepted, and every
//! tampered copy (a moved or dropped critical value, a dropped cell, a changed count, a false
//! adjacency, a wrong projection summary, a sample outside its sector, merged regions, a count
//! carried over a section adjacency, an unknown field) is refused with its reason.
use rps3::cad::cad3d::{decompose3, Cad3Spec};
use rps3::cad::doc3d::cad3_document;
use rps3::robot::Om;
use rps3::verify::{verify_value, VerifyError};
use rug::Rational;
use serde_json::Value;
use std::sync::OnceLock;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn doc() -> &'static Value {
    static D: OnceLock<Value> = OnceLock::new();
    D.get_or_init(|| {
        let spec = Cad3Spec {
            om: Om::Two,
            design: rps3::robot::Design::unit(),
            bbox: [q(2, 1), q(5, 2), q(1, 1), q(5, 1), q(1, 1), q(5, 1)],
            budget: std::time::Duration::from_secs(120),
            tries: 3,
            progress: false,
        };
        let cad = decompose3(&spec).unwrap_or_else(|e| panic!("3D decomposition failed: {e:?}"));
        assert!(cad.undecided().is_empty());
        serde_json::from_str(&serde_json::to_string(&cad3_document(&cad).unwrap()).unwrap()).unwrap()
    })
}

fn refused(v: &Value, expect: &str) {
    match verify_value(v) {
        Ok(s) => panic!("a tampered certificate was accepted ({expect}): {s}"),
        Err(VerifyError::Invalid(m)) | Err(VerifyError::Malformed(m)) => assert!(m.contains(expect), "expected {expect:?}, got {m:?}"),
    }
}

#[test]
fn honest_certificate_is_accepted_with_its_claims() {
    let s = verify_value(doc()).expect("the honest certificate verifies");
    let d = doc();
    let n = d["cells"].as_array().unwrap().len();
    assert!(s.contains(&format!("{n} open cells ({n} certified, 0 undecided)")), "{s}");
    assert!(s.contains("with 0 poses") && s.contains("with 4 poses") && s.contains("with 8 poses"), "{s}");
    assert!(!d["critical"].as_array().unwrap().is_empty());
}

#[test]
fn moved_or_dropped_critical_values_are_refused() {
    let d = doc();
    // move the isolating interval off its root (to just above it)
    let mut bad = d.clone();
    let hi: Rational = d["critical"][0]["hi"].as_str().unwrap().parse().unwrap();
    bad["critical"][0]["lo"] = Value::String(hi.to_string());
    bad["critical"][0]["hi"] = Value::String(Rational::from(&hi + q(1, 1_000_000)).to_string());
    refused(&bad, "critical value 0");
    // drop the first critical value and its sector: the basis root is then unlisted
    let mut bad = d.clone();
    bad["critical"].as_array_mut().unwrap().remove(0);
    bad["sectors"].as_array_mut().unwrap().remove(1);
    refused(&bad, "");
    // a basis polynomial changed: a level-1 polynomial is no longer a product of the basis
    let mut bad = d.clone();
    let c0: rug::Integer = bad["critical_basis"][0][0].as_str().unwrap().parse::<rug::Integer>().unwrap() + 1u32;
    bad["critical_basis"][0][0] = Value::String(c0.to_string());
    refused(&bad, "");
}

#[test]
fn dropped_cell_and_changed_count_are_refused() {
    let d = doc();
    let mut bad = d.clone();
    bad["cells"].as_array_mut().unwrap().pop();
    refused(&bad, "cells listed");
    // the 3D cell's count against its slice's certified count
    let mut bad = d.clone();
    let c = bad["cells"][0]["count"].as_u64().unwrap();
    bad["cells"][0]["count"] = Value::from(if c == 4 { 8 } else { 4 });
    refused(&bad, "cell 0");
    // the count inside the embedded slice, against its DKP certificate
    let mut bad = d.clone();
    let cell = &mut bad["sectors"][0]["slice"]["cells"][0];
    let c = cell["count"].as_u64().unwrap();
    cell["count"] = Value::from(if c == 4 { 8 } else { 4 });
    refused(&bad, "sector 0 slice");
}

#[test]
fn false_adjacencies_and_regions_are_refused() {
    let d = doc();
    let adjs = d["adjacencies"].as_array().unwrap();
    let k = adjs.iter().position(|a| a["kind"] == "segment").expect("a segment adjacency");
    // a segment claimed to end in another cell of the right sector
    let mut bad = d.clone();
    let b = bad["adjacencies"][k]["cells"][1].as_u64().unwrap();
    let other = if b > 0 && d["cells"][(b - 1) as usize]["sector"] == d["cells"][b as usize]["sector"] { b - 1 } else { b + 1 };
    bad["adjacencies"][k]["cells"][1] = Value::from(other);
    refused(&bad, &format!("adjacency {k}"));
    // a segment moved to other end points of u1
    let mut bad = d.clone();
    bad["adjacencies"][k]["u1"][0] = Value::String("5".into());
    refused(&bad, &format!("adjacency {k}"));
    // two regions of different counts merged
    let mut bad = d.clone();
    let regions = bad["regions"].as_array_mut().unwrap();
    let moved: Vec<Value> = regions[1]["cells"].as_array().unwrap().clone();
    regions[0]["cells"].as_array_mut().unwrap().extend(moved);
    regions.remove(1);
    for (i, r) in regions.iter_mut().enumerate() {
        r["id"] = Value::from(i);
    }
    refused(&bad, "region 0");
}

#[test]
fn carried_count_needs_a_dv_free_adjacency() {
    let d = doc();
    // take a section adjacency (across the DV) of sector 0 and claim its second cell's count
    // comes from the first: refused, a section adjacency crosses the DV
    let adjs = d["adjacencies"].as_array().unwrap();
    let k = adjs
        .iter()
        .position(|a| {
            a["kind"] == "slice" && {
                let s = a["sector"].as_u64().unwrap() as usize;
                let i = a["slice_adjacency"].as_u64().unwrap() as usize;
                d["sectors"][s]["slice"]["adjacencies"][i]["kind"] == "section"
            }
        })
        .expect("a section adjacency");
    let [a, b] = [adjs[k]["cells"][0].as_u64().unwrap() as usize, adjs[k]["cells"][1].as_u64().unwrap() as usize];
    let mut bad = d.clone();
    let sector = bad["cells"][b]["sector"].as_u64().unwrap() as usize;
    let sc = bad["cells"][b]["slice_cell"].as_u64().unwrap() as usize;
    // the slice cell loses its certificate (undecided), the 3D cell claims the neighbour's count
    bad["sectors"][sector]["slice"]["cells"][sc]["count"] = Value::Null;
    bad["sectors"][sector]["slice"]["cells"][sc].as_object_mut().unwrap().remove("certificate");
    bad["cells"][b]["count"] = d["cells"][a]["count"].clone();
    bad["cells"][b]["count_via"] = Value::from(k);
    refused(&bad, &format!("cell {b}"));
}

#[test]
fn wrong_projection_summary_sample_and_fields_are_refused() {
    let d = doc();
    let mut bad = d.clone();
    bad["projection"]["level1_degrees"].as_array_mut().unwrap().pop();
    refused(&bad, "projection");
    // a level-2 factor dropped: the recomputed u3-projection is no longer their product
    let mut bad = d.clone();
    bad["projection"]["level2"].as_array_mut().unwrap().pop();
    refused(&bad, "projection");
    // a foreign level-2 polynomial added
    let mut bad = d.clone();
    bad["projection"]["level2"].as_array_mut().unwrap().push(Value::String("u1 - 7*u2 + 1".into()));
    refused(&bad, "projection.level2");
    let mut bad = d.clone();
    bad["sectors"][0]["sample_rho1"] = Value::String("1".into());
    refused(&bad, "sector 0");
    let mut bad = d.clone();
    bad["comment"] = Value::String("trust me".into());
    refused(&bad, "unknown field");
    let mut bad = d.clone();
    bad["om"] = Value::from(1);
    refused(&bad, "");
}

/// Indices out of range and huge numbers anywhere they are read are refused, never a panic.
#[test]
fn out_of_range_indices_are_refused_without_panic() {
    let d = doc();
    let k = d["adjacencies"].as_array().unwrap().iter().position(|a| a["kind"] == "slice").expect("a slice adjacency");
    let cases: Vec<(&str, Box<dyn Fn(&mut Value)>)> = vec![
        ("critical value 0", Box::new(|v: &mut Value| v["critical"][0]["basis"] = Value::from(999))),
        ("cell 0", Box::new(|v: &mut Value| v["cells"][0]["sector"] = Value::from(99_999))),
        ("cell 0", Box::new(|v: &mut Value| v["cells"][0]["slice_cell"] = Value::from(u64::MAX))),
        ("sector 0", Box::new(|v: &mut Value| v["sectors"][0]["first_cell"] = Value::from(u64::MAX))),
        ("", Box::new(move |v: &mut Value| v["adjacencies"][k]["slice_adjacency"] = Value::from(99_999))),
        ("", Box::new(move |v: &mut Value| v["adjacencies"][k]["sector"] = Value::from(99_999))),
        ("", Box::new(|v: &mut Value| v["cells"][0]["count_via"] = Value::from(99_999))),
        ("", Box::new(|v: &mut Value| v["regions"][0]["cells"][0] = Value::from(99_999))),
        ("", Box::new(|v: &mut Value| v["critical"][0]["hi"] = Value::String(format!("1{}", "0".repeat(390))))),
    ];
    for (expect, mutate) in cases {
        let mut bad = d.clone();
        mutate(&mut bad);
        refused(&bad, expect);
    }
}

/// A line adjacency (an oblique DV-free segment across a critical value) is checked like a
/// segment: a segment written as a line is accepted; a line to a cell of another count (it
/// must cross the DV), a line whose ends are not in the cells it names, and a line off the
/// sector samples are refused.
#[test]
fn line_adjacencies_are_checked() {
    let d = doc();
    let adjs = d["adjacencies"].as_array().unwrap();
    let k = adjs.iter().position(|a| a["kind"] == "segment").expect("a segment adjacency");
    let seg = &adjs[k];
    let as_line = |to: [Value; 2], cells: [Value; 2]| -> Value {
        serde_json::json!({
            "kind": "line", "cells": cells, "critical": seg["critical"], "u1": seg["u1"],
            "from": [seg["u2"], seg["u3"]], "to": to,
        })
    };
    let cells = [seg["cells"][0].clone(), seg["cells"][1].clone()];
    let mut ok = d.clone();
    ok["adjacencies"][k] = as_line([seg["u2"].clone(), seg["u3"].clone()], cells.clone());
    verify_value(&ok).expect("a DV-free segment written as a line is accepted");
    // the far end moved to the sample of a cell of the next sector with another count
    let b = seg["cells"][1].as_u64().unwrap() as usize;
    let sector = d["cells"][b]["sector"].clone();
    let n = d["cells"][b]["count"].clone();
    let other = d["cells"].as_array().unwrap().iter().find(|c| c["sector"] == sector && c["count"] != n).expect("a cell of another count");
    let sq = |s: &Value| -> Value {
        let r: Rational = s.as_str().unwrap().parse().unwrap();
        Value::String(Rational::from(&r * &r).to_string())
    };
    let to = [sq(&other["sample"][1]), sq(&other["sample"][2])];
    let mut bad = d.clone();
    bad["adjacencies"][k] = as_line(to.clone(), [cells[0].clone(), other["id"].clone()]);
    refused(&bad, &format!("adjacency {k}: the line meets the DV"));
    // the honest end, the wrong cell named
    let mut bad = d.clone();
    bad["adjacencies"][k] = as_line([seg["u2"].clone(), seg["u3"].clone()], [cells[0].clone(), other["id"].clone()]);
    refused(&bad, &format!("adjacency {k}: its ends are not in cells"));
    // off the sector samples
    let mut bad = ok.clone();
    bad["adjacencies"][k]["u1"][1] = Value::String("7".into());
    refused(&bad, &format!("adjacency {k}"));
}
