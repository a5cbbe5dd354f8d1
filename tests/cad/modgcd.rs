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

mod resultants {
    use super::*;
    use rps3::poly::modres::{discriminant_modular, resultant_modular};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

        /// Same polynomial as the subresultant PRS (`MPoly::resultant`), every variable as main.
        #[test]
        fn resultant_agrees(p in arb_nonconst(), q in arb_nonconst(), var in 0usize..3) {
            prop_assert_eq!(resultant_modular(&p, &q, var), p.resultant(&q, var));
            prop_assert_eq!(discriminant_modular(&p, var), p.discriminant(var));
        }
    }

    #[test]
    fn known_resultants() {
        let v = ["x", "a", "b", "c"];
        let p = |s: &str| parse_poly(s, &v).unwrap();
        assert_eq!(discriminant_modular(&p("a*x^2 + b*x + c"), 0), p("b^2 - 4*a*c"));
        assert_eq!(discriminant_modular(&p("x^3 + b*x + c"), 0), p("-4*b^3 - 27*c^2"));
        // a leading coefficient vanishing at many grid points: a = 0 on the grid's first points
        // does not matter (formal-degree Sylvester determinant there)
        let q = p("(a - 1)*(a - 2)*x^2 + b*x - c");
        assert_eq!(resultant_modular(&q, &p("x - b"), 0), q.resultant(&p("x - b"), 0));
        assert_eq!(discriminant_modular(&q, 0), q.discriminant(0));
    }
}

/// Barrett products against the obvious u128 remainder, for large and small moduli.
#[test]
fn barrett_products() {
    use rps3::poly::modgcd::Fp;
    let mut s = 88172645463325252u64;
    for p in [(1u64 << 62) - 57, (1u64 << 61) + 15, 1_000_000_007, 65537, 3] {
        let f = Fp::new(p);
        for _ in 0..20000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let a = s % p;
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let b = if s % 7 == 0 { p - 1 } else { s % p };
            assert_eq!(f.mul(a, b), ((a as u128 * b as u128) % p as u128) as u64, "p = {p}, a = {a}, b = {b}");
        }
        assert_eq!(f.mul(p - 1, p - 1), 1 % p);
    }
}

/// The critical values of a projection isolated through a coprime basis of its level-1
/// polynomials agree with isolating their square-free product directly (the obvious method).
#[test]
fn critical_values_through_a_coprime_basis() {
    use rps3::cad::project3d::{coprime_basis, Projection3d};
    use rps3::cad::slice::roots_inside;
    use rps3::poly::upoly::UPoly;
    let l1 = vec![
        UPoly::from_integer_roots(&[1, 2]),
        UPoly::from_integer_roots(&[2, 3]),
        &UPoly::from_integer_roots(&[0, 2]) * &UPoly::from_i64s(&[-2, 0, 1]), // x (x-2) (x^2-2)
        UPoly::from_i64s(&[-3, 0, 1]),                                     // x^2 - 3
        &UPoly::from_i64s(&[-2, 0, 1]) * &UPoly::from_integer_roots(&[5]),
    ];
    let basis = coprime_basis(&l1);
    for i in 0..basis.len() {
        for j in 0..i {
            assert!(basis[i].gcd(&basis[j]).is_constant(), "basis not coprime");
        }
    }
    let mut prod = UPoly::one();
    for p in &l1 {
        prod = &prod * p;
    }
    let combined = prod.square_free_part().primitive_part();
    let proj = Projection3d { level2: vec![], level1: l1, steps: vec![] };
    let (lo, hi) = (Rational::from(-1), Rational::from(4));
    let got = proj.critical(&lo, &hi, 30);
    let want = roots_inside(&combined, &lo, &hi);
    let f = |v: &[rps3::roots::AlgebraicReal]| v.iter().map(|a| a.to_f64()).collect::<Vec<_>>();
    assert_eq!(got.len(), want.len(), "{:?} vs {:?}", f(&got), f(&want));
    assert_eq!(got.len(), 6); // 0, 1, sqrt2, sqrt3, 2, 3
    for (mut a, b) in got.into_iter().zip(want) {
        let (blo, bhi) = b.enclosure();
        let (alo, ahi) = a.enclosure();
        assert!(a.cmp_rational(&Rational::from(&blo - Rational::from(1))) == std::cmp::Ordering::Greater && alo <= bhi && blo <= ahi, "different roots");
        // each enclosure isolates exactly one root of the combined polynomial
        assert_eq!(roots_inside(&combined, &alo, &ahi).len() + usize::from(alo == ahi), 1);
    }
}
