//! Interval arithmetic on specific values whose exact answers are known by hand.

use rps3::interval::{
    eval_best, eval_centered, eval_natural, gradient_natural, CompiledPoly, Interval, MpfrI, Prec, F64I,
};
use rps3::poly::MPoly;
use rug::Rational;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn poly(nvars: usize, terms: &[(&[u32], Rational)]) -> MPoly {
    MPoly::from_terms(nvars, terms.iter().map(|(e, c)| (e.to_vec(), c.clone())))
}

fn tenths_sum<I: Interval>(ctx: &I::Ctx) {
    let t = I::from_rational(&q(1, 10), ctx);
    let s = t.add(&t).add(&t);
    assert!(s.contains_rational(&q(3, 10)), "{s:?}");
    // 1/10 is not dyadic: an enclosure that is a point would be wrong.
    assert!(!t.contains_rational(&q(1, 10)) || t.lo_rational() != t.hi_rational());
    // 3 * 1/10 by multiplication too.
    assert!(t.mul(&I::from_rational(&q(3, 1), ctx)).contains_rational(&q(3, 10)));
}

#[test]
fn three_tenths_at_every_precision() {
    tenths_sum::<F64I>(&());
    for prec in [2u32, 11, 24, 53, 113, 256, 2048] {
        tenths_sum::<MpfrI>(&Prec(prec));
    }
}

/// x holds [lo, hi] and overshoots it by at most 2^-40 relative on each side (F64I always
/// moves one ulp out, MPFR only when inexact).
fn holds_tightly<I: Interval>(x: &I, lo: i64, hi: i64) -> bool {
    let slack = q(lo.abs().max(hi.abs()).max(1), 1 << 40);
    let (l, h) = (x.lo_rational().unwrap(), x.hi_rational().unwrap());
    l <= lo && Rational::from(&l + &slack) >= lo && h >= hi && Rational::from(&h - &slack) <= hi
}

fn straddling_powers<I: Interval>(ctx: &I::Ctx) {
    let x = I::from_rational_bounds(&q(-2, 1), &q(1, 1), ctx);
    let x4 = x.powi(4);
    assert_eq!(x4.lo_rational(), Some(q(0, 1)), "even power is never negative and reaches 0");
    assert!(holds_tightly(&x4, 0, 16), "{x4:?}");
    assert!(holds_tightly(&x.powi(3), -8, 1), "{:?}", x.powi(3));
    assert!(holds_tightly(&x.powi(6), 0, 64));
    assert!(holds_tightly(&x.powi(7), -128, 1));
    let x2 = x.sqr();
    assert_eq!(x2.lo_rational(), Some(q(0, 1)));
    assert!(holds_tightly(&x2, 0, 4));
    // Negative interval: even powers flip, odd ones stay negative.
    let y = I::from_rational_bounds(&q(-3, 1), &q(-1, 1), ctx);
    assert!(holds_tightly(&y.sqr(), 1, 9));
    assert!(holds_tightly(&y.powi(4), 1, 81));
    assert!(holds_tightly(&y.powi(5), -243, -1));
    assert!(holds_tightly(&y.powi(0), 1, 1));
    // x * x does not know the dependency: it reaches -2, while sqr starts at 0.
    assert!(holds_tightly(&x.mul(&x), -2, 4));
}

#[test]
fn powers_of_straddling_and_negative_intervals() {
    straddling_powers::<F64I>(&());
    for prec in [53u32, 113, 256] {
        straddling_powers::<MpfrI>(&Prec(prec));
    }
}

