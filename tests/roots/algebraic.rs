//! Algebraic numbers: exact signs and comparisons, checked against known identities and
//! against Sturm counts with the slow primitive-PRS gcd.

use proptest::prelude::*;
use rps3::poly::upoly::UPoly;
use rps3::roots::{count_roots_sturm, real_roots, AlgebraicReal};
use rug::{Integer, Rational};
use std::cmp::Ordering;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}
fn p(c: &[i64]) -> UPoly {
    UPoly::from_i64s(c)
}

fn sqrt2() -> AlgebraicReal {
    AlgebraicReal::from_interval(&p(&[-2, 0, 1]), &q(1, 1), &q(2, 1)).unwrap()
}

#[test]
fn sqrt2_against_rationals() {
    let s = sqrt2();
    assert!(!s.is_rational());
    // 99/70 = 1.41428... > sqrt 2 > 1.4142 = 7071/5000; 577/408 > sqrt2 (Pell convergents
    // alternate: 577^2 - 2*408^2 = 1)
    assert_eq!(s.cmp_rational_ref(&q(99, 70)), Ordering::Less);
    assert_eq!(s.cmp_rational_ref(&q(7071, 5000)), Ordering::Greater);
    assert_eq!(s.cmp_rational_ref(&q(577, 408)), Ordering::Less);
    assert_eq!(s.cmp_rational_ref(&q(665857, 470832)), Ordering::Less);
    assert_eq!(s.cmp_rational_ref(&q(1393, 985)), Ordering::Greater);
    assert!(s < AlgebraicReal::from(q(99, 70)));
    assert!(s > AlgebraicReal::from(q(7071, 5000)));
    assert_eq!(s.signum(), Ordering::Greater);
    // f64 value and outward f64 enclosure
    assert_eq!(s.to_f64(), std::f64::consts::SQRT_2);
    let (lo, hi) = s.enclosure_f64();
    let (l, h) = (Rational::from_f64(lo).unwrap(), Rational::from_f64(hi).unwrap());
    assert!(Rational::from(&l * &l) < 2 && Rational::from(&h * &h) > 2);
    let mut t = s.clone();
    t.refine_bits(200);
    assert!(t.width() <= Rational::from((Integer::from(1), Integer::from(1) << 200u32)));
    let (lo, hi) = t.enclosure();
    assert!(Rational::from(&lo * &lo) < 2 && Rational::from(&hi * &hi) > 2);
    assert!(s.to_string().contains("x^2 - 2"), "{s}");
}

#[test]
fn signs_at_sqrt2() {
    let mut s = sqrt2();
    assert_eq!(s.sign_of(&p(&[-2, 0, 1])), Ordering::Equal);
    assert_eq!(s.sign_of(&p(&[0, -2, 0, 1])), Ordering::Equal); // x^3 - 2x
    assert_eq!(s.sign_of(&p(&[-99, 70])), Ordering::Less); // 70x - 99
    assert_eq!(s.sign_of(&p(&[-7071, 5000])), Ordering::Greater);
    // (x^2 - 2)^2 + (x - 1): positive
    let f = &p(&[-2, 0, 1]) * &p(&[-2, 0, 1]) + p(&[-1, 1]);
    assert_eq!(s.sign_of(&f), Ordering::Greater);
    // x^2 - 2 - 10^-40 scaled: negative at sqrt2, by a hair
    let ten40 = Integer::from(10).pow_ref_(40);
    let g = UPoly::from_coeffs(vec![-Integer::from(&ten40 * 2) - 1, Integer::new(), ten40.clone()]);
    assert_eq!(s.sign_of(&g), Ordering::Less);
    assert_eq!(s.sign_of(&-g), Ordering::Greater);
    assert_eq!(s.sign_of(&UPoly::zero()), Ordering::Equal);
}

/// pow helper (rug's Pow trait made explicit).
trait PowRef {
    fn pow_ref_(&self, e: u32) -> Integer;
}
impl PowRef for Integer {
    fn pow_ref_(&self, e: u32) -> Integer {
        use rug::ops::Pow;
        Integer::from(Pow::pow(self, e))
    }
}

