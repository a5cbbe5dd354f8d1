//! Arithmetic of `MPoly`: hand-checked identities and proptest ring laws.

use proptest::prelude::*;
use rps3::poly::{det, parse_poly, MPoly};
use rug::Rational;

const XYZ: [&str; 3] = ["x", "y", "z"];

fn p(s: &str) -> MPoly {
    parse_poly(s, &XYZ).unwrap()
}
fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

#[test]
fn hand_checked_products_and_powers() {
    assert_eq!(&p("x + y") * &p("x - y"), p("x^2 - y^2"));
    assert_eq!(p("x + 1").pow(3), p("x^3 + 3*x^2 + 3*x + 1"));
    assert_eq!(p("1/2*x - 2/3").pow(2), p("1/4*x^2 - 2/3*x + 4/9"));
    assert_eq!(p("x*y - z").pow(0), MPoly::one(3));
    assert_eq!(p("0").pow(0), MPoly::one(3));
    assert_eq!(p("0").pow(5), MPoly::zero(3));
    assert_eq!((p("x") - p("x")), MPoly::zero(3));
    assert!((p("x") - p("x")).is_zero());
    assert_eq!(-p("x - 2*y"), p("2*y - x"));
    let mut a = p("x");
    a += p("y");
    a -= &p("2*x");
    a *= p("x + y");
    assert_eq!(a, p("y^2 - x^2"));
    // Products with large exponents exercise the unpacked path.
    assert_eq!(&p("x^40000000 + y") * &p("x^40000000 - y"), p("x^80000000 - y^2"));
    assert_eq!(p("2*x^3*y - 3*x*z^2").degree(), Some(4));
    assert_eq!(p("2*x^3*y - 3*x*z^2").degree_in(2), Some(2));
    assert_eq!(MPoly::zero(3).degree(), None);
    assert_eq!(p("2*x^3*y - 3*x*z^2").coeff(&[1, 0, 2]), q(-3, 1));
    assert_eq!(p("2*x^3*y - 3*x*z^2").coeff(&[1, 0, 1]), q(0, 1));
}

#[test]
fn derivative_substitute_eval_by_hand() {
    let f = p("x^3*y - 2*x*y^2 + 5");
    assert_eq!(f.derivative(0), p("3*x^2*y - 2*y^2"));
    assert_eq!(f.derivative(1), p("x^3 - 4*x*y"));
    assert_eq!(f.derivative(2), MPoly::zero(3));
    // x -> y + z
    assert_eq!(p("x^2 + x").substitute(0, &p("y + z")), p("y^2 + 2*y*z + z^2 + y + z"));
    // f(2, -1, 7) = 8*(-1) - 2*2*1 + 5 = -7
    assert_eq!(f.eval(&[q(2, 1), q(-1, 1), q(7, 1)]), q(-7, 1));
    assert_eq!(f.eval(&[q(1, 2), q(1, 3), q(0, 1)]), q(1, 24) - q(1, 9) + q(5, 1));
    assert_eq!(f.eval_var(0, &q(2, 1)), p("8*y - 4*y^2 + 5"));
    assert_eq!(f.eval_var(0, &q(2, 1)).nvars(), 3);
}

#[test]
fn coeffs_remap_compose_by_hand() {
    let f = p("x^2*y + 3*x*y^2 - y + 1");
    let c = f.coeffs_in(0);
    assert_eq!(c, vec![p("1 - y"), p("3*y^2"), p("y")]);
    assert_eq!(MPoly::from_coeffs_in(3, 0, &c), f);
    assert!(MPoly::zero(3).coeffs_in(1).is_empty());
    // x -> position 2, y -> 0, z -> 1 in a ring of 4 variables.
    let g = f.remap(4, &[2, 0, 1]);
    let w = ["a", "b", "c", "d"];
    assert_eq!(g, parse_poly("c^2*a + 3*c*a^2 - a + 1", &w).unwrap());
    // compose into 2 variables: x -> u + v, y -> u*v, z -> 7
    let uv = ["u", "v"];
    let images = [
        parse_poly("u + v", &uv).unwrap(),
        parse_poly("u*v", &uv).unwrap(),
        parse_poly("7", &uv).unwrap(),
    ];
    let h = p("x^2 - 2*y + z").compose(&images);
    assert_eq!(h, parse_poly("u^2 + v^2 + 7", &uv).unwrap());
}

