//! Analysis probe: the reduced (W, U) search against the four-unknown search on random points.
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::reduced::{search, Limits2, ReducedSystem};
use rps3::solve::reduced_form::derive;
use rps3::solve::system::ParamEnclosure;
use rps3::solve::{solve_with_system, SolveOptions};
use rug::Rational;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(50);
    let mut seed: u64 = 12345;
    let mut next = || { seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); (seed >> 33) as f64 / (1u64 << 31) as f64 };
    let mut tot_boxes = [0usize; 2];
    let mut mism = 0;
    let (mut t_red, mut t_full) = (0.0, 0.0);
    for k in 0..n {
        let r = [2.5 + 2.0 * next(), 2.5 + 1.5 * next(), 2.5 + 1.5 * next()];
        let rho: [Rational; 3] = std::array::from_fn(|i| Rational::from((((r[i] * 100.0).round()) as i64, 100)));
        for (oi, om) in [Om::One, Om::Two].into_iter().enumerate() {
            let sys = dkp_system(&Design::unit(), om);
            let form = derive(&sys).expect("form");
            let p = ParamEnclosure::from_rho(&rho);
            let d = Rational::from(&rho[1] * &rho[1]) - Rational::from(&rho[2] * &rho[2]);
            let c2 = Rational::from(&d * &d) / 12u32;
            let c = rps3::interval::F64I::from_rational(&p.c_lo).hull(rps3::interval::F64I::from_rational(&p.c_hi));
            let t = std::time::Instant::now();
            let reps = 20;
            let mut res = None;
            for _ in 0..reps {
                let rs = ReducedSystem::new(&form, &p.a, &p.b, &c2, c);
                res = Some(search(&rs, Limits2::default()));
            }
            let res = res.unwrap();
            t_red += t.elapsed().as_secs_f64() / reps as f64;
            let t = std::time::Instant::now();
            let full = solve_with_system(&sys, &rho, &SolveOptions::default());
            t_full += t.elapsed().as_secs_f64();
            tot_boxes[oi] += res.boxes;
            if k == 0 {
                let mut h = std::collections::BTreeMap::new();
                for nd in &res.tree { let key = format!("{:?}", nd).split(|c: char| c == ' ' || c == '(' || c == '{').next().unwrap().to_string(); *h.entry(key).or_insert(0) += 1; }
                println!("OM{} leaves {:?}", om.number(), h);
                let t = std::time::Instant::now();
                for _ in 0..100 { let _ = ReducedSystem::new(&form, &p.a, &p.b, &c2, c); }
                println!("system build {:.4} ms", t.elapsed().as_secs_f64() * 10.0);
            }
            let count = if res.unresolved == 0 { Some(4 * res.sols.len()) } else { None };
            if count != Some(full.real_solutions) || k < 3 {
                if count != Some(full.real_solutions) { mism += 1; }
                println!("rho {:?} OM{} reduced {:?} (boxes {}, unres {}) full {}", r, om.number(), count, res.boxes, res.unresolved, full.real_solutions);
            }
        }
    }
    println!("points {n}: mismatches/undecided {mism}; mean boxes OM1 {} OM2 {}; reduced {:.4} ms per point&OM, full {:.4} ms", tot_boxes[0] / n, tot_boxes[1] / n, t_red * 1e3 / (2 * n) as f64, t_full * 1e3 / (2 * n) as f64);
}
#[allow(dead_code)]
fn unused() {}
