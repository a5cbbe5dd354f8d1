//! The cusp curves with exact equations (issue 15, item 4; `cad::cusp_curves`, `rps3 cusps --curve`).
//!
//! Claims tested, OM2 of the paper's robot: the cusps of the slices rho1 = 3/2, 5/2, 7/2, 9/2 lie
//! on exactly three projection polynomials, u2 = u1, u2 = u1 + 9 and u2 = u1 - 9 (so the cusp
//! curves are lines in the squared lengths); each cusp has a real pose proven by Krawczyk; and
//! the other coordinate, which the assignment does not use, satisfies the line's second equation
//! (u3 = u1 + 9, u3 = u1, u3 = u1 - 9 respectively) within the isolating boxes.

use rps3::cad::cusp_curves::cusp_curves;
use rps3::robot::{Design, Om};
use rug::Rational;

#[test]
fn om2_cusp_curves_are_three_lines_in_squared_lengths() {
    let q = |n: i64, d: i64| Rational::from((n, d));
    let bbox = [q(1, 1), q(5, 1), q(1, 100), q(6, 1), q(1, 100), q(6, 1)];
    let rho1s = [q(3, 2), q(5, 2), q(7, 2), q(9, 2)];
    let c = cusp_curves(&Design::unit(), Om::Two, &bbox, &rho1s, std::time::Duration::from_secs(120)).expect("projection");
    assert!(c.unassigned.is_empty(), "{:?}", c.unassigned);
    let mut projections: Vec<&str> = c.curves.iter().map(|k| k.projection.as_str()).collect();
    projections.sort_unstable();
    assert_eq!(projections, vec!["u1 - u2", "u1 - u2 + 9", "u1 - u2 - 9"]);
    for k in &c.curves {
        // u3 - u1 on this curve, from the other line equation
        let offset = match k.projection.as_str() {
            "u1 - u2" => 9.0,
            "u1 - u2 + 9" => 0.0,
            _ => -9.0,
        };
        assert!(!k.cusps.is_empty());
        for p in &k.cusps {
            assert_eq!(p.real_pose, "krawczyk", "{p:?}");
            let r1: Rational = p.rho1.parse().unwrap();
            let u1 = Rational::from(&r1 * &r1).to_f64();
            let (lo, hi): (f64, f64) = (p.u3[0].parse::<Rational>().unwrap().to_f64(), p.u3[1].parse::<Rational>().unwrap().to_f64());
            assert!(lo - 1e-9 <= u1 + offset && u1 + offset <= hi + 1e-9, "{}: u3 in [{lo}, {hi}], u1 + {offset} = {}", k.projection, u1 + offset);
        }
    }
    // the two mirror lines (rho2 <-> rho3) carry a cusp on each of the four slices
    assert!(c.curves.iter().filter(|k| k.projection != "u1 - u2 - 9").all(|k| k.cusps.len() == 4));
}
