//! Timings of the DV (lift + factor certificates) and of the checks, printed for the report
//! (msolve's one-block elimination: ~1.2 s OM1, ~0.25 s OM2 on this machine, see
//! scripts/xcheck/timings.md). Asserts only a generous bound, so that a large regression fails.
use rps3::elim::dv::discriminant_variety;
use rps3::elim::proof::check_dv;
use rps3::robot::Om;

#[test]
fn dv_and_checks_timing() {
    for om in Om::ALL {
        let t = std::time::Instant::now();
        let dv = discriminant_variety(om).unwrap();
        let t_dv = t.elapsed();
        let t2 = std::time::Instant::now();
        let rep = check_dv(&dv);
        let t_check = t2.elapsed();
        assert!(rep.ok);
        eprintln!("{om}: DV {:?}, checks {:?}, total {:?}", t_dv, t_check, t.elapsed());
        assert!(t.elapsed().as_secs_f64() < 60.0);
    }
}
