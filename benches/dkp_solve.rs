//! Criterion bench of the certified DKP solver at the two Table 1 joint positions (one OM each,
//! certificate included), declared in Cargo.toml with `harness = false`;
//! run with `cargo bench --bench dkp_solve`.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rps3::robot::{dkp_system, parse_positive_rational, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions};

fn rho(a: &str, b: &str, c: &str) -> [rug::Rational; 3] {
    [a, b, c].map(|s| parse_positive_rational(s).expect("constant"))
}

fn table1(c: &mut Criterion) {
    let design = Design::unit();
    let opts = SolveOptions::default();
    for (om, r) in [(Om::One, rho("3.90", "3.24", "3.24")), (Om::Two, rho("3.79", "3.24", "3.24"))] {
        let sys = dkp_system(&design, om);
        c.bench_function(&format!("solve_with_system {om} table1"), |b| {
            b.iter(|| black_box(solve_with_system(&sys, black_box(&r), &opts)).real_solutions)
        });
    }
    let sys = dkp_system(&design, Om::One);
    let out = solve_with_system(&sys, &rho("3.90", "3.24", "3.24"), &opts);
    let cert = out.certificate.expect("certified");
    c.bench_function("certificate to JSON OM1 table1", |b| b.iter(|| black_box(serde_json::to_string(&cert).map(|s| s.len()))));
}

fn derive(c: &mut Criterion) {
    c.bench_function("dkp_system OM1 (derive the model)", |b| b.iter(|| black_box(dkp_system(&Design::unit(), Om::One)).n.num_terms()));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = table1, derive
}
criterion_main!(benches);