#[test]
fn content_and_primitive_part() {
    let f = p("-6/5*x^2 + 4/15*y - 2");
    // gcd(18, 4, 30)/15 = 2/15; leading (x^2) coefficient negative.
    assert_eq!(f.content(), q(2, 15));
    assert_eq!(f.primitive_part(), p("9*x^2 - 2*y + 15"));
    assert_eq!(f.primitive_part().scale(&-f.content()), f);
    assert_eq!(MPoly::zero(3).content(), q(0, 1));
    assert!(MPoly::zero(3).primitive_part().is_zero());
    assert_eq!(p("3/7").primitive_part(), MPoly::one(3));
}

#[test]
fn rem_monic_by_hand() {
    // Modulo x^2 + y^2 - 1 in x: x^3 = x*(1 - y^2).
    let n = p("x^2 + y^2 - 1");
    assert_eq!(p("x^3 + x^2").rem_monic(&n, 0), p("x - x*y^2 + 1 - y^2"));
    // Modulo s^2 - 3 (s = z): z^5 = 9 z.
    assert_eq!(p("z^5 + z^2 + y").rem_monic(&p("z^2 - 3"), 2), p("9*z + 3 + y"));
    // A modulus monic in y whose lower coefficients involve x.
    let m = p("y^2 - x*y + x^2");
    let r = p("y^4").rem_monic(&m, 1);
    // y^2 = x y - x^2, y^3 = x y^2 - x^2 y = -x^3, y^4 = -x^3 y.
    assert_eq!(r, p("-x^3*y"));
}

#[test]
fn div_exact_by_hand() {
    let a = p("x^2 - y^2");
    assert_eq!(a.div_exact(&p("x - y")), Some(p("x + y")));
    assert_eq!(a.div_exact(&p("x + 2*y")), None);
    assert_eq!(p("x*y + x").div_exact(&p("x")), Some(p("y + 1")));
    assert_eq!(p("x*y + 1").div_exact(&p("x")), None);
    assert_eq!(p("x").div_exact(&MPoly::zero(3)), None);
    assert_eq!(MPoly::zero(3).div_exact(&p("x + 1")), Some(MPoly::zero(3)));
    assert_eq!(p("3*x + 6").div_exact(&p("3/2")), Some(p("2*x + 4")));
}

#[test]
fn wide_exponents_use_the_unpacked_paths() {
    // 23 bits per variable for 3 variables do not fit one u64 key.
    let a = p("x^3000000 + y^3000000 + z^3000000 + 1/2");
    let b = p("x^3000000*y - 2/3*z");
    let c = &a * &b;
    assert_eq!(c.num_terms(), 8);
    assert_eq!(c.coeff(&[6000000, 1, 0]), q(1, 1));
    assert_eq!(c.coeff(&[0, 0, 3000001]), q(-2, 3));
    assert_eq!(c.div_exact(&b), Some(a.clone()));
    assert_eq!(c.div_exact(&a), Some(b.clone()));
    assert_eq!((&c + &MPoly::one(3)).div_exact(&a), None);
    let x = [q(1, 1), q(-1, 1), q(1, 1)];
    assert_eq!(c.eval(&x), a.eval(&x) * b.eval(&x));
}

#[test]
fn det_by_hand() {
    let m = vec![vec![p("x"), p("y")], vec![p("z"), p("x")]];
    assert_eq!(det(&m), p("x^2 - y*z"));
    // A zero pivot forces a row swap.
    let m = vec![
        vec![p("0"), p("1"), p("x")],
        vec![p("1"), p("0"), p("y")],
        vec![p("z"), p("y"), p("0")],
    ];
    // det = 0*(0 - y^2) - 1*(0 - y z) + x*(y - 0) = y z + x y
    assert_eq!(det(&m), p("y*z + x*y"));
    let singular = vec![vec![p("x"), p("y")], vec![p("2*x"), p("2*y")]];
    assert!(det(&singular).is_zero());
}

#[test]
fn resultant_and_discriminant_by_hand() {
    // disc(a x^2 + b x + c) = b^2 - 4ac with a = y, b = z, c = 1
    assert_eq!(p("y*x^2 + z*x + 1").discriminant(0), p("z^2 - 4*y"));
    // cubic x^3 + y x + z: -4 y^3 - 27 z^2
    assert_eq!(p("x^3 + y*x + z").discriminant(0), p("-4*y^3 - 27*z^2"));
    // res_x(x - y, x - z) = lc(f)^1 * g(y) = y - z
    assert_eq!(p("x - y").resultant(&p("x - z"), 0), p("y - z"));
    // res_x(x^2 - y, x - z) = (z^2 - y) * ... : g = x - z, res(f, g) = (-1)^2 res(g, f) = f(z)
    assert_eq!(p("x^2 - y").resultant(&p("x - z"), 0), p("z^2 - y"));
    assert_eq!(p("x - z").resultant(&p("x^2 - y"), 0), p("z^2 - y"));
    // Common root: zero.
    assert!(p("x^2 - 1").resultant(&p("x^3 - x*y^2 + x - y"), 0).eval(&[q(0, 1), q(1, 1), q(0, 1)]) == 0);
    assert_eq!(p("y").resultant(&p("x^3 + 1"), 0), p("y^3"));
    assert_eq!(p("y").resultant(&p("z"), 0), MPoly::one(3));
}

