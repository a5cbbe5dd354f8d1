//! Analysis probe: leaf boxes of one reduced search (W, U, width, kind).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::reduced::{search, Limits2, Node2, ReducedSystem};
use rps3::solve::reduced_form::derive;
use rps3::solve::system::ParamEnclosure;
use rps3::interval::F64I;
use rug::Rational;
fn walk(t: &[Node2], i: &mut usize, b: [F64I; 2]) {
    let n = &t[*i];
    *i += 1;
    match n {
        Node2::Split { dim, at } => {
            let (mut lo, mut hi) = (b, b);
            lo[*dim as usize] = F64I::new(b[*dim as usize].lo, *at);
            hi[*dim as usize] = F64I::new(*at, b[*dim as usize].hi);
            walk(t, i, lo);
            walk(t, i, hi);
        }
        k => println!("{:.4} {:.4} {:.4} {:.4} {}", b[0].lo, b[0].hi, b[1].lo, b[1].hi, format!("{:?}", k).chars().take(12).collect::<String>()),
    }
}
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| rps3::robot::parse_positive_rational(&a[i + 1]).unwrap());
    let om = if a.get(4).map(|s| s.as_str()) == Some("2") { Om::Two } else { Om::One };
    let sys = dkp_system(&Design::unit(), om);
    let form = derive(&sys).unwrap();
    let p = ParamEnclosure::from_rho(&rho);
    let d = Rational::from(&rho[1] * &rho[1]) - Rational::from(&rho[2] * &rho[2]);
    let c2 = Rational::from(&d * &d) / 12u32;
    let c = F64I::from_rational(&p.c_lo).hull(F64I::from_rational(&p.c_hi));
    let rs = ReducedSystem::new(&form, &p.a, &p.b, &c2, c);
    let res = search(&rs, Limits2::default());
    walk(&res.tree, &mut 0, [F64I::new(0.0, 1.0), F64I::new(0.0, 1.0)]);
    for s in &res.sols { println!("sol {:?} {:?}", s.bx, s.approx); }
    println!("C1 {:?}\nC3 {:?}", rs.eqs[0].terms.iter().map(|t| (t.0, t.1, t.2.mid())).collect::<Vec<_>>(), rs.eqs[1].terms.iter().map(|t| (t.0, t.1, t.2.mid())).collect::<Vec<_>>());
}
