//! Timing probe for the solver while it is being tuned: `cargo run --release --example
//! proto_solve -- R1 R2 R3` prints boxes and time per solve for both operation modes.
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions};
use rug::Rational;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| {
        rps3::robot::parse_positive_rational(args.get(i + 1).map(|s| s.as_str()).unwrap_or(["3.90", "3.24", "3.24"][i])).unwrap()
    });
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        let mut opts = SolveOptions::default();
        opts.limits.smear = std::env::var("SMEAR").map(|v| v == "1").unwrap_or(true);
        let envf = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
        if let Some(v) = envf("KW") { opts.limits.krawczyk_width = v; }
        if let Some(v) = envf("NW") { opts.limits.newton_width = v; }
        if let Some(v) = envf("KR") { opts.limits.krawczyk_radius = v; }
        if let Some(v) = envf("CW") { opts.limits.centred_width = v; }
        let reps: usize = std::env::var("REPS").ok().and_then(|v| v.parse().ok()).unwrap_or(50);
        let t = std::time::Instant::now();
        let mut o = solve_with_system(&sys, &rho, &opts);
        for _ in 1..reps {
            o = solve_with_system(&sys, &rho, &opts);
        }
        let dt = t.elapsed().as_secs_f64() / reps as f64;
        let leaves = o.certificate.as_ref().map(|c| c.tree_len()).unwrap_or(0);
        println!("OM{}: {:?} real {} boxes {} tokens {} newton {} krawczyk {} time {:.3} ms", om.number(), o.status, o.real_solutions, o.stats.boxes, leaves, o.stats.newton_tries, o.stats.krawczyk_tries, dt * 1e3);
    }
}
