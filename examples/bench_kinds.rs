//! Analysis probe: which bench points take the four-unknown path, and the slowest solves.
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions};
fn main() {
    let pts = rps3::cli::bench::bench_points(200);
    let mut rows = Vec::new();
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        for p in &pts {
            let t = std::time::Instant::now();
            let o = solve_with_system(&sys, p, &SolveOptions::default());
            let dt = t.elapsed().as_secs_f64() * 1e3;
            let kind = match &o.certificate { Some(rps3::cert::DkpCert::Reduced(_)) => "reduced", Some(_) => "four", None => "none" };
            rows.push((dt, om.number(), format!("{:?}", p.iter().map(|r| r.to_f64()).collect::<Vec<_>>()), kind, o.stats.boxes));
        }
    }
    let four = rows.iter().filter(|r| r.3 != "reduced").count();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    println!("non-reduced: {four}");
    for r in rows.iter().take(8) { println!("{:.2} ms OM{} {} {} boxes {}", r.0, r.1, r.2, r.3, r.4); }
}
