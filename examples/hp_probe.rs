//! Probe: the high-precision stage finishing what a coarse f64 search leaves (tuning aid).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions};
use rug::Rational;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| rps3::robot::parse_positive_rational(&args[i + 1]).unwrap());
    let mw: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1e-4);
    if std::env::var("HPDBG").is_ok() {
        let sys = dkp_system(&Design::unit(), Om::One);
        let ss = rps3::solve::search_system(&sys, &rho);
        let res = rps3::solve::bnb::search(&ss, &Default::default());
        let s0 = &res.solutions[0];
        let c = s0.data.center;
        let bx: rps3::solve::compiled::Box4 = std::array::from_fn(|d| rps3::interval::F64I::new(c[d] - 0.01, c[d] + 0.01));
        let p = rps3::solve::system::ParamEnclosure::from_rho(&rho);
        let spec = rps3::solve::highprec::HpSpec { f: [&sys.f[0], &sys.f[1], &sys.f[2]], n: &sys.n, g: [&ss.g_polys[0], &ss.g_polys[1], &ss.g_polys[2]], sum_q: &sys.sum_q, a: &p.a, b: &p.b, c_lo: &p.c_lo, c_hi: &p.c_hi };
        let r = rps3::solve::highprec::resolve(&spec, &bx, 20000, &[]);
        println!("center {:?} -> {:?}", c, r.map(|r| (r.prec, r.tree.len(), r.solutions.len(), r.boxes)));
        return;
    }
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        let mut opts = SolveOptions::default();
        opts.limits.min_width = mw;
        let t = std::time::Instant::now();
        let o = solve_with_system(&sys, &rho, &opts);
        println!("OM{} {:?} real {} boxes {} unresolved {} {:.1} ms", om.number(), o.status, o.real_solutions, o.stats.boxes, o.unresolved.len(), t.elapsed().as_secs_f64() * 1e3);
        if let Some(c) = &o.certificate {
            let v = serde_json::to_value(c).unwrap();
            println!("  verify: {:?}", rps3::verify::verify_value(&v).map_err(|e| e.to_string()));
        }
    }
}

#[allow(dead_code)]
fn unused() {}
