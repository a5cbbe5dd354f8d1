//! Prints the G equations of both operation modes at a joint position (analysis aid).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::search_system;
use rug::Rational;
fn main() {
    let rho: [Rational; 3] = std::array::from_fn(|i| rps3::robot::parse_positive_rational(["3.90", "3.24", "3.24"][i]).unwrap());
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        let ss = search_system(&sys, &rho);
        let names = ["z", "qa", "qb", "qc"];
        println!("OM{} vars {:?}", om.number(), names);
        for (k, g) in ss.g_polys.iter().enumerate() { println!("G{} = {}", k + 1, g.to_string_with(&names)); }
        println!("sumq = {}", sys.sum_q.to_string_with(&names));
    }
}