#[test]
fn sqrt_and_div_known_values() {
    for prec in [53u32, 256] {
        let two = MpfrI::from_rational(&q(2, 1), prec);
        let r = two.sqrt().unwrap();
        // r.lo^2 <= 2 <= r.hi^2, and the enclosure is about one ulp wide.
        let lo = r.lo_rational().unwrap();
        let hi = r.hi_rational().unwrap();
        assert!(Rational::from(lo.square_ref()) < 2 && Rational::from(hi.square_ref()) > 2);
        assert!(r.width() <= 2f64.powi(2 - prec as i32));
        let third = MpfrI::from_rational(&q(1, 1), prec).div(&MpfrI::from_rational(&q(3, 1), prec)).unwrap();
        assert!(third.contains_rational(&q(1, 3)));
        assert!(MpfrI::from_rational_bounds(&q(-1, 1), &q(1, 1), prec).div(&two).is_some());
        assert!(two.div(&MpfrI::from_rational_bounds(&q(-1, 1), &q(1, 1), prec)).is_none());
    }
    let s = Interval::sqrt(&F64I::new(-1.0, 4.0)).unwrap();
    assert_eq!(s.lo, 0.0);
    assert!(s.hi >= 2.0);
    assert!(Interval::sqrt(&F64I::new(-4.0, -1.0)).is_none());
}

/// (x - 1)^3 expanded, at x = 1 + 10^-6: the value 10^-18 is far below the f64 rounding error
/// of the expanded terms (about 1e-15), but well above the error at 256 bits.
#[test]
fn high_precision_decides_a_sign_that_f64_cannot() {
    let p = poly(1, &[(&[3], q(1, 1)), (&[2], q(-3, 1)), (&[1], q(3, 1)), (&[0], q(-1, 1))]);
    let x = Rational::from(1) + q(1, 1_000_000);
    let exact = q(1, 1_000_000_000_000_000_000);
    let bf = [F64I::from_rational(&x)];
    let vf = eval_natural(&p, &bf, &());
    assert!(vf.contains_rational(&exact));
    assert!(vf.contains_zero(), "f64 cannot decide the sign here: {vf:?}");
    let mut last = f64::INFINITY;
    for prec in [53u32, 113, 256] {
        let bm = [MpfrI::from_rational(&x, prec)];
        let vm = eval_natural(&p, &bm, &Prec(prec));
        assert!(vm.contains_rational(&exact), "prec {prec}: {vm:?}");
        assert!(vm.width() <= vf.width(), "prec {prec} wider than f64");
        assert!(vm.width() <= last);
        last = vm.width();
    }
    let b256 = [MpfrI::from_rational(&x, 256)];
    let v256 = eval_natural(&p, &b256, &Prec(256));
    assert!(v256.is_positive(), "256 bits decide the sign: {v256:?}");
    assert!(v256.width() < 1e-70);
}

/// p = x^2 - 2x on [0.9, 1.1]: the range is [-1, -0.99]; the natural form gives
/// [0.81, 1.21] - [1.8, 2.2] = [-1.39, -0.59]; the centred form -1 + [-0.2, 0.2][-0.1, 0.1]
/// = [-1.02, -0.98].
fn centred_beats_natural<I: Interval>(ctx: &I::Ctx) {
    let p = poly(1, &[(&[2], q(1, 1)), (&[1], q(-2, 1))]);
    let bx = [I::from_rational_bounds(&q(9, 10), &q(11, 10), ctx)];
    let n = eval_natural(&p, &bx, ctx);
    let c = eval_centered(&p, &bx, ctx);
    let b = eval_best(&p, &bx, ctx);
    for v in [q(-1, 1), q(-99, 100)] {
        assert!(n.contains_rational(&v) && c.contains_rational(&v) && b.contains_rational(&v));
    }
    assert!(n.contains_rational(&q(-139, 100)) && n.contains_rational(&q(-59, 100)));
    assert!(!n.contains_rational(&q(-140, 100)) && !n.contains_rational(&q(-58, 100)));
    assert!(c.contains_rational(&q(-102, 100)) && c.contains_rational(&q(-98, 100)));
    assert!(!c.contains_rational(&q(-103, 100)) && !c.contains_rational(&q(-97, 100)), "{c:?}");
    assert!(b.subset_of(&c) && b.subset_of(&n));
}

#[test]
fn centred_form_on_a_small_box() {
    centred_beats_natural::<F64I>(&());
    centred_beats_natural::<MpfrI>(&Prec(53));
    centred_beats_natural::<MpfrI>(&Prec(200));
}

