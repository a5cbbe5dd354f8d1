//! Analysis probe: cost of the per-solve set-up pieces of the reduced path.
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::system::ParamEnclosure;
use rug::Rational;
fn main() {
    let rho: [Rational; 3] = std::array::from_fn(|i| rps3::robot::parse_positive_rational(["3.7", "3.1", "3.5"][i]).unwrap());
    let sys = dkp_system(&Design::unit(), Om::One);
    let n = 2000;
    let t = std::time::Instant::now();
    for _ in 0..n { std::hint::black_box(ParamEnclosure::from_rho(&rho)); }
    println!("from_rho {:.2} us", t.elapsed().as_secs_f64() * 1e6 / n as f64);
    let t = std::time::Instant::now();
    for _ in 0..n { std::hint::black_box(rps3::solve::reduced_form::form_for(&sys)); }
    println!("form_for {:.2} us", t.elapsed().as_secs_f64() * 1e6 / n as f64);
    let t = std::time::Instant::now();
    for _ in 0..n { std::hint::black_box(rps3::robot::z_abs_bound(&sys.design, &rho)); }
    println!("z bound {:.2} us", t.elapsed().as_secs_f64() * 1e6 / n as f64);
    let opts = rps3::solve::SolveOptions::default();
    let t = std::time::Instant::now();
    for _ in 0..200 { std::hint::black_box(rps3::solve::solve_with_system(&sys, &rho, &opts)); }
    println!("solve {:.2} us", t.elapsed().as_secs_f64() * 1e6 / 200.0);
    let o = rps3::solve::solve_with_system(&sys, &rho, &opts);
    let t = std::time::Instant::now();
    for _ in 0..200 { std::hint::black_box(serde_json::to_string(o.certificate.as_ref().unwrap()).unwrap()); }
    println!("json {:.2} us", t.elapsed().as_secs_f64() * 1e6 / 200.0);
}
