//! Debug probe: solutions and unresolved boxes of one search (tuning aid).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::bnb::{search, SearchLimits};
use rps3::solve::search_system;
use rug::Rational;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| rps3::robot::parse_positive_rational(&args[i + 1]).unwrap());
    let om = if args.get(4).map(|s| s == "2").unwrap_or(false) { Om::Two } else { Om::One };
    let sys = dkp_system(&Design::unit(), om);
    let ss = search_system(&sys, &rho);
    let mut lim = SearchLimits::default();
    lim.max_boxes = 20000;
    let res = search(&ss, &lim);
    println!("boxes {} sols {} unresolved {} newton {} kraw {}", res.stats.boxes, res.solutions.len(), res.unresolved.len(), res.stats.newton_tries, res.stats.krawczyk_tries);
    for s in &res.solutions { println!("sol center {:?} w {:e}", s.data.center, s.bx[1].width()); }
    for u in res.unresolved.iter().take(3) {
        println!("unres {:?}", u);
        let n = rps3::solve::narrow::narrow(&ss, u).map(|n| n.bx);
        println!("  narrowed {:?}", n);
    }
}
