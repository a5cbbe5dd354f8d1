//! The MPFR stage: boxes the f64 search leaves unresolved are searched again at 128, 256, 512
//! bits. Forcing the f64 stage to give up early (a coarse minimum width) makes the MPFR stage do
//! real work on ordinary joint positions; the result must be the same certified count as the
//! default solve, in a certificate the independent checker accepts.
use rps3::robot::{dkp_system, parse_positive_rational, Design, Om};
use rps3::solve::bnb::{search, SearchLimits};
use rps3::solve::{search_system, solve_with_system, SolveOptions, Status};
use rug::Rational;

fn rho(r: [&str; 3]) -> [Rational; 3] {
    r.map(|s| parse_positive_rational(s).unwrap())
}

fn check(r: [&str; 3], om: Om, coarse: f64) {
    let sys = dkp_system(&Design::unit(), om);
    let rho = rho(r);
    let mut lim = SearchLimits::default();
    lim.min_width = coarse;
    // f64 alone cannot finish at this width ...
    let f64_only = search(&search_system(&sys, &rho), &lim);
    assert!(!f64_only.unresolved.is_empty(), "{r:?} {om}: f64 alone finished; the test would not exercise the MPFR stage");
    // ... the MPFR stage does, with the default solve's count
    let opts = SolveOptions { limits: lim };
    let o = solve_with_system(&sys, &rho, &opts);
    assert_eq!(o.status, Status::Certified, "{r:?} {om}");
    let reference = solve_with_system(&sys, &rho, &SolveOptions::default());
    assert_eq!(reference.status, Status::Certified);
    assert_eq!(o.real_solutions, reference.real_solutions, "{r:?} {om}");
    let cert = serde_json::to_value(o.certificate.unwrap()).unwrap();
    let summary = rps3::verify::verify_value(&cert).unwrap_or_else(|e| panic!("{r:?} {om}: {e}"));
    assert!(summary.contains(&format!("exactly {} real solutions", reference.real_solutions)), "{summary}");
}

#[test]
fn mpfr_stage_finishes_table1_om1() {
    check(["3.90", "3.24", "3.24"], Om::One, 0.03);
}

#[test]
fn mpfr_stage_finishes_table1_om2() {
    check(["3.79", "3.24", "3.24"], Om::Two, 0.03);
}

#[test]
fn mpfr_stage_finishes_a_generic_point() {
    check(["3.5", "3.1", "3.3"], Om::One, 0.05);
}
