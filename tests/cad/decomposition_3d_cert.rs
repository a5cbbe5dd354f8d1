//! The committed 3D decomposition certificates of both modes over the default box
//! (`certs/cad3_om2.json`, `certs/cad3_om1.json.gz`, `rps3 cad --om N --out`): `rps3 verify`
//! accepts each with every cell decided; joint positions located in them (exact point location,
//! no solve) have the count of msolve (an independent method, `tests/data/dkp_msolve_counts.csv`)
//! and of the certified solver at 300 random rational points of the box.
use rps3::cad::locate::{locate3_in, Location3};
use rps3::cert::cad3::Cad3Certificate;
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use serde_json::Value;
use std::sync::OnceLock;

fn read(file: &str) -> Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(file);
    rps3::verify::input::read_certificate(&path).expect("committed certificate")
}

fn cert(om: Om) -> &'static Value {
    static C1: OnceLock<Value> = OnceLock::new();
    static C2: OnceLock<Value> = OnceLock::new();
    match om {
        Om::One => C1.get_or_init(|| read("cad3_om1.json.gz")),
        Om::Two => C2.get_or_init(|| read("cad3_om2.json")),
    }
}

fn typed(om: Om) -> &'static Cad3Certificate {
    static T1: OnceLock<Cad3Certificate> = OnceLock::new();
    static T2: OnceLock<Cad3Certificate> = OnceLock::new();
    let t = if om == Om::One { &T1 } else { &T2 };
    t.get_or_init(|| serde_json::from_value(cert(om).clone()).expect("typed certificate"))
}

#[test]
fn committed_om2_decomposition_verifies_with_every_cell_decided() {
    let s = committed_decomposition_verifies(Om::Two, [1, 5, 2]);
    // classes of cells under DV-free adjacencies (counted independently with a script when the
    // certificate was made): upper bounds on the components of the box minus the DV
    assert!(s.ends_with("connected components of the open box minus the DV: 1 to 8 with 0 poses, 1 to 5 with 4 poses, 1 to 2 with 8 poses"), "{s}");
}

/// OM1: 7,874 cells, 6 of whose counts are carried by oblique lines (a wedge of width ~1e-11).
#[test]
fn committed_om1_decomposition_verifies_with_every_cell_decided() {
    let s = committed_decomposition_verifies(Om::One, [2, 31, 1]);
    // the 8-pose part of OM1's box minus the DV is connected: one class of DV-free adjacencies
    assert!(s.ends_with("connected components of the open box minus the DV: 1 to 37 with 0 poses, 1 to 32 with 4 poses, exactly 1 with 8 poses"), "{s}");
    let lines = cert(Om::One)["adjacencies"].as_array().unwrap().iter().filter(|a| a["kind"] == "line").count();
    assert!(lines > 0, "the OM1 certificate has no line adjacencies");
}

/// Verified, every cell decided, on the default box, with `regions` regions of 0, 4, 8 poses;
/// the checker's summary.
fn committed_decomposition_verifies(om: Om, regions: [usize; 3]) -> String {
    let s = rps3::verify::verify_value(cert(om)).unwrap_or_else(|e| panic!("{e}"));
    let n = cert(om)["cells"].as_array().unwrap().len();
    assert!(s.contains(&format!("{n} open cells ({n} certified, 0 undecided)")), "{s}");
    let expect = format!("{} with 0 poses, {} with 4 poses, {} with 8 poses", regions[0], regions[1], regions[2]);
    assert!(s.contains(&expect), "{s}");
    // the default box of the issue: 1 <= rho1 <= 5, 1/100 <= rho2, rho3 <= 6
    let b: Vec<&str> = cert(om)["box"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert_eq!(b, ["1", "5", "1/100", "6", "1/100", "6"]);
    s
}

fn in_open_box(rho: &[Rational; 3]) -> bool {
    let lo = [Rational::from(1), Rational::from((1, 100)), Rational::from((1, 100))];
    let hi = [Rational::from(5), Rational::from(6), Rational::from(6)];
    (0..3).all(|k| lo[k] < rho[k] && rho[k] < hi[k])
}

#[test]
fn located_counts_agree_with_msolve() {
    located_counts_agree_with_msolve_in(Om::One);
    located_counts_agree_with_msolve_in(Om::Two);
}

fn located_counts_agree_with_msolve_in(om: Om) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/dkp_msolve_counts.csv")).unwrap();
    let (mut agreed, mut on_dv) = (0, 0);
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let rho: [Rational; 3] = std::array::from_fn(|k| rps3::robot::parse_positive_rational(f[k]).unwrap());
        if !in_open_box(&rho) {
            continue;
        }
        let msolve: usize = f[if om == Om::One { 3 } else { 4 }].parse().unwrap();
        match locate3_in(typed(om), &rho).expect("location").location {
            Location3::Cell { count: Some(n), .. } => {
                assert_eq!(n, msolve, "{line}: the decomposition says {n} poses, msolve {msolve}");
                agreed += 1;
            }
            Location3::Cell { count: None, .. } => panic!("{line}: an undecided cell in a certificate with none"),
            _ => on_dv += 1,
        }
    }
    assert!(agreed >= 300, "OM{}: only {agreed} msolve points located in cells ({on_dv} on planes, lines or the DV)", om.number());
}

fn next(s: &mut u64) -> u64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    *s
}

#[test]
fn located_counts_agree_with_the_solver_at_300_random_points() {
    located_counts_agree_with_the_solver_in(Om::One);
    located_counts_agree_with_the_solver_in(Om::Two);
}

fn located_counts_agree_with_the_solver_in(om: Om) {
    let mut s = 0x3d_cad_u64;
    let (lo, hi) = ([1i64, 1, 1], [500i64, 600, 600]);
    let mut located = 0;
    let mut seen = std::collections::BTreeSet::new();
    while located < 300 {
        // random rationals k/100 + j/99991 inside the box (denominators of a few digits)
        let rho: [Rational; 3] = std::array::from_fn(|k| {
            let a = lo[k] + (next(&mut s) % (hi[k] - lo[k]) as u64) as i64;
            Rational::from((a, 100)) + Rational::from(((next(&mut s) % 999) as i64 + 1, 99_991))
        });
        if !in_open_box(&rho) {
            continue;
        }
        let Location3::Cell { count, .. } = locate3_in(typed(om), &rho).expect("location").location else { continue };
        let r = solve_om(&Design::unit(), om, &rho, &SolveOptions::default());
        if let Status::Certified = r.status {
            assert_eq!(Some(r.real_solutions / 2), count, "OM{} {rho:?}: solver and decomposition disagree", om.number());
            seen.insert(count);
            located += 1;
        }
    }
    assert!(seen.len() >= 3, "OM{}: random points met only the counts {seen:?}", om.number());
}