#[test]
fn gcd_and_squarefree_by_hand() {
    assert_eq!(p("x + y").gcd(&p("x - y")), MPoly::one(3));
    let a = p("(x + y)^2*(x - z)*3");
    let b = p("(x + y)*(x - z)^3*y/2");
    assert_eq!(a.gcd(&b), p("(x + y)*(x - z)"));
    assert_eq!(p("2*x*y").gcd(&p("4*x*z")), p("x"));
    assert_eq!(p("y^2 - 1").gcd(&p("y*z - z")), p("y - 1"));
    assert_eq!(MPoly::zero(3).gcd(&p("-2*x - 4")), p("x + 2"));
    assert!(MPoly::zero(3).gcd(&MPoly::zero(3)).is_zero());
    assert_eq!(p("7").gcd(&p("x")), MPoly::one(3));
    // Variables only in the content: gcd(x*y + y, x*z + z) = x + 1.
    assert_eq!(p("x*y + y").gcd(&p("x*z + z")), p("x + 1"));
    assert_eq!(p("(x - y)^3*(z + 1)^2*(x + 2)").squarefree_part(), p("(x - y)*(z + 1)*(x + 2)"));
    assert_eq!(p("-4*y^2*(x^2 + 1)").squarefree_part(), p("y*(x^2 + 1)"));
}

// ---- proptest ring laws ----