#[test]
fn gradient_known_values() {
    // p = x^2 y + 3 y^3 - 5: grad = (2xy, x^2 + 9y^2) = (4, 13) at (2, 1).
    let p = poly(2, &[(&[2, 1], q(1, 1)), (&[0, 3], q(3, 1)), (&[0, 0], q(-5, 1))]);
    let pt = [F64I::point(2.0), F64I::point(1.0)];
    let g = gradient_natural(&p, &pt, &());
    assert!(g[0].contains(4.0) && g[0].width() < 1e-14, "{g:?}");
    assert!(g[1].contains(13.0) && g[1].width() < 1e-13, "{g:?}");
    let v = eval_natural(&p, &pt, &());
    assert!(v.contains(2.0) && v.width() < 1e-13);
    let c = CompiledPoly::<F64I>::new(&p, &()).eval(&pt);
    assert_eq!(c, v);
}

#[test]
fn zero_and_constant_polynomials() {
    let z = MPoly::zero(2);
    let bx = [F64I::new(-1.0, 1.0), F64I::new(0.0, 3.0)];
    assert_eq!(eval_natural(&z, &bx, &()), F64I::ZERO);
    assert!(gradient_natural(&z, &bx, &()).iter().all(|g| *g == F64I::ZERO));
    let c = MPoly::constant(0, q(7, 3));
    let v = eval_natural::<MpfrI>(&c, &[], &Prec(100));
    assert!(v.contains_rational(&q(7, 3)) && v.width() < 1e-29);
}

#[test]
fn huge_and_tiny_rationals() {
    let big = Rational::from(rug::Integer::from(rug::Integer::u_pow_u(10, 400))); // beyond f64
    let f = F64I::from_rational(&big);
    assert!(f.contains_rational(&big) && f.hi == f64::INFINITY && f.lo == f64::MAX);
    let m = MpfrI::from_rational(&big, 64);
    assert!(m.contains_rational(&big) && m.hi.is_finite());
    let tiny = Rational::from((1, rug::Integer::from(rug::Integer::u_pow_u(10, 400))));
    let t = F64I::from_rational(&tiny);
    assert!(t.contains_rational(&tiny) && t.lo == 0.0 && t.hi > 0.0);
    // Overflow keeps an enclosure: MAX * 2 must contain 2 * MAX exactly.
    let two_max = Rational::from_f64(f64::MAX).unwrap() * Rational::from(2);
    let p = Interval::mul(&F64I::point(f64::MAX), &F64I::point(2.0));
    assert!(p.contains_rational(&two_max) && p.hi == f64::INFINITY);
    // inf - inf and 0 * inf widen to the whole line instead of producing NaN.
    let e = F64I::ENTIRE;
    assert!(Interval::sub(&e, &e).contains_rational(&big));
    let me = MpfrI::entire(53);
    assert!(MpfrI::zero(53).mul(&me).contains_rational(&q(0, 1)));
    assert!(me.sub(&me).contains_rational(&big));
}

#[test]
fn midpoints_are_representable_and_inside() {
    let x = F64I::new(-1.0, 2.0);
    assert_eq!(x.mid_rational(), q(1, 2));
    let (a, b) = Interval::bisect(&x);
    assert_eq!((a.lo, a.hi, b.lo, b.hi), (-1.0, 0.5, 0.5, 2.0));
    // Unbounded intervals still have a finite point inside.
    for i in [F64I::ENTIRE, F64I::new(3.0, f64::INFINITY), F64I::new(f64::NEG_INFINITY, -3.0)] {
        let m = i.mid_rational();
        assert!(i.contains_rational(&m), "{i:?} {m}");
        assert!(!i.mid_point().lo.is_nan());
    }
    let mm = MpfrI::from_rational_bounds(&q(1, 3), &q(2, 3), 300);
    let m = mm.mid_rational();
    assert!(mm.contains_rational(&m));
    assert!((m - q(1, 2)).abs() < q(1, 1 << 60));
    for i in [MpfrI::entire(53), MpfrI::new(rug::Float::with_val(53, 5), rug::Float::with_val(53, rug::float::Special::Infinity))] {
        assert!(i.contains_rational(&i.mid_rational()));
    }
}
