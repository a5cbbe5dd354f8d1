//! The committed 3D decomposition certificate of OM2 over the default box
//! (`certs/cad3_om2.json`, `rps3 cad --om 2 --out`): `rps3 verify` accepts it with every cell
//! decided; joint positions located in it (exact point location, no solve) have the count of
//! msolve (an independent method, `tests/data/dkp_msolve_counts.csv`) and of the certified
//! solver at 300 random rational points of the box.
use rps3::cad::locate::{locate3_in, Location3};
use rps3::cert::cad3::Cad3Certificate;
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use serde_json::Value;
use std::sync::OnceLock;

fn cert() -> &'static Value {
    static C: OnceLock<Value> = OnceLock::new();
    C.get_or_init(|| rps3::verify::input::read_certificate(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/certs/cad3_om2.json"))).expect("committed certificate"))
}

fn typed() -> &'static Cad3Certificate {
    static T: OnceLock<Cad3Certificate> = OnceLock::new();
    T.get_or_init(|| serde_json::from_value(cert().clone()).expect("typed certificate"))
}

#[test]
fn committed_om2_decomposition_verifies_with_every_cell_decided() {
    let s = rps3::verify::verify_value(cert()).unwrap_or_else(|e| panic!("{e}"));
    let n = cert()["cells"].as_array().unwrap().len();
    assert!(s.contains(&format!("{n} open cells ({n} certified, 0 undecided)")), "{s}");
    for k in ["with 0 poses", "with 4 poses", "with 8 poses"] {
        assert!(s.contains(k), "{s}");
    }
    // the default box of the issue: 1 <= rho1 <= 5, 1/100 <= rho2, rho3 <= 6
    let b: Vec<&str> = cert()["box"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert_eq!(b, ["1", "5", "1/100", "6", "1/100", "6"]);
}

fn in_open_box(rho: &[Rational; 3]) -> bool {
    let lo = [Rational::from(1), Rational::from((1, 100)), Rational::from((1, 100))];
    let hi = [Rational::from(5), Rational::from(6), Rational::from(6)];
    (0..3).all(|k| lo[k] < rho[k] && rho[k] < hi[k])
}

#[test]
fn located_counts_agree_with_msolve() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/dkp_msolve_counts.csv")).unwrap();
    let (mut agreed, mut on_dv) = (0, 0);
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let rho: [Rational; 3] = std::array::from_fn(|k| rps3::robot::parse_positive_rational(f[k]).unwrap());
        if !in_open_box(&rho) {
            continue;
        }
        let msolve: usize = f[4].parse().unwrap();
        match locate3_in(typed(), &rho).expect("location").location {
            Location3::Cell { count: Some(n), .. } => {
                assert_eq!(n, msolve, "{line}: the decomposition says {n} poses, msolve {msolve}");
                agreed += 1;
            }
            Location3::Cell { count: None, .. } => panic!("{line}: an undecided cell in a certificate with none"),
            _ => on_dv += 1,
        }
    }
    assert!(agreed >= 300, "only {agreed} msolve points located in cells ({on_dv} on planes, lines or the DV)");
}

fn next(s: &mut u64) -> u64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    *s
}

#[test]
fn located_counts_agree_with_the_solver_at_300_random_points() {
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
        let Location3::Cell { count, .. } = locate3_in(typed(), &rho).expect("location").location else { continue };
        let r = solve_om(&Design::unit(), Om::Two, &rho, &SolveOptions::default());
        if let Status::Certified = r.status {
            assert_eq!(Some(r.real_solutions / 2), count, "{rho:?}: solver and decomposition disagree");
            seen.insert(count);
            located += 1;
        }
    }
    assert!(seen.len() >= 3, "random points met only the counts {seen:?}");
}
