//! The modular gcd (`rps3::poly::modgcd`) against the subresultant gcd of `poly::gcd` (the slow
//! obvious method) on random polynomials, and exact identities: the gcd divides both inputs,
//! the cofactors are coprime, square-free parts and decompositions multiply back.

use proptest::prelude::*;
use rps3::poly::modgcd::{divide_exact_modular, gcd_modular, squarefree_decomposition_modular, squarefree_part_modular};
use rps3::poly::{parse_poly, MPoly};
use rug::Rational;

fn poly(n: usize, terms: &[(Vec<u32>, i64)]) -> MPoly {
    MPoly::from_terms(n, terms.iter().map(|(e, c)| (e.clone(), Rational::from(*c))))
}

/// Random polynomials in 3 variables, degree <= 3 per variable, up to 6 terms, small coefficients.
fn arb_poly() -> impl Strategy<Value = MPoly> {
    prop::collection::vec((prop::collection::vec(0u32..=3, 3), -9i64..=9), 1..6).prop_map(|t| poly(3, &t))
}

/// Nonconstant ones.
fn arb_nonconst() -> impl Strategy<Value = MPoly> {
    arb_poly().prop_filter("nonconstant", |p| !p.is_constant())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn agrees_with_subresultant_gcd(f in arb_nonconst(), g in arb_poly(), h in arb_poly()) {
        prop_assume!(!g.is_zero() && !h.is_zero());
        let a = &f * &g;
        let b = &f * &h;
        let m = gcd_modular(&a, &b);
        prop_assert_eq!(&m, &a.gcd(&b));
        // exact identities: m divides both, the cofactors are coprime, f divides m
        let ca = divide_exact_modular(&a.primitive_part(), &m).expect("gcd divides a");
        let cb = divide_exact_modular(&b.primitive_part(), &m).expect("gcd divides b");
        prop_assert!(gcd_modular(&ca, &cb).is_constant());
        prop_assert!(m.div_exact(&f.primitive_part()).is_some());
    }

    // (the subresultant square-free part is the slow side here: k <= 2 keeps the test short)
    #[test]
    fn squarefree_agrees(f in arb_nonconst(), g in arb_nonconst(), k in 1u32..=2) {
        let p = &f.pow(k + 1) * &g;
        let s = squarefree_part_modular(&p);
        prop_assert_eq!(&s, &p.squarefree_part());
        // the decomposition multiplies back to p up to a constant, factors square-free
        let dec = squarefree_decomposition_modular(&p);
        let mut prod = MPoly::one(3);
        for (q, e) in &dec {
            prop_assert!(!q.is_constant());
            prod = &prod * &q.pow(*e);
        }
        prop_assert_eq!(prod.primitive_part(), p.primitive_part());
    }

    #[test]
    fn division_agrees(h in arb_nonconst(), q in arb_nonconst(), r in arb_nonconst()) {
        let h = h.primitive_part();
        let a = &h * &q;
        prop_assert_eq!(divide_exact_modular(&a, &h), Some(q.clone()));
        // plus a remainder of lower degree in the main part: not divisible unless it is
        let b = &a + &r;
        prop_assert_eq!(divide_exact_modular(&b, &h), b.div_exact(&h));
    }
}

#[test]
fn known_gcds() {
    let v = ["x", "y", "z"];
    let p = |s: &str| parse_poly(s, &v).unwrap();
    assert_eq!(gcd_modular(&p("(x - 1)*(x + y)^2"), &p("(2*x - 2)*(x + y)*(x - y)")), p("(x - 1)*(x + y)"));
    // integer content of the leading coefficient: gcd(2x + y, ...) with lc 2
    assert_eq!(gcd_modular(&p("(2*x + y)*(x*z + 3)"), &p("(2*x + y)*(y^2 - z)")), p("2*x + y"));
    // coprime
    assert!(gcd_modular(&p("x^2 + y^2 + z^2 - 1"), &p("x*y*z - 2")).is_constant());
    // a gcd only in the content of one variable
    assert_eq!(gcd_modular(&p("(y - z)*(x^3 + y)"), &p("(y - z)*(x*z + 1)")), p("y - z"));
    // rational inputs: the result is normalized like primitive_part
    assert_eq!(gcd_modular(&p("1/2*x*y - 1/3*y"), &p("y^2")), p("y"));
    assert_eq!(squarefree_part_modular(&p("x^3*(y + 1)^2*(x - z)")), p("x*(y + 1)*(x - z)"));
}

/// Larger dense bivariate polynomials of the kind the CAD projection meets: a gcd of degree
/// 12 between products of degree ~ 36, against the subresultant gcd.
#[test]
fn larger_bivariate_gcd() {
    let v = ["x", "y"];
    let p = |s: &str| parse_poly(s, &v).unwrap();
    let f = p("(3*x^3*y - 7*x*y^2 + y^4 - 5*x + 2)*(x^2*y^3 - 11*y^2 + 13*x*y - 1)*(x^4 - y^3 + 17*x*y + 19)");
    let g = p("(x^5*y^2 - 23*x*y^3 + 29*y - x + 31)*(7*x^2 - 5*y^2 + x*y^4 - 3)");
    let h = p("(x^3 + y^3 - 37*x*y + 41)*(x^2*y^2 + 43*y - 47*x^3 + 1)");
    let a = &f * &g.pow(2);
    let b = &f * &h;
    let m = gcd_modular(&a, &b);
    assert_eq!(m, f.primitive_part());
    assert_eq!(m, a.gcd(&b));
    assert_eq!(squarefree_part_modular(&a), (&f * &g).primitive_part());
}

/// Timing of both gcds on pseudo-random inputs (run with --ignored --nocapture).
#[test]
#[ignore]
fn timing_both() {
    let mut s = 12345u64;
    let mut rnd = |m: u64| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s % m
    };
    let mut rp = |k: usize| {
        let t: Vec<(Vec<u32>, i64)> = (0..k).map(|_| ((0..3).map(|_| rnd(4) as u32).collect(), rnd(19) as i64 - 9)).collect();
        poly(3, &t)
    };
    for i in 0..20 {
        let (f, g, h) = (rp(5), rp(5), rp(5));
        if f.is_constant() || g.is_zero() || h.is_zero() {
            continue;
        }
        let (a, b) = (&f * &g, &f * &h);
        let t = std::time::Instant::now();
        let m = gcd_modular(&a, &b);
        let tm = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        let r = a.gcd(&b);
        let tr = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        let p = &f.pow(3) * &g;
        let sm = squarefree_part_modular(&p);
        let ts = t.elapsed().as_secs_f64();
        println!("{i}: gcd modular {tm:.3} s, subresultant {tr:.3} s, equal {}, sqfree modular {ts:.3} s, terms {}", m == r, sm.num_terms());
    }
}
