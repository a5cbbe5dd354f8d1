//! The cube-chart certificate (rps3/aspects/2): its building blocks against slower obvious
//! methods (exact rational arithmetic), and rejection of tampered certificates.

use rps3::robot::{dkp_system, Design, Om};
use rps3::verify::aspects::*;
use rug::Rational;

#[test]
#[ignore]
fn explore_face_polys() {
    for om in [Om::One, Om::Two] {
        let cp = CubePolys::new(&Design::unit(), om).unwrap();
        let f1 = &cp.f[1];
        let at0 = f1.eval_var(2, &Rational::new());
        println!("{om:?} dq {} F0 terms {} F1 terms {} F1(v=0) zero? {}", cp.dq, cp.f[0].num_terms(), f1.num_terms(), at0.is_zero());
        let d = dkp_system(&Design::unit(), om).jac_det;
        println!("D terms {}", d.num_terms());
    }
}
