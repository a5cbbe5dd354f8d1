//! Criterion bench of the discriminant variety of each operation mode: the modular
//! implicitization with its factor certificates, the exact membership proof, and the checks
//! (`cargo bench --bench dv`). msolve's one-block elimination takes about 1.2 s (OM1) and
//! 0.25 s (OM2) on the 2-core box (scripts/xcheck/timings.md). Replaces a timed test: speed is
//! measured here, not asserted.
use criterion::{criterion_group, criterion_main, Criterion};
use rps3::elim::dv::discriminant_variety;
use rps3::elim::dv::proof::{check_dv, prove_membership};
use rps3::robot::{dkp_system, Design, Om};

fn dv(c: &mut Criterion) {
    let mut g = c.benchmark_group("dv");
    g.sample_size(10);
    for om in Om::ALL {
        let name = format!("OM{}", om.number());
        g.bench_function(format!("{name} discriminant_variety"), |b| b.iter(|| discriminant_variety(om).unwrap()));
        let dv = discriminant_variety(om).unwrap();
        g.bench_function(format!("{name} prove_membership"), |b| b.iter(|| prove_membership(&dkp_system(&Design::unit(), om), &dv.factors).unwrap()));
        g.bench_function(format!("{name} check_dv"), |b| b.iter(|| assert!(check_dv(&dv).ok)));
    }
    g.finish();
}

criterion_group!(benches, dv);
criterion_main!(benches);
