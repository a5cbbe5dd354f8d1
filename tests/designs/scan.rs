//! `rps3 design-scan` (issue 16, item 4) as a user runs it.
//!
//! Claims tested: every scanned DV is proven and its slices fully certified; the exact DV
//! identities the scan reports hold and are found (OM2 at h/g = r has OM2's DV at 2 - r, and OM1's
//! at r - 2: found at 1/4 <-> 7/4 and 5/2 <-> 1/2); each design has a certified 8-pose cell and a
//! certified cusp; OM2 at h/g = 2 is reported as not computed and the scan exits 3; bad ratios are
//! one-line usage errors.

use serde_json::Value;
use std::process::Command;

fn rps3(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rps3")).args(args).output().expect("start rps3")
}

fn mode<'a>(scan: &'a Value, ratio: &str, om: u64) -> &'a Value {
    let d = scan["designs"].as_array().unwrap().iter().find(|d| d["ratio"] == ratio).unwrap_or_else(|| panic!("no design {ratio}"));
    d["modes"].as_array().unwrap().iter().find(|m| m["om"] == om).unwrap()
}

#[test]
fn the_scan_proves_its_dvs_and_finds_the_identities_between_designs() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("scan.json");
    let plot = t.path().join("scan.svg");
    let o = rps3(&["design-scan", "--ratios", "1/4,1/2,7/4,5/2", "--slices", "3", "--out", out.to_str().unwrap(), "--plot", plot.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let scan: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(scan["schema"], "rps3/design-scan/1");
    for key in ["dv", "max_poses", "cusps_certified", "same_as"] {
        assert!(scan["claims"][key].as_str().is_some_and(|c| !c.is_empty()), "claim {key}");
    }
    for r in ["1/4", "1/2", "7/4", "5/2"] {
        for om in [1, 2] {
            let m = mode(&scan, r, om);
            assert_eq!(m["dv"]["proven"], true, "h/g = {r}, OM{om}");
            assert_eq!(m["dv"]["total_degree"], 12, "h/g = {r}, OM{om}");
            assert_eq!(m["slices"][0]["undecided"], 0);
            assert_eq!(m["max_poses"], 8, "h/g = {r}, OM{om}: a certified 8-pose cell");
            assert!(m["cusps_certified"].as_u64().unwrap() >= 1, "h/g = {r}, OM{om}: {m}");
        }
    }
    let same = |r: &str, om: u64| mode(&scan, r, om)["dv"]["same_as"].as_array().unwrap().iter().map(|s| s.as_str().unwrap().to_string()).collect::<Vec<_>>();
    assert_eq!(same("1/4", 2), vec!["h/g = 7/4, OM2 at u -> 1 u"]);
    assert_eq!(same("5/2", 2), vec!["h/g = 1/2, OM1 at u -> 1 u"]);
    assert!(same("1/2", 2).is_empty() && same("7/4", 1).is_empty(), "no other identity among these");
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("h/g"));
}

#[test]
fn an_uncomputed_dv_is_said_and_bad_ratios_refused() {
    let o = rps3(&["design-scan", "--ratios", "2", "--slices", "3", "--json"]);
    assert_eq!(o.status.code(), Some(3), "{}", String::from_utf8_lossy(&o.stderr));
    let scan: Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = mode(&scan, "2", 2);
    assert_eq!(m["dv"]["proven"], false);
    assert!(m["dv"]["reason"].as_str().unwrap().contains("not computed"), "{m}");
    assert!(m["slices"].as_array().unwrap().is_empty() && m["max_poses"].is_null(), "nothing claimed: {m}");
    assert_eq!(mode(&scan, "2", 1)["max_poses"], 8);
    for bad in ["0", "-1", "nan", "1,,2", ""] {
        let o = rps3(&["design-scan", "--ratios", bad]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {err}");
        assert!(err.lines().count() == 1 && !err.contains("panicked"), "{err}");
    }
}
