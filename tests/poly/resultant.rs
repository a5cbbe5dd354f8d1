//! Resultants, discriminants and determinants against the slow obvious methods: the Sylvester
//! determinant by cofactor expansion, discriminants from known roots.

use proptest::prelude::*;
use rps3::poly::matrix::{det_cofactor, resultant_sylvester, sylvester_matrix};
use rps3::poly::{det, parse_poly, MPoly};
use rug::Rational;

const XYZ: [&str; 3] = ["x", "y", "z"];

fn p(s: &str) -> MPoly {
    parse_poly(s, &XYZ).unwrap()
}

#[test]
fn discriminant_from_known_roots() {
    // disc of a (x - r1)(x - r2)(x - r3) = a^4 prod_{i<j} (ri - rj)^2.
    let f = p("(x - y)*(x - z)*(x - 1)");
    assert_eq!(f.discriminant(0), p("(y - z)^2*(y - 1)^2*(z - 1)^2"));
    let g = p("y*(x - z)*(x - 1)");
    assert_eq!(g.discriminant(0), p("y^2*(z - 1)^2"));
    let h = p("(x - y)*(x - z)*(x + z)*(x - 2)");
    let roots = [p("y"), p("z"), p("-z"), p("2")];
    let mut expected = MPoly::one(3);
    for i in 0..4 {
        for j in i + 1..4 {
            expected = &expected * &(&roots[i] - &roots[j]).pow(2);
        }
    }
    assert_eq!(h.discriminant(0), expected);
    assert_eq!(p("3*x + y").discriminant(0), MPoly::one(3));
    assert_eq!(p("y").discriminant(0), MPoly::one(3));
    assert!(MPoly::zero(3).discriminant(0).is_zero());
}

#[test]
fn resultant_from_known_roots() {
    // res(f, g) = lc(f)^deg g * prod g(roots of f)
    let f = p("2*(x - y)*(x - z)");
    let g = p("x^3 + x*y + 1");
    let gy = g.substitute(0, &p("y"));
    let gz = g.substitute(0, &p("z"));
    let expected = (&gy * &gz).scale(&Rational::from(8));
    assert_eq!(f.resultant(&g, 0), expected);
    // swapping: res(g, f) = (-1)^(2*3) res(f, g)
    assert_eq!(g.resultant(&f, 0), expected);
    // odd degrees: sign flips
    let a = p("x^3 - y");
    let b = p("x - z");
    assert_eq!(a.resultant(&b, 0), -b.resultant(&a, 0));
}

#[test]
fn sylvester_matrix_shape() {
    let m = sylvester_matrix(&p("x^2 + 2*x + 3"), &p("5*x + 7"), 0);
    let rows: Vec<Vec<String>> = m.iter().map(|r| r.iter().map(|c| c.to_string_with(&XYZ)).collect()).collect();
    assert_eq!(rows, vec![vec!["1", "2", "3"], vec!["5", "7", "0"], vec!["0", "5", "7"]]);
}

/// Random polynomials in 3 variables with degree up to `maxdeg` in each, few terms, small
/// rational coefficients.
fn arb_poly(maxdeg: u32, maxterms: usize) -> impl Strategy<Value = MPoly> {
    prop::collection::vec(((0..=maxdeg, 0..=2u32, 0..=2u32), -4i64..=4, 1i64..=3), 0..=maxterms).prop_map(|ts| {
        MPoly::from_terms(3, ts.into_iter().map(|((a, b, c), n, d)| (vec![a, b, c], Rational::from((n, d)))))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn subresultant_matches_sylvester(f in arb_poly(3, 5), g in arb_poly(3, 5), var in 0usize..3) {
        let fast = f.resultant(&g, var);
        let slow = resultant_sylvester(&f, &g, var);
        prop_assert_eq!(&fast, &slow);
        if !f.is_zero() && !g.is_zero() {
            let m = sylvester_matrix(&f, &g, var);
            if !m.is_empty() && m.len() <= 5 {
                prop_assert_eq!(&fast, &det_cofactor(&m));
            }
        }
    }

    #[test]
    fn subresultant_matches_sylvester_with_degree_gaps(f in arb_poly(7, 4), g in arb_poly(5, 3)) {
        // Sparse polynomials of higher degree give abnormal sequences (degree drops above 1).
        prop_assert_eq!(f.resultant(&g, 0), resultant_sylvester(&f, &g, 0));
    }

    #[test]
    fn resultant_of_common_factor_is_zero(f in arb_poly(2, 3), g in arb_poly(2, 3), h in arb_poly(2, 3)) {
        prop_assume!(h.degree_in(0).unwrap_or(0) > 0);
        prop_assert!((&f * &h).resultant(&(&g * &h), 0).is_zero());
    }

    #[test]
    fn discriminant_matches_sylvester(f in arb_poly(4, 5)) {
        let deg = f.degree_in(0).unwrap_or(0);
        prop_assume!(deg >= 1);
        let lc = f.coeffs_in(0).pop().unwrap();
        let r = resultant_sylvester(&f, &f.derivative(0), 0);
        let sign = if (deg * (deg - 1) / 2) % 2 == 1 { -1 } else { 1 };
        prop_assert_eq!(&f.discriminant(0) * &lc, r.scale(&Rational::from(sign)));
    }

    #[test]
    fn bareiss_matches_cofactor(n in 1usize..=5, entries in prop::collection::vec(arb_poly(2, 3), 25)) {
        let m: Vec<Vec<MPoly>> = (0..n).map(|i| entries[i * 5..i * 5 + n].to_vec()).collect();
        prop_assert_eq!(det(&m), det_cofactor(&m));
    }

    #[test]
    fn bareiss_with_zero_pivots(n in 2usize..=5, entries in prop::collection::vec(prop_oneof![Just(MPoly::zero(3)), arb_poly(1, 2)], 25)) {
        let m: Vec<Vec<MPoly>> = (0..n).map(|i| entries[i * 5..i * 5 + n].to_vec()).collect();
        prop_assert_eq!(det(&m), det_cofactor(&m));
    }
}
