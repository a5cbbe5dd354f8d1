//! The 2D CAD of the slice rho1 = 3 (both OMs): certified counts, regions, consistency.
use rps3::cad::slice::{decompose, SliceSpec};
use rps3::elim::{discriminant_variety, slice::slice_rho1};
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::SolveOptions;
use rug::Rational;
use std::time::Instant;

#[test]
fn timing_probe() {
    for om in [Om::One, Om::Two] {
        let t = Instant::now();
        let dv = discriminant_variety(om).unwrap();
        let t_dv = t.elapsed();
        let s = slice_rho1(&dv, &Rational::from(3));
        let spec = SliceSpec::rho1(om, Rational::from(3));
        let t = Instant::now();
        let mut cad = decompose(&spec, &s.poly).unwrap();
        let t_cad = t.elapsed();
        let t = Instant::now();
        cad.count(&dkp_system(&Design::unit(), om), &SolveOptions::default(), 3);
        let t_count = t.elapsed();
        let counts: Vec<_> = cad.regions.iter().map(|r| (r.count, r.cells.len())).collect();
        eprintln!(
            "{om:?}: dv {t_dv:?} cad {t_cad:?} count {t_count:?} crit {} cells {} adj {} regions {:?} undecided {:?} incons {:?}",
            cad.critical.len(),
            cad.cells.len(),
            cad.adjacencies.len(),
            counts,
            cad.undecided(),
            cad.inconsistencies
        );
    }
}