/// Random polynomials in 3 variables: up to 5 terms, degree up to 3 per variable, coefficients
/// n/d with |n| <= 5, 1 <= d <= 4.
fn arb_poly() -> impl Strategy<Value = MPoly> {
    prop::collection::vec(((0u32..4, 0u32..4, 0u32..4), -5i64..=5, 1i64..=4), 0..6).prop_map(|ts| {
        MPoly::from_terms(3, ts.into_iter().map(|((a, b, c), n, d)| (vec![a, b, c], Rational::from((n, d)))))
    })
}
/// Smaller ones for the gcd tests (the recursive subresultant gcd swells quickly with degree).
fn arb_small_poly() -> impl Strategy<Value = MPoly> {
    prop::collection::vec(((0u32..3, 0u32..3, 0u32..3), -5i64..=5, 1i64..=4), 0..4).prop_map(|ts| {
        MPoly::from_terms(3, ts.into_iter().map(|((a, b, c), n, d)| (vec![a, b, c], Rational::from((n, d)))))
    })
}
fn arb_point() -> impl Strategy<Value = Vec<Rational>> {
    prop::collection::vec((-6i64..=6, 1i64..=5), 3).prop_map(|v| v.into_iter().map(|(n, d)| Rational::from((n, d))).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn ring_laws(a in arb_poly(), b in arb_poly(), c in arb_poly()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!(&(&a + &b) + &c, &a + &(&b + &c));
        prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
        prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
        prop_assert_eq!(&(&a - &b) + &b, a.clone());
        prop_assert_eq!(&a * &MPoly::one(3), a.clone());
        prop_assert!((&a * &MPoly::zero(3)).is_zero());
        prop_assert_eq!(a.clone() - b.clone(), -(&b - &a));
        prop_assert_eq!(a.pow(3), &(&a * &a) * &a);
    }

    #[test]
    fn eval_is_a_ring_homomorphism(a in arb_poly(), b in arb_poly(), x in arb_point()) {
        prop_assert_eq!((&a * &b).eval(&x), a.eval(&x) * b.eval(&x));
        prop_assert_eq!((&a + &b).eval(&x), a.eval(&x) + b.eval(&x));
        prop_assert_eq!((-&a).eval(&x), -a.eval(&x));
        // eval_var then eval agrees with eval.
        prop_assert_eq!(a.eval_var(1, &x[1]).eval(&x), a.eval(&x));
    }

    #[test]
    fn product_rule(a in arb_poly(), b in arb_poly(), v in 0usize..3) {
        let lhs = (&a * &b).derivative(v);
        let rhs = &(&a.derivative(v) * &b) + &(&a * &b.derivative(v));
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn compose_agrees_with_eval(a in arb_poly(), i0 in arb_poly(), i1 in arb_poly(), i2 in arb_poly(), x in arb_point()) {
        let images = [i0, i1, i2];
        let inner: Vec<Rational> = images.iter().map(|g| g.eval(&x)).collect();
        prop_assert_eq!(a.compose(&images).eval(&x), a.eval(&inner));
        // substitute is compose with the other variables fixed.
        let sub = a.substitute(1, &images[1]);
        let fixed = [MPoly::var(3, 0), images[1].clone(), MPoly::var(3, 2)];
        prop_assert_eq!(sub, a.compose(&fixed));
        // Substituting a constant (the eval_var shortcut) agrees with composing with it.
        let c = MPoly::constant(3, x[1].clone());
        let fixed = [MPoly::var(3, 0), c.clone(), MPoly::var(3, 2)];
        prop_assert_eq!(a.substitute(1, &c), a.compose(&fixed));
    }

    #[test]
    fn div_exact_inverts_mul(a in arb_poly(), b in arb_poly()) {
        prop_assume!(!b.is_zero());
        prop_assert_eq!((&a * &b).div_exact(&b), Some(a.clone()));
    }

    #[test]
    fn div_exact_rejects_non_multiples(a in arb_poly(), b in arb_poly(), x in arb_point()) {
        // a*b + 1 with b non-constant is never a multiple of b (it would make b a unit).
        prop_assume!(!b.is_constant());
        let c = &(&a * &b) + &MPoly::one(3);
        prop_assert_eq!(c.div_exact(&b), None);
        let _ = x;
    }

    #[test]
    fn rem_monic_properties(a in arb_poly(), t0 in arb_poly(), t1 in arb_poly(), v in 0usize..3) {
        // m = x_v^2 + t1 * x_v + t0 with t0, t1 free of x_v.
        let t0 = t0.eval_var(v, &Rational::from(0));
        let t1 = t1.eval_var(v, &Rational::from(0));
        let xv = MPoly::var(3, v);
        let m = &(&xv.pow(2) + &(&t1 * &xv)) + &t0;
        let r = a.rem_monic(&m, v);
        prop_assert!(r.degree_in(v).is_none_or(|d| d < 2));
        let diff = &a - &r;
        let qt = diff.div_exact(&m);
        prop_assert!(qt.is_some(), "a - rem is not a multiple of m");
        // Reducing a multiple of m gives zero; reducing twice changes nothing.
        prop_assert!((&a * &m).rem_monic(&m, v).is_zero());
        prop_assert_eq!(r.rem_monic(&m, v), r.clone());
    }

    #[test]
    fn gcd_of_multiples(a in arb_small_poly(), b in arb_small_poly(), c in arb_small_poly()) {
        prop_assume!(!c.is_zero());
        let ac = &a * &c;
        let bc = &b * &c;
        let g = ac.gcd(&bc);
        // c divides the gcd, which divides both; and gcd(ac, bc) = c * gcd(a, b) up to a unit.
        prop_assert!(g.div_exact(&c).is_some());
        if !ac.is_zero() {
            prop_assert!(ac.div_exact(&g).is_some());
        }
        if !bc.is_zero() {
            prop_assert!(bc.div_exact(&g).is_some());
        }
        prop_assert_eq!(&g, &(&c * &a.gcd(&b)).primitive_part());
        // The cofactors are coprime.
        if !ac.is_zero() && !bc.is_zero() {
            let u = ac.div_exact(&g).unwrap();
            let v = bc.div_exact(&g).unwrap();
            prop_assert_eq!(u.gcd(&v), MPoly::one(3));
        }
    }

    #[test]
    fn squarefree_part_of_products(a in arb_small_poly(), b in arb_small_poly()) {
        prop_assume!(!a.is_zero() && !b.is_zero());
        let f = &(&a * &a) * &b;
        let s = f.squarefree_part();
        // The square-free part divides f, and sqf(a^2 b) = sqf(a b).
        prop_assert!(f.div_exact(&s).is_some());
        prop_assert_eq!(s, (&a * &b).squarefree_part());
    }

    #[test]
    fn primitive_part_is_integral_and_proportional(a in arb_poly()) {
        prop_assume!(!a.is_zero());
        let pp = a.primitive_part();
        prop_assert!(pp.has_integer_coeffs());
        prop_assert!(pp.leading_coeff() > 0);
        prop_assert_eq!(pp.content(), Rational::from(1));
        let sign = if a.leading_coeff() < 0 { -a.content() } else { a.content() };
        prop_assert_eq!(pp.scale(&sign), a);
    }
}
