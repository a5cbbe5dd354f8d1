//! The 3D decomposition (exact projection + one sample slice per open rho1-interval) of a box
//! of OM2 joint space: every open cell certified, no DV-free path between different counts, and
//! the claim checked against the slower obvious method: random rational joint positions are
//! located (exactly, without solving; the slice at the point's own rho1 must have the sample
//! slice's structure) and the certified solver at the point gives the cell's count.
use rps3::cad::cad3d::{decompose3, Cad3, Cad3Spec};
use rps3::robot::{Design, Om};
use rps3::solve::{solve_om, SolveOptions, Status};
use rug::Rational;
use std::sync::OnceLock;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn built() -> &'static Cad3 {
    static B: OnceLock<Cad3> = OnceLock::new();
    B.get_or_init(|| {
        let spec = Cad3Spec {
            om: Om::Two,
            design: rps3::robot::Design::unit(),
            bbox: [q(2, 1), q(5, 2), q(1, 1), q(5, 1), q(1, 1), q(5, 1)],
            budget: std::time::Duration::from_secs(120),
            tries: 3,
            progress: false,
        };
        decompose3(&spec).unwrap_or_else(|e| panic!("3D decomposition failed: {e:?}"))
    })
}

#[test]
fn every_open_cell_certified_and_consistent() {
    let cad = built();
    assert!(cad.critical.len() >= 1, "the box should cross at least one critical rho1 value");
    assert_eq!(cad.sectors.len(), cad.critical.len() + 1);
    assert!(cad.undecided().is_empty(), "undecided: {:?}", cad.undecided());
    assert!(cad.inconsistencies.is_empty(), "{:?}", cad.inconsistencies);
    assert!(cad.cells.iter().all(|c| matches!(c.count, Some(0 | 4 | 8))));
    for n in [0usize, 4, 8] {
        assert!(cad.regions.iter().any(|r| r.count == n), "no 3D region with {n} poses");
    }
    // every critical value lies strictly between the samples of its two intervals
    for (k, c) in cad.critical.iter().enumerate() {
        let (lo, hi) = c.enclosure();
        let (a, b) = (&cad.sectors[k].sample_rho1, &cad.sectors[k + 1].sample_rho1);
        assert!(Rational::from(a * a) < lo && hi < Rational::from(b * b));
    }
    // segment adjacencies were found across every critical value
    for k in 0..cad.critical.len() {
        assert!(cad.adjacencies.iter().any(|a| matches!(a, rps3::cad::cad3d::Adjacency3::Segment { critical, .. } if *critical == k)));
    }
}

fn next(s: &mut u64) -> u64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    *s
}

#[test]
fn random_points_located_then_solved_agree() {
    let cad = built();
    let b = &cad.spec.bbox;
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut checked = 0;
    for _ in 0..40 {
        let pick = |s: &mut u64, lo: &Rational, hi: &Rational| {
            let t = Rational::from(((next(s) % 997) as i64 + 1, 999));
            Rational::from(lo + Rational::from(hi - lo) * t)
        };
        let rho = [pick(&mut s, &b[0], &b[1]), pick(&mut s, &b[2], &b[3]), pick(&mut s, &b[4], &b[5])];
        let Ok((cell, proof)) = cad.locate(&rho) else { continue };
        assert!(proof.len() >= 3);
        let out = solve_om(&Design::unit(), Om::Two, &rho, &SolveOptions::default());
        if !matches!(out.status, Status::Certified) {
            continue;
        }
        assert_eq!(Some(out.real_solutions / 2), cad.cells[cell].count, "at {rho:?}: cell {cell}");
        checked += 1;
    }
    assert!(checked >= 25, "only {checked} points checked");
}
