//! The MPFR stage: boxes the f64 search leaves unresolved are searched again at 128, 256, 512
//! bits. Forcing the f64 stage to give up early (a coarse minimum width) makes the MPFR stage do
//! real work on ordinary joint positions; the result must be the same certified count as the
//! default solve, in a certificate the independent checker accepts.
use rps3::robot::{dkp_system, parse_positive_rational, Design, Om};
use rps3::solve::four::{search, SearchLimits};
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
    let opts = SolveOptions { limits: lim, ..SolveOptions::default() };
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

#[test]
fn next_to_the_om1_dv_the_mpfr_stage_certifies_what_f64_cannot() {
    // rho1 about 4.0976142900746 (rho2 = rho3 = 3.24) lies within ~1e-13 of the OM1 DV, between
    // two points found by bisection where the count is 8 (below) and 4 (above). f64 alone leaves
    // boxes unresolved there; with the MPFR stage the count is certified, the certificate passes
    // the independent checker, and the count is that of the nearby point on the same side.
    let sys = dkp_system(&Design::unit(), Om::One);
    let at = rho(["90107491161563/21990232555520", "3.24", "3.24"]);
    let f64_only = search(&search_system(&sys, &at), &SearchLimits::default());
    assert!(!f64_only.unresolved.is_empty(), "f64 alone decided it: the test would not exercise the MPFR stage");
    let o = solve_with_system(&sys, &at, &SolveOptions::default());
    assert_eq!(o.status, Status::Certified);
    let cert = serde_json::to_value(o.certificate.unwrap()).unwrap();
    rps3::verify::verify_value(&cert).unwrap();
    let below = solve_with_system(&sys, &rho(["45053745580781/10995116277760", "3.24", "3.24"]), &SolveOptions::default());
    let above = solve_with_system(&sys, &rho(["22526872790391/5497558138880", "3.24", "3.24"]), &SolveOptions::default());
    assert_eq!((below.status.clone(), above.status.clone()), (Status::Certified, Status::Certified));
    assert_ne!(below.real_solutions, above.real_solutions, "the two neighbours straddle the DV");
    assert_eq!(o.real_solutions, below.real_solutions);
}
