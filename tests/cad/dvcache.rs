//! The DV polynomials embedded from certs/dv_om{1,2}.json (used by the CAD so it does not
//! recompute the DV) are exactly what `crate::elim` computes now: a stale certificate fails here.
use rps3::cad::dvcache::{dv_poly, slice_poly};
use rps3::elim::discriminant_variety;
use rps3::robot::Om;
use rug::Rational;

#[test]
fn embedded_dv_is_the_computed_dv() {
    for om in [Om::One, Om::Two] {
        let fresh = discriminant_variety(om).expect("DV");
        let cached = dv_poly(om).expect("embedded DV");
        assert_eq!(cached.poly, fresh.poly, "{om:?}: embedded DV polynomial differs");
        assert_eq!(cached.factors.len(), fresh.factors.len(), "{om:?}: factor count");
        for f in &fresh.factors {
            assert!(cached.factors.contains(f), "{om:?}: factor missing");
        }
        let r = Rational::from(3);
        assert_eq!(slice_poly(cached, 0, &r), rps3::elim::slice::slice(&fresh, 0, &r).poly);
    }
}