#[test]
fn equal_numbers_from_different_polynomials() {
    let s = sqrt2();
    // sqrt 2 as a root of x^4 - 4 and of (x^2 - 2)(x - 3)(x + 1)
    let a = AlgebraicReal::from_interval(&p(&[-4, 0, 0, 0, 1]), &q(0, 1), &q(3, 1)).unwrap();
    let b = AlgebraicReal::from_interval(
        &(&(&p(&[-2, 0, 1]) * &p(&[-3, 1])) * &p(&[1, 1])),
        &q(13, 10),
        &q(3, 2),
    )
    .unwrap();
    assert_eq!(s.cmp(&a), Ordering::Equal);
    assert_eq!(a.cmp(&b), Ordering::Equal);
    assert_eq!(s, b);
    // -sqrt2 differs, and sqrt2 + 10^-30 root differs: (x - 10^-30)^2 - 2 scaled
    let m = AlgebraicReal::from_interval(&p(&[-4, 0, 0, 0, 1]), &q(-3, 1), &q(0, 1)).unwrap();
    assert!(m < s);
    let e = Integer::from(10).pow_ref_(30);
    // (e x - 1)^2 - 2 e^2 = e^2 x^2 - 2 e x + 1 - 2 e^2, root 1/e + sqrt 2
    let f = UPoly::from_coeffs(vec![
        Integer::from(1) - Integer::from(&e * &e) * 2,
        Integer::from(&e * -2),
        Integer::from(&e * &e),
    ]);
    let c = AlgebraicReal::from_interval(&f, &q(1, 1), &q(2, 1)).unwrap();
    assert!(c > s);
    assert!(s < c);
    // cube root of 2 < sqrt 2 < golden ratio
    let cbrt2 = AlgebraicReal::from_interval(&p(&[-2, 0, 0, 1]), &q(1, 1), &q(2, 1)).unwrap();
    let phi = AlgebraicReal::from_interval(&p(&[-1, -1, 1]), &q(1, 1), &q(2, 1)).unwrap();
    let mut v = vec![phi.clone(), s.clone(), cbrt2.clone(), AlgebraicReal::from(q(3, 2))];
    v.sort();
    assert_eq!(v[0], cbrt2);
    assert_eq!(v[1], s);
    assert_eq!(v[2], AlgebraicReal::from(q(3, 2)));
    assert_eq!(v[3], phi);
    // phi^2 - phi - 1 = 0 through a multiple
    assert_eq!(phi.sign_of_poly(&(&p(&[-1, -1, 1]) * &p(&[5, 0, 7]))), Ordering::Equal);
}

#[test]
fn from_interval_rejects_non_isolating() {
    let f = p(&[-2, 0, 1]);
    assert!(AlgebraicReal::from_interval(&f, &q(-2, 1), &q(2, 1)).is_none());
    assert!(AlgebraicReal::from_interval(&f, &q(2, 1), &q(3, 1)).is_none());
    assert!(AlgebraicReal::from_interval(&UPoly::zero(), &q(0, 1), &q(1, 1)).is_none());
    // a rational root is returned as a rational
    let r = AlgebraicReal::from_interval(&p(&[-1, 3]), &q(0, 1), &q(1, 1)).unwrap();
    assert_eq!(r.as_rational(), Some(&q(1, 3)));
}

