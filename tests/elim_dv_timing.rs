//! Timings of the DV (lift + factor certificates), of the exact membership proof and of the other
//! checks, and of the independent verifier, printed for the report (msolve's one-block
//! elimination: ~1.2 s OM1, ~0.25 s OM2 on this machine, see scripts/xcheck/timings.md).
//! Asserts only a generous bound, so that a large regression fails.
use rps3::elim::dv::discriminant_variety;
use rps3::elim::dv::proof::{check_dv, prove_membership};
use rps3::robot::{dkp_system, Design, Om};

#[test]
fn dv_and_checks_timing() {
    for om in Om::ALL {
        let t = std::time::Instant::now();
        let dv = discriminant_variety(om).unwrap();
        let t_dv = t.elapsed();
        let t2 = std::time::Instant::now();
        let proof = prove_membership(&dkp_system(&Design::unit(), om), &dv.factors).unwrap();
        let t_proof = t2.elapsed();
        let t3 = std::time::Instant::now();
        let rep = check_dv(&dv);
        let t_check = t3.elapsed();
        assert!(rep.ok, "{:?}", rep.failures);
        let msolve = if om == Om::One { 1.2 } else { 0.25 };
        let total = (t_dv + t_proof).as_secs_f64();
        eprintln!(
            "{om}: DV {:?}, exact membership proof {:?} ({} primes x {} grid points), DV + proof {:.3} s = {:.2} x msolve; all checks incl. cross-checks {:?}",
            t_dv,
            t_proof,
            proof.dominant.primes.len(),
            proof.dominant.grid_points_per_prime,
            total,
            total / msolve,
            t_check
        );
        assert!(t.elapsed().as_secs_f64() < 120.0);
    }
}
