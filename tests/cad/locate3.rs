//! Point location in a stored 3D decomposition certificate (`rps3/cad/3`, `cad::locate::locate3`, and
//! `rps3 locate --decomposition`): it agrees with the in-memory `Cad3::locate` and, at random
//! rational joint positions, with the certified solver at the point (the slower obvious method);
//! a document whose DV is not the committed one, and points outside the box, are handled.
use rps3::cad::cad3d::{decompose3, Cad3, Cad3Spec};
use rps3::cad::doc3d::cad3_document;
use rps3::cad::locate::{locate3, Location3};
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use serde_json::Value;
use std::sync::OnceLock;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn built() -> &'static (Cad3, Value) {
    static B: OnceLock<(Cad3, Value)> = OnceLock::new();
    B.get_or_init(|| {
        let spec = Cad3Spec {
            om: Om::Two,
            design: rps3::robot::Design::unit(),
            bbox: [q(2, 1), q(5, 2), q(1, 1), q(5, 1), q(1, 1), q(5, 1)],
            budget: std::time::Duration::from_secs(120),
            tries: 3,
            progress: false,
        };
        let cad = decompose3(&spec).unwrap_or_else(|e| panic!("3D decomposition failed: {e:?}"));
        // through text, as `rps3 locate` reads it
        let doc: Value = serde_json::from_str(&serde_json::to_string(&cad3_document(&cad).unwrap()).unwrap()).unwrap();
        (cad, doc)
    })
}

fn next(s: &mut u64) -> u64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    *s
}

/// A random rational in (lo, hi) with denominator 997.
fn rnd(s: &mut u64, lo: &Rational, hi: &Rational) -> Rational {
    let t = Rational::from(((next(s) % 996 + 1) as i64, 997));
    Rational::from(lo + Rational::from(hi - lo) * t)
}

#[test]
fn stored_location_agrees_with_memory_and_solver() {
    let (cad, doc) = built();
    let b = &cad.spec.bbox;
    let mut s = 0x5eed_u64;
    let mut located = 0;
    let mut counts_seen = std::collections::BTreeSet::new();
    for k in 0..40 {
        let rho = [rnd(&mut s, &b[0], &b[1]), rnd(&mut s, &b[2], &b[3]), rnd(&mut s, &b[4], &b[5])];
        let mem = cad.locate(&rho);
        let st = locate3(doc, &rho).expect("well-formed document");
        match (&st.location, &mem) {
            (Location3::Cell { cell, count, .. }, Ok((c, _))) => {
                assert_eq!(cell, c, "point {k}: stored and in-memory location differ");
                assert_eq!(*count, cad.cells[*c].count);
                assert!(st.proof.len() >= 4, "proof lines: {:?}", st.proof);
                // only a handful of solves: they are the slow part
                if k % 4 == 0 {
                    let r = solve_om(&Design::unit(), Om::Two, &rho, &SolveOptions::default());
                    if matches!(r.status, Status::Certified) {
                        assert_eq!(Some(r.real_solutions / 2), *count, "point {k} {rho:?}: solver and cell disagree");
                    }
                }
                counts_seen.insert(*count);
                located += 1;
            }
            (loc, Err(_)) => assert!(!matches!(loc, Location3::Cell { .. }), "point {k}: only the stored version found a cell"),
            (loc, Ok(_)) => panic!("point {k}: in-memory found a cell, stored says {loc:?}"),
        }
    }
    assert!(located >= 35, "only {located} of 40 random points located");
    assert!(counts_seen.len() >= 2, "random points met one count only: {counts_seen:?}");
}

#[test]
fn outside_box_and_wrong_dv() {
    let (_, doc) = built();
    let out = locate3(doc, &[q(3, 1), q(2, 1), q(2, 1)]).unwrap();
    assert_eq!(out.location, Location3::OutsideBox);
    let mut bad = doc.clone();
    bad["dv_certificate"]["poly"] = Value::String("u1 + u2 + u3 - 1".into());
    assert!(locate3(&bad, &[q(9, 4), q(2, 1), q(2, 1)]).is_err());
}

/// `rps3 locate --decomposition` answers from a `rps3/cad/3` file only once the checker accepts
/// it: the verified file gives the cell's count (agreeing with the in-memory decomposition), a
/// tampered count makes the command refuse (exit 1) with nothing on stdout.
#[test]
fn cli_locates_in_a_verified_3d_certificate_and_refuses_a_tampered_one() {
    let (cad, doc) = built();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cad3.json");
    std::fs::write(&path, serde_json::to_string(doc).unwrap()).unwrap();
    let rho = [q(9, 4), q(2, 1), q(3, 1)];
    let run = |p: &std::path::Path| {
        std::process::Command::new(env!("CARGO_BIN_EXE_rps3"))
            .args(["locate", "--om", "2", "--rho", "9/4,2,3", "--json", "--decomposition"])
            .arg(p)
            .output()
            .unwrap()
    };
    let out = run(&path);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let (cell, _) = cad.locate(&rho).unwrap();
    assert_eq!(v["location"]["cell"].as_u64(), Some(cell as u64));
    assert_eq!(v["location"]["count"].as_u64().map(|c| c as usize), cad.cells[cell].count);
    let mut bad = doc.clone();
    let c = bad["cells"][cell]["count"].as_u64().unwrap();
    bad["cells"][cell]["count"] = Value::from(if c == 4 { 8 } else { 4 });
    let bad_path = dir.path().join("bad.json");
    std::fs::write(&bad_path, serde_json::to_string(&bad).unwrap()).unwrap();
    let out = run(&bad_path);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
}

/// The interval fast path of `Locator3::locate` (outward f64 root counts) gives the exact path's
/// location at 400 random rational points of each committed decomposition.
#[test]
fn interval_fast_path_agrees_with_the_exact_location() {
    use rps3::cad::locate::Locator3;
    use rps3::cert::cad3::Cad3Certificate;
    for (file, n) in [("cad3_om2.json", 400), ("cad3_om1.json.gz", 400)] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(file);
        let cert: Cad3Certificate = serde_json::from_value(rps3::verify::input::read_certificate(&path).unwrap()).unwrap();
        let loc = Locator3::new(&cert).unwrap();
        let b: Vec<Rational> = cert.bbox.iter().map(|x| x.parse().unwrap()).collect();
        let mut s = 0xfa57_u64 ^ n as u64;
        let mut cells = 0;
        for _ in 0..n {
            let rho = [rnd(&mut s, &b[0], &b[1]), rnd(&mut s, &b[2], &b[3]), rnd(&mut s, &b[4], &b[5])];
            let (fast, exact) = (loc.locate(&rho).unwrap(), loc.locate_exact(&rho).unwrap());
            assert_eq!(fast.location, exact.location, "{file} at {rho:?}");
            assert_eq!(loc.locate_quiet(&rho).unwrap().location, exact.location);
            cells += usize::from(matches!(exact.location, Location3::Cell { .. }));
        }
        assert!(cells >= n * 9 / 10, "{file}: {cells} of {n} in open cells");
    }
}