/// Sign of q at a root of f, by the slow route: the primitive-PRS gcd and Sturm counts.
fn slow_sign(f: &UPoly, a: &AlgebraicReal, qq: &UPoly) -> Ordering {
    if let Some(x) = a.as_rational() {
        return qq.sign_at(x);
    }
    let mut a = a.clone();
    let g = f.square_free_part().gcd_prs(qq);
    let (lo, hi) = a.enclosure();
    if !g.is_constant() && count_roots_sturm(&g, &lo, &hi) == 1 {
        return Ordering::Equal;
    }
    loop {
        let (lo, hi) = a.enclosure();
        if lo == hi {
            return qq.sign_at(&lo);
        }
        let s = qq.sign_at(&lo);
        if s != Ordering::Equal && count_roots_sturm(qq, &lo, &hi) == 0 {
            return s;
        }
        a.refine();
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn signs_agree_with_sturm(a in prop::collection::vec(-9i64..10, 2..5),
                              b in prop::collection::vec(-9i64..10, 2..6),
                              c in prop::collection::vec(-9i64..10, 1..6)) {
        let (pa, pb, pc) = (p(&a), p(&b), p(&c));
        prop_assume!(!pa.is_constant() && !pb.is_zero() && !pc.is_zero());
        let f = &pa * &pb;
        let g = &pa * &pc; // shares the factor pa with f
        let h = &pb + &pc;
        for r in real_roots(&f) {
            for qq in [&g, &h, &pc] {
                if qq.is_zero() { continue; }
                let fast = r.sign_of_poly(qq);
                prop_assert_eq!(fast, slow_sign(&f, &r, qq), "f = {}, q = {}, root {}", f, qq, r);
            }
        }
    }

    #[test]
    fn comparisons_are_consistent(a in prop::collection::vec(-9i64..10, 2..6),
                                  b in prop::collection::vec(-9i64..10, 2..6)) {
        let (pa, pb) = (p(&a), p(&b));
        prop_assume!(!pa.is_constant() && !pb.is_constant());
        // roots of pa, of pb, and of pa*pb (which contains both lists exactly)
        let ra = real_roots(&pa);
        let rb = real_roots(&pb);
        let rab = real_roots(&(&pa * &pb));
        let mut merged: Vec<AlgebraicReal> = ra.iter().chain(rb.iter()).cloned().collect();
        merged.sort();
        merged.dedup();
        prop_assert_eq!(merged.len(), rab.len());
        for (x, y) in merged.iter().zip(rab.iter()) {
            prop_assert_eq!(x.cmp(y), Ordering::Equal, "{} vs {}", x, y);
            // and the enclosures agree: refine both, they must overlap
            let (mut x2, mut y2) = (x.clone(), y.clone());
            x2.refine_bits(80);
            y2.refine_bits(80);
            let (xl, xh) = x2.enclosure();
            let (yl, yh) = y2.enclosure();
            prop_assert!(xl <= yh && yl <= xh);
        }
        for w in rab.windows(2) {
            prop_assert_eq!(w[0].cmp(&w[1]), Ordering::Less);
            prop_assert!(w[0].to_f64() <= w[1].to_f64());
        }
    }
}

#[test]
fn quadratic_refinement_to_many_bits() {
    let mut s = sqrt2();
    s.refine_bits(2000);
    let (lo, hi) = s.enclosure();
    let w = Rational::from(&hi - &lo);
    assert!(w <= Rational::from((Integer::from(1), Integer::from(1) << 2000u32)));
    assert!(Rational::from(&lo * &lo) < 2 && Rational::from(&hi * &hi) > 2);
    // a rational root inside a non-dyadic starting interval is hit or enclosed
    let f = &p(&[-1, 3]) * &p(&[-5, 0, 1]); // roots 1/3, +-sqrt 5
    let mut r = AlgebraicReal::from_interval(&f, &q(1, 7), &q(1, 2)).unwrap();
    r.refine_bits(300);
    assert_eq!(r.cmp_rational(&q(1, 3)), Ordering::Equal);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// QIR and plain bisection refine to enclosures that both hold the root (Sturm count 1).
    #[test]
    fn qir_agrees_with_bisection(c in prop::collection::vec(-20i64..20, 3..12), bits in 10u32..200) {
        let f = p(&c);
        prop_assume!(!f.is_constant());
        let g = f.square_free_part();
        for a in real_roots(&f) {
            let mut fast = a.clone();
            fast.refine_bits(bits);
            let mut slow = a.clone();
            let w = Rational::from((Integer::from(1), Integer::from(1) << bits));
            while slow.width() > w { slow.refine(); }
            let (fl, fh) = fast.enclosure();
            let (sl, sh) = slow.enclosure();
            prop_assert!(fast.width() <= w);
            prop_assert!(fl <= sh && sl <= fh, "disjoint enclosures for {}", f);
            if fl < fh {
                prop_assert_eq!(count_roots_sturm(&g, &fl, &fh), 1);
                prop_assert_ne!(g.sign_at(&fh), Ordering::Equal);
            } else {
                prop_assert_eq!(g.sign_at(&fl), Ordering::Equal);
            }
        }
    }
}
